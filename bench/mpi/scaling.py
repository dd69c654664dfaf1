#!/usr/bin/python3
"""Strong scaling of the 3D dam break on one machine (issue 13): one process on 1 and on 2
OpenMP threads, then 2 and 4 processes of one thread each under mpirun, interleaved and
repeated; prints particle-steps per second (over the run, and over its time steps alone), the
halo fraction (ghost copies over owned particles, the most loaded process) and the share of
wall time spent in MPI calls.

usage: scaling.py [--sphcast build/sphcast] [--spacing 0.0009] [--steps-time 1.5e-3] [--repeats 2]
(dp = 0.9 mm: 1.26 M particles, 0.46 M of them melt; on 2 cores 4 processes are oversubscribed)"""
import argparse
import json
import os
import pathlib
import statistics
import subprocess
import tempfile

ap = argparse.ArgumentParser()
ap.add_argument("--sphcast", default="build/sphcast")
ap.add_argument("--case", default="cases/dam_break_3d.yaml")
ap.add_argument("--spacing", default="0.0009")
ap.add_argument("--steps-time", default="1.5e-3", help="simulated seconds (about 80 steps at 0.9 mm)")
ap.add_argument("--repeats", type=int, default=2)
ap.add_argument("--no-overlap", action="store_true",
                help="also 2 and 4 processes with run.overlap_communication=false (each refresh awaited before its pass)")
a = ap.parse_args()

env = dict(os.environ, OMPI_ALLOW_RUN_AS_ROOT="1", OMPI_ALLOW_RUN_AS_ROOT_CONFIRM="1", GOMP_SPINCOUNT="2000")
configs = [("1 process x 1 thread", 0, 1), ("1 process x 2 threads", 0, 2),
           ("2 processes x 1 thread", 2, 1), ("4 processes x 1 thread", 4, 1)]
if a.no_overlap:
    configs += [("2 processes, no overlap", 2, 1), ("4 processes, no overlap", 4, 1)]
results = {name: [] for name, _, _ in configs}
with tempfile.TemporaryDirectory() as tmp:
    for rep in range(a.repeats):
        for name, np, threads in configs:
            out = pathlib.Path(tmp) / f"r{rep}_{name.replace(' ', '_').replace(',', '')}"
            cmd = ([ "mpirun", "--oversubscribe", "-np", str(np)] if np else []) + [
                a.sphcast, "run", a.case, "--out", str(out), "--threads", str(threads), "--quiet",
                "--set", f"particles.spacing={a.spacing}", "--set", f"time.end={a.steps_time}",
                "--set", "time.output_interval=1", "--set", "time.output_times=[]",
                "--set", "output.vtu=false", "--set", "output.png=false",
                "--set", "validation.type=none"] + (
                ["--set", "run.overlap_communication=false"] if "no overlap" in name else [])
            subprocess.run(cmd, env=env, check=True)
            f = json.loads((out / "summary.json").read_text())["figures"]
            results[name].append(f)
            print(f"{name}: {f['particle_steps_per_second']:.4g} particle-steps/s", flush=True)

def median(rs, key):
    return statistics.median(f[key] for f in rs)


# Two rates: over the whole run (its t = 0 snapshot included, which a distributed run gathers
# on process 0) and over the time steps alone (stepping_seconds), what the engine's scaling is.
base = median(results["1 process x 2 threads"], "particle_steps_per_second")
base_steps = median(results["1 process x 2 threads"], "stepping_particle_steps_per_second")
print(f"\n{'run':26} {'particle-steps/s':>17} {'vs 2 threads':>13} {'stepping only':>14} {'vs 2 threads':>13} {'halo/owned':>11} {'MPI share':>10}")
for name, _, _ in configs:
    rs = results[name]
    rate, steps_rate = median(rs, "particle_steps_per_second"), median(rs, "stepping_particle_steps_per_second")
    f = rs[0]
    owned = (f.get("fluid_per_process_max", f["fluid_particles"]) + f["wall_particles"] / max(1, f.get("processes", 1)))
    halo = f.get("halo_per_process_max", 0) / owned if "processes" in f else 0
    share = statistics.median(r.get("communication_share", 0) for r in rs)
    print(f"{name:26} {rate:17.4g} {rate / base:13.2f} {steps_rate:14.4g} {steps_rate / base_steps:13.2f} {halo:11.3f} {share:10.2f}")
f = results["2 processes x 1 thread"][0]
print(f"\n2 processes: {f['messages_sent_max'] / f['steps']:.1f} messages and {f['bytes_sent_max'] / f['steps'] / 1e6:.2f} MB sent per step by the busiest process, {f['reductions'] / f['steps']:.1f} collectives per step")
print(f"\nparticles {rs[0]['particles']:.0f} (melt {rs[0]['fluid_particles']:.0f}), steps {rs[0]['steps']:.0f}")
