#!/usr/bin/env python3
"""Regenerates the converged-resolution flow-front references that the S-channel and 3D fill
tests compare the shipped resolution against (tests/validation/test_s_channel.cpp,
test_fill_3d.cpp). Each reference is one run of a shipped case at a fine spacing; its
series.csv gives, at every output time, the front's flow distance from the gate
(analysis/flow_path.hpp) and the fill fraction, written here as <name>.csv.

    python3 tests/data/fronts/regenerate.py [--binary build/sphcast] [--threads 2] [NAME ...]

The S-channel at 0.4 mm takes about 7 minutes on 2 cores."""
import argparse
import csv
import pathlib
import subprocess
import sys
import tempfile

HERE = pathlib.Path(__file__).resolve().parent
ROOT = HERE.parents[2]

# name: (case, --set overrides). Spacing: the finest run whose fronts changed by less than
# 2 % from the next coarser one at the compared times (README, "Measured figures").
REFERENCES = {
    "s_channel_2d": ("cases/s_channel_2d.yaml",
                     ["particles.spacing=0.0004", "time.end=0.055"]),
}


def regenerate(name, binary, threads):
    case, sets = REFERENCES[name]
    with tempfile.TemporaryDirectory() as tmp:
        out = pathlib.Path(tmp) / name
        cmd = [binary, "run", str(ROOT / case), "--out", str(out), "--threads", str(threads),
               "--set", "output.vtu=false", "--set", "output.png=false"]
        for s in sets:
            cmd += ["--set", s]
        print(" ".join(cmd), flush=True)
        subprocess.run(cmd, check=True, stdout=subprocess.DEVNULL)
        with open(out / "series.csv") as f:
            rows = list(csv.DictReader(f))
    target = HERE / f"{name}.csv"
    with open(target, "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["time", "front_distance", "fill_fraction"])
        for r in rows:
            w.writerow([r["time"], r["front_distance"], r["fill_fraction"]])
    print(f"wrote {target.relative_to(ROOT)}: {len(rows)} rows")


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--binary", default=str(ROOT / "build" / "sphcast"))
    ap.add_argument("--threads", type=int, default=2)
    ap.add_argument("names", nargs="*", default=list(REFERENCES))
    a = ap.parse_args()
    for n in a.names:
        if n not in REFERENCES:
            sys.exit(f"unknown reference '{n}': one of {', '.join(REFERENCES)}")
        regenerate(n, a.binary, a.threads)


if __name__ == "__main__":
    main()
