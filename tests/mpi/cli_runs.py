#!/usr/bin/python3
"""The CLI under mpirun against one process (issue 13), on the S-channel at dp = 2 mm to the
paper's last snapshot time: the fill fraction at the paper's four times within 0.5 % of the
cavity, the melt's mass and count exact, the same pictures, fill map and voids table on 2 and
4 processes, whose fill samples (and the thermal map's) sum the processes' parts instead of
gathering the particles; a checkpoint written on 2 processes, in a part file a process, resumes on one,
2 and 4 to the uninterrupted run's results (the jet's outflow too); a run with particle shifting, the jet's pressure probe, the periodic Poiseuille channel and the validation figures of the 2D
dam break and the 3D hydrostatic tank are the same on 2 processes, bit for bit; snapshots in per-process pieces
(the default under mpirun; the S-channel's main runs gather them into one .vtu, byte for byte a serial
run's) read back to one process's particles, and without pictures such a run gathers no particle (its
summary comes from reductions), its series.csv still one process's; every shipped case's summary
figures are one process's on 2; too many processes for
a case is refused with a message.

usage: cli_runs.py SPHCAST MPIEXEC SOURCE_DIR"""
import csv
import json
import os
import pathlib
import subprocess
import sys
import tempfile

sphcast, mpiexec, source = sys.argv[1], sys.argv[2], pathlib.Path(sys.argv[3])
case = str(source / "cases" / "s_channel_2d.yaml")
common = ["--set", "particles.spacing=0.002", "--set", "time.end=0.05364", "--threads", "1", "--overwrite"]
env = dict(os.environ, OMPI_ALLOW_RUN_AS_ROOT="1", OMPI_ALLOW_RUN_AS_ROOT_CONFIRM="1", GOMP_SPINCOUNT="2000")
failures = []


def run(np, args, expect_ok=True):
    cmd = ([mpiexec, "--oversubscribe", "-np", str(np)] if np else []) + [sphcast] + args
    r = subprocess.run(cmd, env=env, capture_output=True, text=True, timeout=900)
    if expect_ok and r.returncode != 0:
        sys.exit(f"{' '.join(cmd)} failed ({r.returncode}):\n{r.stderr[-3000:]}")
    return r


def summary_of(d):
    return json.loads((d / "summary.json").read_text())["figures"]


def series(d):
    with open(d / "series.csv") as f:
        return list(csv.DictReader(f))


def at_times(rows, times):
    out = []
    for t in times:
        out.append(min(rows, key=lambda r: abs(float(r["time"]) - t)))
    return out


def by_id(path, fields=("velocity", "pressure", "density")):
    """A snapshot (.vtu or .pvtu) as VTK reads it: id -> (position, then the fields; None: every field)."""
    sys.path.insert(0, str(source / "tests" / "tools"))
    from read_vtu import read_grid  # exits on any error VTK reports
    grid = read_grid(str(path))
    data = grid.GetPointData()
    ids = data.GetArray("id")
    if fields is None:
        fields = [data.GetArrayName(k) for k in range(data.GetNumberOfArrays())]
    arrays = [data.GetArray(n) for n in fields]
    out = {}
    for k in range(grid.GetNumberOfPoints()):
        i = int(ids.GetTuple1(k))
        if i in out:
            failures.append(f"{path}: id {i} twice")
        out[i] = (grid.GetPoint(k),) + tuple(a.GetTuple(k) for a in arrays)
    return out


def snapshots_of(d):
    """The snapshots particles.pvd lists, as paths: .vtu files (one process, or gathered) or .pvtu (in pieces)."""
    import xml.etree.ElementTree as ET
    return [d / ds.get("file") for ds in ET.parse(d / "particles.pvd").getroot().iter("DataSet")]


def compare_pieces(whole, pieces, processes):
    import xml.etree.ElementTree as ET
    files, serial = snapshots_of(pieces), snapshots_of(whole)
    if len(files) != len(serial) or not all(f.suffix == ".pvtu" for f in files):
        failures.append(f"{pieces}/particles.pvd lists {[f.name for f in files]}, one process {[s.name for s in serial]}")
        return 0
    for f, s in zip(files, serial):
        listed = [p.get("Source") for p in ET.parse(f).getroot().iter("Piece")]
        if len(listed) != processes:
            failures.append(f"{f.name} lists {len(listed)} pieces for {processes} processes")
        if by_id(f) != by_id(s):
            failures.append(f"{f} does not hold {s}'s particles")
    return len(files)


