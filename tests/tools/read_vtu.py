#!/usr/bin/python3
"""Reads a .vtu or .pvtu (or a .pvd and the files it lists) with VTK and prints what VTK saw.

Used by tests/unit/test_output.cpp so the writer is checked by a real reader, not by
our own parser. Needs Debian's python3-vtk9, i.e. run it with /usr/bin/python3.
One record per line, fields separated by spaces, floats as repr (exact):
  points N / cells N / celltypes T... / array NAME COMPONENTS V... / field NAME COMPONENTS V...
  dataset TIMESTEP N FILE   (.pvd: one line per entry, N = points VTK read from FILE;
                             FILE last as it may contain spaces)
Exits non-zero if VTK reports an error.
"""
import os
import sys
import xml.etree.ElementTree as ET

import vtk

from vtk_read import print_arrays, read, values


def read_grid(path):
    # A .pvtu (a snapshot in pieces, one per process) reads as one grid.
    return read(vtk.vtkXMLPUnstructuredGridReader() if path.endswith(".pvtu") else vtk.vtkXMLUnstructuredGridReader(), path)


def print_grid(grid):
    print("points", grid.GetNumberOfPoints())
    print("cells", grid.GetNumberOfCells())
    print("celltypes", " ".join(str(grid.GetCellType(i)) for i in range(grid.GetNumberOfCells())))
    print("array Points 3", values(grid.GetPoints().GetData()) if grid.GetPoints() else "")
    print_arrays("array", grid.GetPointData())
    print_arrays("field", grid.GetFieldData())


def print_collection(path):
    root = ET.parse(path).getroot()
    if root.get("type") != "Collection":
        sys.exit(f"{path} is not a VTK collection")
    folder = os.path.dirname(path)
    for ds in root.iter("DataSet"):
        grid = read_grid(os.path.join(folder, ds.get("file")))
        print("dataset", ds.get("timestep"), grid.GetNumberOfPoints(), ds.get("file"))


if __name__ == "__main__":
    if sys.argv[1].endswith(".pvd"):
        print_collection(sys.argv[1])
    else:
        print_grid(read_grid(sys.argv[1]))
