#!/usr/bin/python3
"""Reads a .vti with VTK and prints what VTK saw, for tests/unit/test_occupancy.cpp.

Needs Debian's python3-vtk9, i.e. run it with /usr/bin/python3.
One record per line, fields separated by spaces, floats as repr (exact):
  dimensions NX NY NZ (points) / origin X Y Z / spacing X Y Z / cells N
  cell NAME COMPONENTS V... / field NAME COMPONENTS V...
Exits non-zero if VTK reports an error.
"""
import sys

import vtk

from vtk_read import print_arrays, read


def read_image(path):
    return read(vtk.vtkXMLImageDataReader(), path)


if __name__ == "__main__":
    image = read_image(sys.argv[1])
    print("dimensions", *image.GetDimensions())
    print("origin", *(repr(x) for x in image.GetOrigin()))
    print("spacing", *(repr(x) for x in image.GetSpacing()))
    print("cells", image.GetNumberOfCells())
    print_arrays("cell", image.GetCellData())
    print_arrays("field", image.GetFieldData())
