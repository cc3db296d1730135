#!/usr/bin/env python3
# SPDX-License-Identifier: AGPL-3.0-or-later
"""Reads a mesh file with VTK's own reader for its extension (python3-vtk9: vtkOBJReader,
vtkXMLUnstructuredGridReader, vtkXMLPolyDataReader, vtkPLYReader, vtkSTLReader) and prints one
JSON object: points, triangles, polylines, the point-data array "value" (min, max) if present,
bounds and the summed triangle area. With --compare REF, the triangles' corners (in file order,
with their winding) are compared with those of REF read the same way, and the largest corner
distance relative to the bounding-box size is printed as "max_corner_rel_diff" (the writers emit
triangles in the same order in every format). Used by the export tests to check files
independently of our writers."""
import json
import os
import sys

import vtk
from vtk.util import numpy_support
import numpy as np

READERS = {
    ".obj": vtk.vtkOBJReader,
    ".vtu": vtk.vtkXMLUnstructuredGridReader,
    ".vtp": vtk.vtkXMLPolyDataReader,
    ".ply": vtk.vtkPLYReader,
    ".stl": vtk.vtkSTLReader,
}


def read(path):
    ext = os.path.splitext(path)[1].lower()
    reader = READERS[ext]()
    reader.SetFileName(path)
    if ext == ".stl":
        reader.MergingOff()  # keep every stored triangle (merging drops degenerate ones)
    reader.Update()
    if reader.GetErrorCode() != 0:
        raise SystemExit(json.dumps({"error": "vtk reader error %d" % reader.GetErrorCode()}))
    return reader.GetOutput()


def cells(array):
    """(offsets, connectivity) of a vtkCellArray as numpy arrays."""
    return (numpy_support.vtk_to_numpy(array.GetOffsetsArray()).astype(np.int64),
            numpy_support.vtk_to_numpy(array.GetConnectivityArray()).astype(np.int64))


def geometry(data):
    """(T, 3, 3) triangle corners in cell order and the number of polylines."""
    points = numpy_support.vtk_to_numpy(data.GetPoints().GetData()).astype(float) if data.GetNumberOfPoints() else np.zeros((0, 3))
    if isinstance(data, vtk.vtkPolyData):
        offsets, conn = cells(data.GetPolys())
        sizes = np.diff(offsets)
        lines = data.GetLines().GetNumberOfCells()
        tri = sizes == 3
    else:
        offsets, conn = cells(data.GetCells())
        types = numpy_support.vtk_to_numpy(data.GetCellTypesArray())
        tri = types == vtk.VTK_TRIANGLE
        lines = int(np.count_nonzero((types == vtk.VTK_POLY_LINE) | (types == vtk.VTK_LINE)))
    starts = offsets[:-1][tri]
    ids = np.stack([conn[starts], conn[starts + 1], conn[starts + 2]], axis=1)
    return points[ids], lines


def summary(data):
    corners, lines = geometry(data)
    area = 0.5 * np.linalg.norm(np.cross(corners[:, 1] - corners[:, 0], corners[:, 2] - corners[:, 0]), axis=1).sum()
    out = {"points": data.GetNumberOfPoints(), "cells": data.GetNumberOfCells(), "triangles": int(len(corners)),
           "polylines": int(lines), "triangle_area": float(area), "bounds": list(data.GetBounds())}
    values = data.GetPointData().GetArray("value")
    if values is not None and values.GetNumberOfTuples() > 0:
        v = numpy_support.vtk_to_numpy(values)
        out["value_min"] = float(v.min())
        out["value_max"] = float(v.max())
    return out, corners


def main(argv):
    out, a = summary(read(argv[1]))
    if len(argv) == 4 and argv[2] == "--compare":
        b = summary(read(argv[3]))[1]
        if a.shape != b.shape:
            out["max_corner_rel_diff"] = float("inf")
        else:
            bounds = np.array(out["bounds"]).reshape(3, 2)
            size = max(float(np.linalg.norm(bounds[:, 1] - bounds[:, 0])), 1e-300)
            out["max_corner_rel_diff"] = float(np.abs(a - b).max() / size) if a.size else 0.0
    print(json.dumps(out))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
