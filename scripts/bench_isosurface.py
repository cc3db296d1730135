#!/usr/bin/python3
# SPDX-License-Identifier: AGPL-3.0-or-later
"""Isosurface benchmark on the MRI (paper §5.2, Figs. 19, 20): the B-spline marching tetrahedra at
full resolution, linear marching tetrahedra and marching cubes of splinewave (through
tests/bench/isosurface_bench), against VTK's vtkMarchingCubes and vtkFlyingEdges3D, on the same
cores in one run; prints a markdown table (triangles, vertices, best time of N rounds).

Usage: scripts/bench_isosurface.py [--bench build/bin/isosurface_bench]
       [--volume sample_data/volume/colin27_t1_1mm.nii.gz] [--tau 40] [--rounds 3] [--threads 1]
Needs python3-vtk9 (Debian's /usr/bin/python3). Rounds alternate VTK and splinewave so that both
see the same machine load; both are timed warm (VTK's filters after the first round reuse this
process's freed heap, splinewave's bench runs each method twice in its process); the process and its children are pinned to --threads CPUs, VTK runs
its SMP tools on that many threads (STDThread backend; Sequential for 1) and splinewave's
extraction as many.
"""
import os
import sys

try:
    import vtk  # Debian's python3-vtk9: run with /usr/bin/python3 (the shebang) if pyenv shadows it
except ImportError:
    sys.exit("bench_isosurface.py needs VTK's Python module: apt-get install python3-vtk9, run with /usr/bin/python3")

import argparse
import json
import subprocess
import time

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


def use_threads(n):
    vtk.vtkMultiThreader.SetGlobalMaximumNumberOfThreads(n)
    vtk.vtkSMPTools.SetBackend("Sequential" if n == 1 else "STDThread")
    vtk.vtkSMPTools.Initialize(n)
    if hasattr(os, "sched_setaffinity"):
        cpus = sorted(os.sched_getaffinity(0))
        os.sched_setaffinity(0, set(cpus[:n]))


def read_volume(path):
    reader = vtk.vtkNIFTIImageReader()
    reader.SetFileName(path)
    reader.Update()
    image = vtk.vtkImageData()
    image.DeepCopy(reader.GetOutput())
    return image


def time_vtk(filter_class, image, tau):
    f = filter_class()
    f.SetInputData(image)
    f.SetValue(0, tau)
    start = time.perf_counter()
    f.Update()
    ms = 1000.0 * (time.perf_counter() - start)
    out = f.GetOutput()
    return ms, out.GetNumberOfPolys(), out.GetNumberOfPoints()


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--bench", default=os.path.join(ROOT, "build", "bin", "isosurface_bench"))
    parser.add_argument("--volume", default=os.path.join(ROOT, "sample_data", "volume", "colin27_t1_1mm.nii.gz"))
    parser.add_argument("--tau", type=float, default=40.0)
    parser.add_argument("--rounds", type=int, default=3)
    parser.add_argument("--threads", type=int, default=1)
    args = parser.parse_args()
    if not os.path.exists(args.bench):
        sys.exit(f"{args.bench}: not built (cmake --build build --target isosurface_bench)")
    use_threads(max(1, args.threads))
    image = read_volume(args.volume)

    best = {}  # name -> (ms, triangles, vertices)
    extra = {}  # name -> TriMesh conversion ms
    interpolation = None

    def keep(name, ms, triangles, vertices):
        if name not in best or ms < best[name][0]:
            best[name] = (ms, triangles, vertices)

    for _ in range(args.rounds):
        keep("vtkMarchingCubes", *time_vtk(vtk.vtkMarchingCubes, image, args.tau))
        keep("vtkFlyingEdges3D", *time_vtk(vtk.vtkFlyingEdges3D, image, args.tau))
        # Two runs per method in the bench's process, the best kept: like VTK's filters in this
        # process after the first round, the second run finds its allocator warm (no fresh pages).
        run = subprocess.run([args.bench, args.volume, str(args.tau), "2", str(max(1, args.threads))], check=True, capture_output=True, text=True)
        result = json.loads(run.stdout)
        interpolation = min(interpolation or 1e300, result["interpolation_ms"])
        for key, m in result["methods"].items():
            keep(key, m["extract_ms"], m["triangles"], m["vertices"])
            extra[key] = min(extra.get(key, 1e300), m["to_trimesh_ms"])

    reference = best["vtkMarchingCubes"][0]
    labels = {
        "bspline": "splinewave B-spline marching tetrahedra (Kuhn lattice)",
        "bspline-mc": "splinewave B-spline marching cubes",
        "linear": "splinewave linear marching tetrahedra (Kuhn lattice)",
        "mc": "splinewave marching cubes (linear)",
        "vtkMarchingCubes": "VTK vtkMarchingCubes",
        "vtkFlyingEdges3D": "VTK vtkFlyingEdges3D",
    }
    dims = image.GetDimensions()
    print(f"Isosurface of {os.path.basename(args.volume)} ({dims[0]}×{dims[1]}×{dims[2]}) at τ = {args.tau:g}, "
          f"{args.threads} thread(s), best of {args.rounds} rounds")
    print()
    print("| method | triangles | vertices | time (ms) | × vtkMarchingCubes | + TriMesh (ms) |")
    print("|---|---:|---:|---:|---:|---:|")
    for key in ["bspline", "bspline-mc", "linear", "mc", "vtkMarchingCubes", "vtkFlyingEdges3D"]:
        ms, tris, verts = best[key]
        conversion = f"{extra[key]:.0f}" if key in extra else "–"
        print(f"| {labels[key]} | {tris:,} | {verts:,} | {ms:.0f} | {ms / reference:.2f} | {conversion} |")
    print()
    b = best["bspline"][0]
    print(f"B-spline interpolation of the samples (once per volume, not in the times above): {interpolation:.0f} ms; "
          f"B-spline isosurface including it: {b + interpolation:.0f} ms = {(b + interpolation) / reference:.2f} × "
          f"vtkMarchingCubes.")


if __name__ == "__main__":
    main()
