#!/usr/bin/env python3
# SPDX-License-Identifier: AGPL-3.0-or-later
"""Scale benchmark (issue 12): wall time and peak RSS of every command on the DEM at 1x, 10x and
100x the samples and the MRI at 1x and 8x, against the bounds the issue sets (peak RSS at most
4x the float32 size of the input for compress / decompress / iso; mesh / region 4x plus their
output; time per sample flat within 1.5x across sizes), plus the studio's first picture
(--screenshot --channels 1) and all channels (--screenshot) under Xvfb.

Usage: /usr/bin/python3 scripts/bench_scale.py [--build build] [--large build/large]
           [--only dem|mri] [--skip-studio] [--timeout S] [--markdown]
The large data comes from `scripts/make_sample_data.py --large` (made here if missing).
Prints a Markdown table (docs/benchmarks-scale.md holds a dated run).
"""
import argparse
import json
import os
import re
import shutil
import subprocess
import sys
import tempfile
import time

ROOT = os.path.normpath(os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))


def measure(cmd, timeout, env=None):
    """(wall seconds, peak RSS bytes, ok, stderr tail) of cmd under /usr/bin/time; its stdout in measure.stdout."""
    timed = ["/usr/bin/time", "-f", "%e %M"] + cmd
    start = time.monotonic()
    try:
        p = subprocess.run(timed, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, timeout=timeout, env=env)
        measure.stdout = p.stdout
    except subprocess.TimeoutExpired:
        return time.monotonic() - start, None, False, "timeout after %d s" % timeout
    lines = p.stderr.strip().splitlines()
    try:
        wall, kb = lines[-1].split()
        return float(wall), int(kb) * 1024, p.returncode == 0, "\n".join(lines[-3:-1])
    except (IndexError, ValueError):
        return time.monotonic() - start, None, False, p.stderr[-300:]


def datasets(large, only):
    dem = os.path.join(ROOT, "sample_data", "terrain", "jacksboro_fault_dem.tif")
    mri = os.path.join(ROOT, "sample_data", "volume", "colin27_t1_1mm.nii.gz")
    out = []
    if only in (None, "dem"):
        out += [("DEM 1x", dem, (403, 344), "dem"), ("DEM 10x", os.path.join(large, "dem_10x.tif"), (2015, 688), "dem"),
                ("DEM 100x", os.path.join(large, "dem_100x.tif"), (4030, 3440), "dem")]
    if only in (None, "mri"):
        out += [("MRI 1x", mri, (181, 217, 181), "mri"), ("MRI 8x", os.path.join(large, "mri_8x.nii.gz"), (362, 434, 362), "mri")]
    return out


