#!/usr/bin/python3
"""Writes the .vtr fixtures of tests/volumeio/VtkWrittenVtrTest.cpp with VTK's own
vtkXMLRectilinearGridWriter, so the reader is checked against files VTK really writes.

Needs VTK's Python bindings (Debian: apt-get install python3-vtk9); not a build or CI
dependency: the generated files are committed. Run from anywhere:

    /usr/bin/python3 tests/data/vtr/make_vtk_fixtures.py

The grid: 5 x 4 x 3 nodes on non-uniform coordinates, a Float32 point array
`temperature` = i + 10 j + 100 k + 0.25 and a Float32 cell array `pressure` =
1000 + i + 10 j + 100 k + 0.5 (node / cell indices, x fastest): every value is exact in
float, so every file must read to the same bits.
"""
import os
import sys

import vtk

HERE = os.path.dirname(os.path.abspath(__file__))
X = [0.0, 0.5, 1.5, 3.0, 5.0]
Y = [-1.0, 0.0, 0.25, 2.0]
Z = [10.0, 10.125, 10.5]


def coords(values):
    a = vtk.vtkDoubleArray()
    for v in values:
        a.InsertNextValue(v)
    return a


def grid(with_points):
    g = vtk.vtkRectilinearGrid()
    g.SetDimensions(len(X), len(Y), len(Z))
    g.SetXCoordinates(coords(X))
    g.SetYCoordinates(coords(Y))
    g.SetZCoordinates(coords(Z))
    if with_points:
        t = vtk.vtkFloatArray()
        t.SetName("temperature")
        for k in range(len(Z)):
            for j in range(len(Y)):
                for i in range(len(X)):
                    t.InsertNextValue(i + 10 * j + 100 * k + 0.25)
        g.GetPointData().SetScalars(t)
    p = vtk.vtkFloatArray()
    p.SetName("pressure")
    for k in range(len(Z) - 1):
        for j in range(len(Y) - 1):
            for i in range(len(X) - 1):
                p.InsertNextValue(1000 + i + 10 * j + 100 * k + 0.5)
    g.GetCellData().SetScalars(p)
    return g


COMPRESSORS = {
    "none": lambda w: w.SetCompressorTypeToNone(),
    "zlib": lambda w: w.SetCompressorTypeToZLib(),
    "lz4": lambda w: w.SetCompressorTypeToLZ4(),
    "lzma": lambda w: w.SetCompressorTypeToLZMA(),
}

MODES = {
    "appended_raw": lambda w: (w.SetDataModeToAppended(), w.SetEncodeAppendedData(0)),
    "appended_base64": lambda w: (w.SetDataModeToAppended(), w.SetEncodeAppendedData(1)),
    "binary": lambda w: w.SetDataModeToBinary(),
}


def write(name, data, compressor, mode, big_endian=False, uint64=False):
    w = vtk.vtkXMLRectilinearGridWriter()
    w.SetInputData(data)
    w.SetFileName(os.path.join(HERE, name))
    COMPRESSORS[compressor](w)
    MODES[mode](w)
    if big_endian:
        w.SetByteOrderToBigEndian()
    if uint64:
        w.SetHeaderTypeToUInt64()
    if not w.Write():
        sys.exit("VTK failed to write " + name)


def main():
    points = grid(True)
    cells = grid(False)
    for c in COMPRESSORS:
        for m in MODES:
            write("vtk_%s_%s.vtr" % (c, m), points, c, m)
        write("vtk_cells_%s.vtr" % c, cells, c, "binary")
    write("vtk_zlib_appended_raw_bigendian_uint64.vtr", points, "zlib", "appended_raw", big_endian=True,
          uint64=True)
    ascii_writer = vtk.vtkXMLRectilinearGridWriter()
    ascii_writer.SetInputData(points)
    ascii_writer.SetDataModeToAscii()
    ascii_writer.SetFileName(os.path.join(HERE, "vtk_ascii.vtr"))
    ascii_writer.Write()
    print("VTK", vtk.vtkVersion.GetVTKVersion(), "wrote the fixtures into", HERE)


if __name__ == "__main__":
    main()
