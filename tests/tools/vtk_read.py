"""What read_vtu.py and read_vti.py share: a VTK XML reader run to completion (exit on any
VTK error) and the arrays printed as one record a line, floats as repr (exact)."""
import sys


def read(reader, path):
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