def commands(kind, bin_, src, tmp, dims):
    """(name, command, output whose size the bound allows, or None) per command."""
    swv = os.path.join(tmp, "s.swv")
    out = lambda name: os.path.join(tmp, name)
    # What a view zoomed in on the middle third evaluates: the B-spline there, at most 1280 points a side.
    third = ",".join("%d:%d" % (n // 3, 2 * n // 3) for n in dims)
    if kind == "dem":
        return [("compress", [bin_, "compress", src, "-o", swv], None),
                ("decompress", [bin_, "decompress", swv, "-o", out("back.tif")], None),
                ("decompress --window (middle third, ≤ 1280 points a side)",
                 [bin_, "decompress", swv, "-o", out("win.tif"), "--window", third, "--max-side", "1280"], None),
                ("iso --tau 500", [bin_, "iso", swv, "-o", out("iso.obj"), "--tau", "500"], None),
                ("mesh --epsilon 5", [bin_, "mesh", swv, "-o", out("m.obj"), "--epsilon", "5"], out("m.obj")),
                ("region --tau 500", [bin_, "region", swv, "-o", out("r.obj"), "--tau", "500"], out("r.obj"))]
    return [("compress", [bin_, "compress", src, "-o", swv], None),
            ("decompress", [bin_, "decompress", swv, "-o", out("back.nii.gz")], None),
            ("iso --tau 40", [bin_, "iso", swv, "-o", out("iso.obj"), "--tau", "40"], None),
            ("mesh (tetrahedra)", [bin_, "mesh", swv, "-o", out("m.vtu")], out("m.vtu")),
            ("region --tau 40", [bin_, "region", swv, "-o", out("r.vtu"), "--tau", "40"], out("r.vtu"))]


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--build", default=os.path.join(ROOT, "build"))
    ap.add_argument("--large", default=None)
    ap.add_argument("--only", choices=["dem", "mri"])
    ap.add_argument("--skip-studio", action="store_true")
    ap.add_argument("--skip", action="append", default=[], help="skip commands starting with this (repeatable)")
    ap.add_argument("--timeout", type=int, default=1200)
    a = ap.parse_args()
    bin_ = os.path.join(a.build, "bin", "splinewave")
    studio = os.path.join(a.build, "bin", "splinewave-studio")
    large = a.large or os.path.join(a.build, "large")
    if not os.path.exists(os.path.join(large, "mri_8x.nii.gz")):
        subprocess.run([sys.executable, os.path.join(ROOT, "scripts", "make_sample_data.py"), "--large", large,
                        "--splinewave", bin_], check=True)
    xvfb = shutil.which("xvfb-run")
    rev = subprocess.run(["git", "-C", ROOT, "rev-parse", "--short", "HEAD"], capture_output=True, text=True).stdout.strip()
    print("# bench_scale: %s, commit %s, %d cores, load %.2f" % (time.strftime("%Y-%m-%d %H:%M"), rev, os.cpu_count(),
                                                              os.getloadavg()[0]))
    print()
    # The process's own footprint (GDAL, NIfTI, OpenMesh, … loaded): `splinewave settings`.
    _, base, _, _ = measure([bin_, "settings"], 60)
    base = base or 0
    print("Peak RSS less the %.0f MB of `splinewave settings` (the libraries loaded) is compared with the" % (base / 1e6))
    print("float32 size of the input.")
    print()
    print("| data | samples | command | wall s | µs / sample | peak RSS MB | (RSS − base) / float32 | bound | within |")
    print("|---|---:|---|---:|---:|---:|---:|---:|---|")
    for label, src, dims, kind in datasets(large, a.only):
        n = 1
        for d in dims:
            n *= d
        f32 = 4.0 * n
        with tempfile.TemporaryDirectory() as tmp:
            cmds = commands(kind, bin_, src, tmp, dims)
            if not a.skip_studio and xvfb:
                swv = os.path.join(tmp, "s.swv")
                png = os.path.join(tmp, "shot.png")
                x = [xvfb, "-a", "-s", "-screen 0 1600x1000x24"]
                cmds += [("studio --first-picture of the grid file", x + [studio, "--screenshot", png, "--first-picture", src], False),
                         ("studio --screenshot --channels 1", x + [studio, "--screenshot", png, "--channels", "1", swv], False),
                         ("studio --screenshot (all channels)", x + [studio, "--screenshot", png, swv], False)]
            for name, cmd, output in cmds:
                if any(name.startswith(s) for s in a.skip):
                    continue
                wall, rss, ok, err = measure(cmd, a.timeout)
                if rss is None or not ok:
                    print("| %s | %d | %s | %s | | | | | failed: %s |" % (label, n, name, "%.1f" % wall, err.replace("|", "/")[:120]))
                    sys.stdout.flush()
                    continue
                # output: a path (the bound allows its size), None (4× alone), False (no bound: the studio)
                extra = os.path.getsize(output) if output and os.path.exists(output) else 0
                ratio = (rss - base) / f32
                bound = "" if output is False else ("4× + output" if output else "4×")
                within = "" if output is False else ("yes" if rss - base <= 4 * f32 + extra else "no")
                m = re.search(r"first picture of .* in ([0-9.]+) ms", getattr(measure, "stdout", "") or "")
                if m:  # the studio's own clock: opening to a rendered picture, without the process start
                    within = "picture in %.0f ms" % float(m.group(1))
                print("| %s | %d | %s | %.2f | %.3f | %.0f | %.1f | %s | %s |" %
                      (label, n, name, wall, 1e6 * wall / n, rss / 1e6, ratio, bound, within))
                sys.stdout.flush()


if __name__ == "__main__":
    main()
