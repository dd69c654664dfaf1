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


def read_image(path):
    reader = vtk.vtkXMLImageDataReader()
    errors = []
    reader.AddObserver("ErrorEvent", lambda obj, event: errors.append(event))
    reader.SetFileName(path)
    reader.Update()
    if errors or reader.GetErrorCode() != 0:
        sys.exit(f"VTK could not read {path}")
    return reader.GetOutput()


def values(array):
    n = array.GetNumberOfTuples() * array.GetNumberOfComponents()
    return " ".join(repr(array.GetValue(i)) for i in range(n))


def print_arrays(tag, data):
    for i in range(data.GetNumberOfArrays()):
        a = data.GetAbstractArray(i)
        print(tag, a.GetName(), a.GetNumberOfComponents(), values(a))


if __name__ == "__main__":
    image = read_image(sys.argv[1])
    print("dimensions", *image.GetDimensions())
    print("origin", *(repr(x) for x in image.GetOrigin()))
    print("spacing", *(repr(x) for x in image.GetSpacing()))
    print("cells", image.GetNumberOfCells())
    print_arrays("cell", image.GetCellData())
    print_arrays("field", image.GetFieldData())
