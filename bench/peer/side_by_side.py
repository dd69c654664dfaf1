#!/usr/bin/python3
"""Time-to-solution against DualSPHysics, side by side in one session (make bench-peer).

Runs DualSPHysics v5.4 CPU on its CaseDambreak without the obstacle and sphcast on the same
tank and column (ds_dambreak_3d.yaml: same dp, same c0, same simulated time), interleaved so
that host noise hits both alike, on 1 and 2 threads, sphcast at its default h = 1.3 dp, at
the peer's h = 1.73 dp, and with numerics.scheme: modern (Wendland C2 at 1.73 dp, density
diffusion as the peer's case has it, particle shifting). Prints every run and the ratios (peer / sphcast) of time to solution,
time per step, fluid particle-steps per second and peak memory per particle.

usage: side_by_side.py PEER_BUILD [--sphcast build/sphcast] [--tmax 0.01] [--repeats 2]
  PEER_BUILD: the folder ../shared/peer-bench/build_dualsphysics.sh made (ds/, case_dp0.01/).
Nothing of the peer is in this project: it is built from a fetched copy, outside it.
"""
import argparse
import json
import os
import pathlib
import re
import statistics
import subprocess
import sys
import tempfile

here = pathlib.Path(__file__).resolve().parent


def peak_rss_kib(stderr):
    m = re.search(r"Maximum resident set size \(kbytes\): (\d+)", stderr)
    return int(m.group(1)) if m else float("nan")


def run_peer(peer, threads, tmax, work):
    solver = peer / "ds/bin/linux/DualSPHysics5.4CPU_linux64"
    out = work / f"ds_{threads}"
    cmd = ["/usr/bin/time", "-v", str(solver), "CaseDambreak", str(out), f"-ompthreads:{threads}", f"-tmax:{tmax}",
           f"-tout:{tmax}", "-sv:none", "-svres:1"]
    p = subprocess.run(cmd, cwd=peer / "case_dp0.01", capture_output=True, text=True)
    log = p.stdout
    def grab(pattern):
        m = re.search(pattern, log)
        if not m:
            sys.exit(f"DualSPHysics run failed (no '{pattern}' in its log):\n{log[-2000:]}\n{p.stderr[-2000:]}")
        return m.group(1).replace(",", "")
    fluid = int(grab(r"CaseNfluid=([\d,]+)"))
    return {"seconds": float(grab(r"Simulation Runtime.*?: *([\d.]+)")), "steps": int(grab(r"Steps of simulation.*?: *(\d+)")),
            "particles": int(grab(r"Particles of simulation \(initial\).*?: *([\d,]+)")), "fluid": fluid,
            "peak_kib": peak_rss_kib(p.stderr)}


# sphcast's runs: a label and the case entries it sets.
SETTINGS = {"h=1.3dp": ["particles.smoothing_ratio=1.3"], "h=1.732dp": ["particles.smoothing_ratio=1.732"],
            "modern": ["numerics.scheme=modern"]}


def run_sphcast(sphcast, threads, setting, tmax, work):
    out = work / f"sc_{threads}_{setting}"
    cmd = ["/usr/bin/time", "-v", str(sphcast), "run", str(here / "ds_dambreak_3d.yaml"), "--out", str(out), "--overwrite",
           "--quiet", "--threads", str(threads), "--set", f"time.end={tmax}", "--set", f"time.output_interval={tmax}"]
    for entry in SETTINGS[setting]:
        cmd += ["--set", entry]
    p = subprocess.run(cmd, capture_output=True, text=True)
    if p.returncode != 0:
        sys.exit(f"sphcast run failed:\n{p.stderr[-2000:]}")
    f = json.load(open(out / "summary.json"))["figures"]
    return {"seconds": f["wall_seconds"], "steps": int(f["steps"]), "particles": int(f["particles"]),
            "fluid": int(f["fluid_particles"]), "peak_kib": peak_rss_kib(p.stderr)}


def idle_kib(sphcast, work):
    """Peak memory of sphcast on a case of a few hundred particles: the program itself."""
    tiny = work / "tiny.yaml"
    tiny.write_text((here / "ds_dambreak_3d.yaml").read_text().replace("spacing: 0.01", "spacing: 0.08"))
    p = subprocess.run(["/usr/bin/time", "-v", str(sphcast), "run", str(tiny), "--out", str(work / "tiny"), "--overwrite",
                        "--quiet", "--set", "time.end=0.001", "--set", "time.output_interval=0.001"], capture_output=True, text=True)
    return peak_rss_kib(p.stderr)


def main():
    a = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    a.add_argument("peer", type=pathlib.Path)
    a.add_argument("--sphcast", type=pathlib.Path, default=here.parent.parent / "build/sphcast")
    a.add_argument("--tmax", type=float, default=0.01)
    a.add_argument("--repeats", type=int, default=2)
    o = a.parse_args()
    work = pathlib.Path(tempfile.mkdtemp(prefix="bench-peer-"))
    runs = {}
    settings = tuple(SETTINGS)
    print(f"{'run':<26} {'seconds':>8} {'steps':>6} {'particles':>9} {'fluid':>6} {'s/step':>7} {'fluid p-steps/s':>15} {'peak MB':>8}")
    for rep in range(o.repeats):
        for threads in (1, 2):
            for setting in ("peer",) + settings:
                label = f"DualSPHysics t{threads}" if setting == "peer" else f"sphcast t{threads} {setting}"
                r = run_peer(o.peer, threads, o.tmax, work) if setting == "peer" else run_sphcast(o.sphcast, threads, setting, o.tmax, work)
                runs.setdefault(label, []).append(r)
                print(f"{label:<26} {r['seconds']:8.2f} {r['steps']:6d} {r['particles']:9d} {r['fluid']:6d} "
                      f"{r['seconds'] / r['steps']:7.3f} {r['fluid'] * r['steps'] / r['seconds']:15.3e} {r['peak_kib'] / 1024:8.1f}",
                      flush=True)
    idle = idle_kib(o.sphcast, work)
    med = {k: {f: statistics.median(r[f] for r in v) for f in v[0]} for k, v in runs.items()}
    print(f"\nmedians of {o.repeats} interleaved runs; sphcast idle (a few hundred particles) {idle / 1024:.1f} MB")
    print(f"{'ratio peer / sphcast':<30} {'time to solution':>16} {'time per step':>14} {'fluid p-steps/s':>16}")
    for threads in (1, 2):
        peer = med[f"DualSPHysics t{threads}"]
        for setting in settings:
            s = med[f"sphcast t{threads} {setting}"]
            print(f"{f't{threads}, sphcast {setting}':<30} {peer['seconds'] / s['seconds']:16.2f} "
                  f"{(peer['seconds'] / peer['steps']) / (s['seconds'] / s['steps']):14.2f} "
                  f"{(s['fluid'] * s['steps'] / s['seconds']) / (peer['fluid'] * peer['steps'] / peer['seconds']):16.2f}")
    print("\npeak memory above the idle program, bytes per particle (walls included):")
    for k, v in med.items():
        base = 0 if k.startswith("DualSPHysics") else idle
        print(f"  {k:<26} {(v['peak_kib'] - base) * 1024 / v['particles']:6.0f}")


if __name__ == "__main__":
    main()
