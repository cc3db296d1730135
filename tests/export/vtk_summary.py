#!/usr/bin/env python3
# SPDX-License-Identifier: AGPL-3.0-or-later
"""Reads a .vtu with VTK's own reader (python3-vtk9) and prints one JSON object:
points, cells, counts per VTK cell type, the point-data array "value" (min, max, sum), the
summed tetrahedron volume, the summed triangle area and the number of tetrahedra with
non-positive volume. Used by the export tests to check files independently of our writer."""
import json
import sys

import vtk


def main(path):
    reader = vtk.vtkXMLUnstructuredGridReader()
    reader.SetFileName(path)
    reader.Update()
    if reader.GetErrorCode() != 0:
        print(json.dumps({"error": "vtk reader error %d" % reader.GetErrorCode()}))
        return 1
    ug = reader.GetOutput()
    counts = {}
    tet_volume = 0.0
    tri_area = 0.0
    bad_tets = 0
    for c in range(ug.GetNumberOfCells()):
        cell = ug.GetCell(c)
        t = cell.GetCellType()
        counts[str(t)] = counts.get(str(t), 0) + 1
        pts = cell.GetPoints()
        if t == vtk.VTK_TETRA:
            p = [pts.GetPoint(i) for i in range(4)]
            v = vtk.vtkTetra.ComputeVolume(*p)
            tet_volume += v
            if v <= 0:
                bad_tets += 1
        elif t == vtk.VTK_TRIANGLE:
            p = [pts.GetPoint(i) for i in range(3)]
            tri_area += vtk.vtkTriangle.TriangleArea(*p)
    values = ug.GetPointData().GetArray("value")
    out = {
        "points": ug.GetNumberOfPoints(),
        "cells": ug.GetNumberOfCells(),
        "types": counts,
        "tet_volume": tet_volume,
        "triangle_area": tri_area,
        "nonpositive_tets": bad_tets,
    }
    if values is not None:
        vals = [values.GetValue(i) for i in range(values.GetNumberOfTuples())]
        out["value_min"] = min(vals) if vals else 0.0
        out["value_max"] = max(vals) if vals else 0.0
        out["value_sum"] = sum(vals)
    bounds = ug.GetBounds()
    out["bounds"] = list(bounds)
    print(json.dumps(out))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1]))
