#!/usr/bin/python3
"""Fails when a source file includes a header from a layer above its own (docs/architecture.md).

The solver core (core, neighbours, exec, physics, integrate, inlet, solver) includes only
itself and the standard library; each layer above may include the layers below it.
usage: check_layers.py SRC_DIR   (the folder that holds sphcast/)
"""
import pathlib
import re
import sys

CORE = {"core", "neighbours", "exec", "physics", "integrate", "inlet", "solver"}
ALLOWED = {folder: CORE for folder in CORE}
ALLOWED.update({
    "analysis": CORE | {"analysis"},
    "output": CORE | {"analysis", "output"},
    "pictures": CORE | {"analysis", "output", "pictures"},
    "case": CORE | {"case"},
    "geometry": CORE | {"geometry"},
    "setup": CORE | {"case", "geometry", "setup"},
    "distributed": CORE | {"distributed"},
    "run": CORE | {"analysis", "output", "pictures", "case", "geometry", "setup", "distributed", "run"},
})
THIRD_PARTY = {  # library headers only these layers may include
    "yaml-cpp": {"case"}, "gmsh.h": {"geometry"}, "dl_": {"geometry"}, "cairo": {"pictures"},
    "mpi.h": {"distributed", "run"}, "zoltan": {"distributed"},
}

root = pathlib.Path(sys.argv[1]) / "sphcast"
bad = []
for path in sorted(root.rglob("*.[ch]pp")):
    layer = path.relative_to(root).parts[0]
    if layer not in ALLOWED:
        bad.append(f"{path}: folder '{layer}' is in no layer; add it to tests/tools/check_layers.py and docs/architecture.md")
        continue
    for n, line in enumerate(path.read_text().splitlines(), 1):
        m = re.match(r'\s*#\s*include\s*[<"]([^>"]+)[>"]', line)
        if not m:
            continue
        header = m.group(1)
        inner = re.match(r"sphcast/([a-z_]+)/", header)
        if inner and inner.group(1) not in ALLOWED[layer]:
            bad.append(f"{path}:{n}: layer '{layer}' includes {header} from the layer '{inner.group(1)}' above it")
        for lib, layers in THIRD_PARTY.items():
            if header.startswith(lib) and layer not in layers:
                bad.append(f"{path}:{n}: layer '{layer}' includes {header}; only {sorted(layers)} may")
for b in bad:
    print(b)
sys.exit(1 if bad else 0)