def same_bytes(a, b, name):
    if (a / name).read_bytes() != (b / name).read_bytes():
        failures.append(f"{b / name} differs from {a / name}")


# The summary's figures of the melt that every run reports.
SUMMED = ["fluid_particles", "particles_outside_walls", "neighbour_spacing_mean", "neighbour_spacing_min", "paired_share",
          "max_density_deviation", "steps", "end_time"]
PHYSICS = ["fill_fraction", "fluid_particles", "max_density_deviation", "steps", "end_time", "injected_mass",
           "last_to_fill_x", "last_to_fill_y", "particles_outside_walls", "particles", "wall_particles",
           "neighbour_spacing_mean", "neighbour_spacing_min"]

with tempfile.TemporaryDirectory() as tmp:
    tmp = pathlib.Path(tmp)
    dirs = {n: tmp / f"np{n}" for n in (1, 2, 4)}
    for n, d in dirs.items():
        run(n if n > 1 else 0, ["run", case, "--out", str(d), "--set", "output.vtu_pieces=false"] + common)
    paper = [0.00715, 0.02503, 0.03934, 0.05364]
    ref = at_times(series(dirs[1]), paper)
    ref_summary = summary_of(dirs[1])
    if not (ref_summary.get("peak_memory_bytes", 0) > 0 and ref_summary.get("peak_memory_bytes")
            == ref_summary.get("peak_memory_bytes_max") == ref_summary.get("peak_memory_bytes_total")):
        failures.append(f"one process: peak memory {ref_summary.get('peak_memory_bytes')}, largest "
                        f"{ref_summary.get('peak_memory_bytes_max')}, sum {ref_summary.get('peak_memory_bytes_total')}")
    for n in (2, 4):
        rows = at_times(series(dirs[n]), paper)
        for t, a, b in zip(paper, ref, rows):
            fa, fb = float(a["fill_fraction"]), float(b["fill_fraction"])
            print(f"np {n}: t = {1e3 * t:.2f} ms fill {100 * fb:.3f} % (one process {100 * fa:.3f} %)")
            if abs(fa - fb) > 0.005:
                failures.append(f"np {n}: fill at {t} s is {fb}, one process {fa}")
            for key in ("total_mass", "fluid_particles", "injected_mass"):
                if a[key] != b[key]:
                    failures.append(f"np {n}: {key} at {t} s is {b[key]}, one process {a[key]}")
        summary = summary_of(dirs[n])
        for key in PHYSICS:
            if key not in ref_summary or summary.get(key) != ref_summary[key]:
                failures.append(f"np {n}: summary {key} = {summary.get(key)}, one process {ref_summary.get(key)}")
        for key in ("processes", "fluid_per_process_min", "fluid_per_process_max", "halo_per_process_max",
                    "communication_share"):
            if key not in summary:
                failures.append(f"np {n}: summary.json lacks {key}")
        # Memory over the processes: every process holds at least the program, so their sum
        # exceeds the largest, which is at least process 0's.
        peak, most, total = (summary.get(k, 0) for k in ("peak_memory_bytes", "peak_memory_bytes_max", "peak_memory_bytes_total"))
        if not (0 < peak <= most < total <= n * most):
            failures.append(f"np {n}: peak memory {peak}, largest process {most}, sum {total} over {n} processes")
        # The fill samples between the snapshots (ten to one) sum each process's part of every
        # cavity cell's metal fraction, and the summary reduces: only the snapshots gather the particles.
        snapshots = len(snapshots_of(dirs[n]))
        if summary.get("gathers") != snapshots or not all(f.suffix == ".vtu" for f in snapshots_of(dirs[n])):
            failures.append(f"np {n}: {summary.get('gathers')} gathers of the particles for {snapshots} snapshots")
        print(f"np {n}: melt per process {summary.get('fluid_per_process_min')}-{summary.get('fluid_per_process_max')}, "
              f"halo up to {summary.get('halo_per_process_max')}, communication {100 * summary.get('communication_share', 0):.0f} %")
        for name in ("series.csv", "voids.csv", "fill.vti", "fill_time.png", "snapshots.png"):
            same_bytes(dirs[1], dirs[n], name)

    # Checkpoint on 2 processes (each writing its particles to a part file), resume on one, on
    # 2 and on 4: the uninterrupted 2-process run's results.
    for resume_np in (0, 2, 4):
        cp = tmp / f"cp{resume_np}"
        run(2, ["run", case, "--out", str(cp), "--set", "output.vtu_pieces=false", "--stop-after-steps", "2500"] + common)
        parts = sorted(p.name for p in cp.glob("checkpoint.step*.part*.bin"))
        if len(parts) != 2:
            failures.append(f"a checkpoint on 2 processes left the part files {parts}")
        run(resume_np, ["resume", str(cp), "--threads", "1"])
        for name in ("series.csv", "voids.csv", "fill.vti", "snapshots.png"):
            same_bytes(dirs[2], cp, name)
        last = sorted((dirs[2] / "particles").glob("*.vtu"))[-1].name
        if resume_np == 2:
            same_bytes(dirs[2] / "particles", cp / "particles", last)

    # The validation figures of the 2D dam break (a / dp = 20) and the 3D hydrostatic tank
    # (H / dp = 10) on 2 processes are one process's.
    for name, spacing, prefix in (("dam_break_2d", "0.0028575", "dam_break_"), ("hydrostatic_3d", "0.005", "hydrostatic_")):
        args = [str(source / "cases" / f"{name}.yaml"), "--set", f"particles.spacing={spacing}", "--threads", "1",
                "--overwrite"]
        for n in (1, 2):
            run(n if n > 1 else 0, ["run"] + args[:1] + ["--out", str(tmp / f"{name}{n}")] + args[1:])
        one, two = summary_of(tmp / f"{name}1"), summary_of(tmp / f"{name}2")
        figures = [k for k in one if k.startswith(prefix)]
        if len(figures) < 2:
            failures.append(f"{name} reported only {figures}")
        # The particles are bit-identical, and so are the figures: the dam break's front and
        # height are maxima, the tank's height and fit exact sums (ExactSum), which do not depend
        # on meeting the particles in process order rather than in cell order.
        for k in figures:
            if two.get(k) != one[k]:
                failures.append(f"{name} on 2 processes: {k} = {two.get(k)}, one process {one[k]}")
        # The probes sample every step through reductions, the summary too: only the snapshots gather.
        # Under mpirun the snapshots come in pieces (output.vtu_pieces), gathering nothing.
        snapshots = snapshots_of(tmp / f"{name}2")
        if two.get("gathers") != 0 or not snapshots or not all(f.suffix == ".pvtu" for f in snapshots):
            failures.append(f"{name} on 2 processes: {two.get('gathers')} gathers for {snapshots} snapshots")
        print(f"{name} on 2 processes: " + ", ".join(f"{k} {two.get(k):.6g}" for k in figures[:4]) +
              f": as on one process (exactly), {two.get('gathers')} gathers")

    # A periodic case (the Poiseuille channel, periodic along x): series.csv on 2 processes is
    # one process's, the profile's errors too, exactly (an exact sum over the particles, which
    # arrive in process order).
    flow = [str(source / "cases" / "poiseuille_2d.yaml"), "--set", "time.end=0.1", "--threads", "1", "--overwrite"]
    for n in (1, 2):
        run(n if n > 1 else 0, ["run"] + flow[:1] + ["--out", str(tmp / f"poiseuille{n}")] + flow[1:])
    same_bytes(tmp / "poiseuille1", tmp / "poiseuille2", "series.csv")
    one, two = summary_of(tmp / "poiseuille1"), summary_of(tmp / "poiseuille2")
    for k in (k for k in one if k.startswith("poiseuille_l2")):
        if two.get(k) != one[k]:
            failures.append(f"poiseuille_2d on 2 processes: {k} = {two.get(k)}, one process {one[k]}")
    print(f"poiseuille_2d (periodic) on 2 processes: L2 error {two.get('poiseuille_l2_final'):.3g} of the peak, as on one process")

    # Pressure probes read where their point's owner computed them: probes.csv as on one process.
    jet = [str(source / "cases" / "jet_impingement_2d.yaml"), "--set", "time.end=0.008", "--set", "time.output_times=[0.007]",
           "--set", "validation.type=none", "--threads", "1", "--overwrite"]
    for n in (1, 2):
        run(n if n > 1 else 0, ["run"] + jet[:1] + ["--out", str(tmp / f"jet{n}")] + jet[1:])
    same_bytes(tmp / "jet1", tmp / "jet2", "probes.csv")
    # Melt leaves through the jet's outlets: stopped (after checkpoints every 2 ms, whose earlier
    # parts go) and resumed on 2 processes, its outflow counted once.
    run(2, ["run"] + jet[:1] + ["--out", str(tmp / "jetcp"), "--checkpoint-every", "0.002", "--stop-after-steps", "3000"] + jet[1:])
    parts = sorted(p.name for p in (tmp / "jetcp").glob("checkpoint.step*.part*.bin"))
    if parts != ["checkpoint.step3000.part0.bin", "checkpoint.step3000.part1.bin"]:
        failures.append(f"the jet's checkpoints on 2 processes left the part files {parts}")
    if not float(series(tmp / "jetcp")[-1]["outflow_mass"]) > 0:
        failures.append("the jet's melt had not reached the outlets when it stopped: the check checks nothing")
    run(2, ["resume", str(tmp / "jetcp"), "--threads", "1"])
    for name in ("series.csv", "probes.csv"):
        same_bytes(tmp / "jet2", tmp / "jetcp", name)
    one, two = summary_of(tmp / "jet2"), summary_of(tmp / "jetcp")
    if two.get("outflow_mass") != one.get("outflow_mass") or not one.get("outflow_mass"):
        failures.append(f"the jet resumed on 2 processes: outflow {two.get('outflow_mass')}, uninterrupted {one.get('outflow_mass')}")
    print(f"jet stopped and resumed on 2 processes: outflow {two.get('outflow_mass'):.5g} kg/m, as uninterrupted")
    # A checkpoint missing a part is refused with a message naming it, on any number of processes.
    run(2, ["run"] + jet[:1] + ["--out", str(tmp / "jetlost"), "--stop-after-steps", "200"] + jet[1:])
    (tmp / "jetlost" / "checkpoint.step200.part1.bin").unlink()
    for n in (0, 2):
        r = run(n, ["resume", str(tmp / "jetlost"), "--threads", "1"], expect_ok=False)
        if r.returncode == 0 or "checkpoint.step200.part1.bin is missing" not in r.stderr:
            failures.append(f"a resume without a part of the checkpoint on {n or 1} process(es): exit {r.returncode}, stderr: {r.stderr[-500:]}")

    # With particle shifting: its surface pass and its part of the continuity equation read
    # the neighbours' divergence of position and shifting velocity across the processes.
    shift = ["--set", "numerics.scheme=modern", "--set", "numerics.shifting.enabled=true"]
    for n in (1, 2):
        run(n if n > 1 else 0, ["run", case, "--out", str(tmp / f"shift{n}")] + common + shift)
    for name in ("series.csv", "fill.vti"):
        same_bytes(tmp / "shift1", tmp / "shift2", name)

    # With heat transfer (a conducting die): the melt's and the die's enthalpy cross the
    # processes with the flow; the temperature at fill, the fronts' meetings and the figures
    # are one process's, and the thermal map's samples gather nothing either.
    hot = ["--set", "thermal.enabled=true", "--set", "fluid.density=2380", "--set", "output.picture_field=temperature"]
    for n in (1, 2):
        run(n if n > 1 else 0, ["run", case, "--out", str(tmp / f"hot{n}")] + common + hot)
    for name in ("series.csv", "fill.vti", "cold_shuts.csv", "temperature_at_fill.png", "snapshots.png"):
        same_bytes(tmp / "hot1", tmp / "hot2", name)
    one, two = summary_of(tmp / "hot1"), summary_of(tmp / "hot2")
    for k in ("lowest_fill_temperature", "filled_above_liquidus", "cold_shuts"):
        if two.get(k) != one.get(k):
            failures.append(f"thermal S-channel on 2 processes: {k} = {two.get(k)}, one process {one.get(k)}")
    hot_snapshots = len(snapshots_of(tmp / "hot2"))  # in pieces; its pictures gather the melt
    if two.get("gathers") != hot_snapshots:
        failures.append(f"thermal S-channel on 2 processes: {two.get('gathers')} gathers for {hot_snapshots} snapshots")
    print(f"thermal S-channel on 2 processes: lowest fill temperature {two.get('lowest_fill_temperature'):.2f} degC, "
          f"{two.get('cold_shuts'):.0f} fronts met: as on one process")

    # Snapshots in pieces (output.vtu_pieces): each process writes its own particles, process 0
    # a .pvtu per snapshot that particles.pvd lists; VTK reads every snapshot to one process's
    # particles, by id, bit for bit. Without pictures a snapshot gathers nothing (nor does the summary,
    # which reduces) and its series row, from the processes' exact sums, is one process's.
    short = ["--set", "time.end=0.01", "--set", "time.output_times=[]", "--set", "output.png=false"]
    run(0, ["run", case, "--out", str(tmp / "whole")] + common + short)
    for n in (2, 4):
        pieces = tmp / f"pieces{n}"
        run(n, ["run", case, "--out", str(pieces)] + common + short)  # output.vtu_pieces: true by default
        snapshots = compare_pieces(tmp / "whole", pieces, n)
        same_bytes(tmp / "whole", pieces, "series.csv")
        figures = summary_of(pieces)
        gathers, received = figures.get("gathers"), figures.get("gathered_bytes")
        if gathers != 0 or received != 0:
            failures.append(f"vtu pieces on {n} processes: {gathers} gathers of the particles ({received} bytes), none expected")
        print(f"vtu pieces on {n} processes: {snapshots} snapshots, each a .pvtu of {n} pieces that VTK reads to one "
              f"process's particles; series.csv one process's, no particle gathered")

    # The shipped cases not run above, their first 3 ms (the 3D dam break coarser): on 2
    # processes series.csv and every field of every particle in the last snapshot (its pieces) are one
    # process's (the dies from STEP and STL with their inlets, the die that conducts heat, the
    # 2D tank, the fluidity spiral's solidification).
    brief = ["--set", "time.end=0.003", "--set", "time.output_times=[]", "--set", "time.output_interval=0.001",
             "--set", "output.png=false", "--threads", "1", "--overwrite"]
    shipped = {"dam_break_3d": ["--set", "particles.spacing=0.004", "--set", "validation.type=none"], "die_model1_3d": [],
               "die_model1_3d_thermal": [], "die_model2_3d": [], "fluidity_2d": [], "hydrostatic_2d": []}
    for name, extra in shipped.items():
        for n in (1, 2):
            run(n if n > 1 else 0, ["run", str(source / "cases" / f"{name}.yaml"), "--out", str(tmp / f"{name}{n}")] + brief + extra)
        same_bytes(tmp / f"{name}1", tmp / f"{name}2", "series.csv")
        whole, pieces = snapshots_of(tmp / f"{name}1")[-1], snapshots_of(tmp / f"{name}2")[-1]
        last = whole.name
        one, two = by_id(whole, None), by_id(pieces, None)
        if pieces.suffix != ".pvtu":
            failures.append(f"{name} on 2 processes wrote {pieces.name}, not a .pvtu of pieces")
        if not one or one != two:
            failures.append(f"{name} on 2 processes: {last} holds other particles or values than on one process")
        # The summary's figures of the particles come from reductions, the nearest distances
        # from each process's melt and the ghost copies of its neighbours': one process's.
        first, second = summary_of(tmp / f"{name}1"), summary_of(tmp / f"{name}2")
        for key in SUMMED + [k for k in first if k.startswith(("hydrostatic_", "injected_", "inlet_"))]:
            if key not in first or second.get(key) != first[key]:
                failures.append(f"{name} on 2 processes: summary {key} = {second.get(key)}, one process {first.get(key)}")
        print(f"{name} on 2 processes: series.csv, {pieces.name}'s pieces ({len(one)} particles, every field: {last} on one) and the summary's "
              f"figures (nearest distance {first.get('neighbour_spacing_mean'):.6f} dp) as on one process")

    # More processes than a tiny case has particles: a clear error, not a hang.
    tiny = tmp / "tiny.yaml"
    tiny.write_text("dimension: 2\nparticles: {spacing: 0.01}\nfluid: {max_velocity: 2.0}\ntime: {end: 0.01, output_interval: 0.01}\n"
                    "geometry:\n  fluid_boxes:\n    - {min: [0, 0], max: [0.015, 0.005]}\n")
    r = run(4, ["run", str(tiny), "--out", str(tmp / "tiny"), "--threads", "1"], expect_ok=False)
    if r.returncode == 0 or "processes for" not in r.stderr:
        failures.append(f"4 processes on a 4-particle case: exit {r.returncode}, stderr: {r.stderr[-500:]}")
    else:
        print("refused:", [l for l in r.stderr.splitlines() if "processes for" in l][0])

for f in failures:
    print("FAIL:", f)
sys.exit(1 if failures else 0)
