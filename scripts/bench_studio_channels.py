#!/usr/bin/python3
# SPDX-License-Identifier: AGPL-3.0-or-later
"""Per-channel cost of the studio's progressive terrain mesh (issue 14 item 2): the sample DEM at
ε0 = 2 m (absolute; a project file), played one channel at a time by
`splinewave-studio PROJECT --screenshot OUT.png --channel-costs` under Xvfb. Each channel's
refinement, mesh (since 2026-12-25 the snapshot of the step's lattice triangles and heights: the
OpenMesh mesh is built only when an export or a panel needs it; before, the OpenMesh mesh, made
while another thread built the display mesh) and viewport geometry (thread CPU ms), applying it
on the GUI thread (the viewport taking its geometry, the statistics), and the channel's total:
wall time on the worker (its grid, PSNR, … included) plus applying it, and the CPU time of all
of it. Medians of --runs runs, and the
largest total wall time.
Compare with `splinewave mesh DEM --progressive --epsilon 2 --json` (steps[].refine_ms).

Usage: scripts/bench_studio_channels.py [--build build] [--dem sample_data/terrain/jacksboro_fault_dem.tif]
       [--epsilon 2] [--runs 5] [--size 1280x800]
"""
import argparse
import json
import os
import shutil
import statistics
import subprocess
import sys
import tempfile
import time

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
KEYS = ["refine_cpu_ms", "mesh_cpu_ms", "geometry_cpu_ms", "apply_ms", "total_ms", "total_cpu_ms"]


def run_once(studio, project, png, size, xvfb):
    cmd = [xvfb, "-a", "-s", "-screen 0 1600x1000x24", studio, project, "--screenshot", png, "--size", size,
           "--channel-costs"]
    p = subprocess.run(cmd, capture_output=True, text=True, timeout=600)
    if p.returncode != 0:
        sys.exit("studio failed (%d): %s" % (p.returncode, p.stderr.strip()[-400:]))
    return [json.loads(line) for line in p.stdout.splitlines() if line.startswith("{")]


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--build", default=os.path.join(ROOT, "build"))
    ap.add_argument("--dem", default=os.path.join(ROOT, "sample_data", "terrain", "jacksboro_fault_dem.tif"))
    ap.add_argument("--epsilon", type=float, default=2.0)
    ap.add_argument("--runs", type=int, default=5)
    ap.add_argument("--size", default="1280x800")
    a = ap.parse_args()
    studio = os.path.join(a.build, "bin", "splinewave-studio")
    xvfb = shutil.which("xvfb-run")
    if not xvfb:
        sys.exit("bench_studio_channels.py needs xvfb-run")
    rev = subprocess.run(["git", "-C", ROOT, "rev-parse", "--short", "HEAD"], capture_output=True, text=True).stdout.strip()
    with tempfile.TemporaryDirectory() as tmp:
        project = os.path.join(tmp, "dem.swproj")
        with open(project, "w") as f:
            json.dump({"format": "splinewave-studio-project", "version": 2, "dataset": os.path.abspath(a.dem),
                       "reconstruction": {"epsilon": a.epsilon, "epsilon_rel": None, "progressive": True}}, f)
        runs = []
        for _ in range(a.runs):
            runs.append(run_once(studio, project, os.path.join(tmp, "shot.png"), a.size, xvfb))
    print("# bench_studio_channels: %s, commit %s, %s, ε0 = %g, %d runs, load %.2f" %
          (time.strftime("%Y-%m-%d %H:%M"), rev, os.path.basename(a.dem), a.epsilon, a.runs, os.getloadavg()[0]))
    print()
    print("| channel | triangles | refine CPU ms | mesh CPU ms | geometry CPU ms | apply ms | total wall ms | total CPU ms | "
          "total wall ms (max) |")
    print("|---:|---:|---:|---:|---:|---:|---:|---:|---:|")
    for i, first in enumerate(runs[0]):
        rows = [r[i] for r in runs if i < len(r)]
        med = {k: statistics.median(row[k] for row in rows) for k in KEYS}
        print("| %d | %d | %.1f | %.1f | %.1f | %.1f | %.1f | %.1f | %.1f |" %
              (first["channels"], first["triangles"], med["refine_cpu_ms"], med["mesh_cpu_ms"], med["geometry_cpu_ms"],
               med["apply_ms"], med["total_ms"], med["total_cpu_ms"], max(row["total_ms"] for row in rows)))


if __name__ == "__main__":
    main()
