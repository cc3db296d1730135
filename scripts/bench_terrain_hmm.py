#!/usr/bin/python3
# SPDX-License-Identifier: AGPL-3.0-or-later
"""Terrain meshes against hmm (fogleman/hmm, Garland-Heckbert greedy insertion) in one run.

For each true max error eps (default 1 2 5 10 20 m) on the sample DEM: `splinewave mesh DEM -o
m.obj --epsilon eps --json` (our default mesher, plus any --extra flags) and `hmm DEM.png out.stl
-e eps' -z 65535` alternately, --runs times each; prints medians. Our time is the report's
`insert` timing (lattice evaluation + meshing + the triangle mesh; reading the GeoTIFF, the
B-spline fit, the error check and writing are outside it), hmm's is its own "triangulating"
line (meshing + point/triangle lists; loading the PNG and writing the STL are outside it); both
wall clock. Beside them: CPU times — ours over the insertion (`insert_cpu`, all threads; ours
runs on every core), hmm's whole process (an upper bound of its meshing's, which runs on one) —
and the wall times of both whole commands. hmm reads a 16-bit PNG (made here from the
GeoTIFF, heights minus the minimum, exact for integer DEMs up to 65,535 m of relief), so its
error threshold is eps / 65535; its true max error is measured here on its STL against every
DEM sample (ours is the report's max_error, against every sample).

With --large, also the DEM mirrored 10 x 10 (4030 x 3440 = 13.9 M samples, made in --work) at
5 m: our triangles, times and peak memory (and hmm's, when given).

Usage: scripts/bench_terrain_hmm.py --hmm /work/scratch/hmm/hmm [--build build] [--runs 5]
       [--eps 1 2 5 10 20] [--extra "--mesher quadtree"] [--large] [--work DIR]
Needs Debian's /usr/bin/python3 (numpy, GDAL's osgeo). Without hmm (no --hmm, or not
executable) it says so and prints our side only.
"""
import argparse
import json
import os
import re
import shlex
import statistics
import struct
import subprocess
import sys
import tempfile
import time
import zlib

try:
    import numpy as np
    from osgeo import gdal
except ImportError:
    sys.exit("bench_terrain_hmm.py needs numpy and GDAL's Python module: run it with /usr/bin/python3")

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
DEM = os.path.join(ROOT, "sample_data", "terrain", "jacksboro_fault_dem.tif")


def read_dem(path):
    ds = gdal.Open(path)
    return ds.GetRasterBand(1).ReadAsArray().astype(np.float64)


def write_png16(path, heights):
    """A 16-bit greyscale PNG of integer heights 0 … 65535 (rows top to bottom)."""
    h, w = heights.shape
    raw = np.zeros((h, 1 + 2 * w), dtype=np.uint8)
    raw[:, 1:] = heights.astype(">u2").view(np.uint8).reshape(h, 2 * w)
    def chunk(kind, data):
        return struct.pack(">I", len(data)) + kind + data + struct.pack(">I", zlib.crc32(kind + data) & 0xFFFFFFFF)
    png = b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", struct.pack(">IIBBBBB", w, h, 16, 0, 0, 0, 0))
    png += chunk(b"IDAT", zlib.compress(raw.tobytes(), 6)) + chunk(b"IEND", b"")
    with open(path, "wb") as f:
        f.write(png)


def write_tif(path, values):
    drv = gdal.GetDriverByName("GTiff")
    ds = drv.Create(path, values.shape[1], values.shape[0], 1, gdal.GDT_Int16)
    ds.GetRasterBand(1).WriteArray(values.astype(np.int16))
    ds.FlushCache()


def png_of(values, path):
    lo = values.min()
    shifted = values - lo
    if np.all(shifted == np.round(shifted)) and shifted.max() <= 65535:
        scale = 1.0
    else:
        scale = 65535.0 / max(shifted.max(), 1e-300)
    write_png16(path, np.round(shifted * scale))
    return lo, scale


def stl_max_error(path, values, lo, scale):
    """Max vertical error of hmm's binary STL against every sample (hmm writes y = H − 1 − row)."""
    with open(path, "rb") as f:
        f.seek(80)
        n = struct.unpack("<I", f.read(4))[0]
        rec = np.frombuffer(f.read(50 * n), dtype=np.dtype([("n", "<f4", 3), ("v", "<f4", (3, 3)), ("a", "<u2")]))
    tri = rec["v"].astype(np.float64)
    hgt, wid = values.shape
    err = np.full(values.shape, -1.0)
    for t in tri:
        x, y, z = t[:, 0], (hgt - 1) - t[:, 1], t[:, 2] / scale + lo
        det = (x[1] - x[0]) * (y[2] - y[0]) - (x[2] - x[0]) * (y[1] - y[0])
        if det == 0:
            continue
        x0, x1 = int(np.ceil(x.min())), int(np.floor(x.max()))
        y0, y1 = int(np.ceil(y.min())), int(np.floor(y.max()))
        gx, gy = np.meshgrid(np.arange(x0, x1 + 1), np.arange(y0, y1 + 1))
        w1 = ((gx - x[0]) * (y[2] - y[0]) - (x[2] - x[0]) * (gy - y[0])) / det
        w2 = ((x[1] - x[0]) * (gy - y[0]) - (gx - x[0]) * (y[1] - y[0])) / det
        inside = (w1 >= -1e-9) & (w2 >= -1e-9) & (1 - w1 - w2 >= -1e-9)
        zi = z[0] + w1 * (z[1] - z[0]) + w2 * (z[2] - z[0])
        e = np.where(inside, np.abs(zi - values[y0:y1 + 1, x0:x1 + 1]), -1.0)
        np.maximum(err[y0:y1 + 1, x0:x1 + 1], e, out=err[y0:y1 + 1, x0:x1 + 1])
    uncovered = int((err < 0).sum())
    return float(err.max()), uncovered


def run_measured(cmd):
    """Runs cmd; returns (stdout, wall seconds, CPU seconds of the process: user + system)."""
    with tempfile.TemporaryFile() as err:
        start = time.perf_counter()
        p = subprocess.Popen(cmd, stdout=subprocess.PIPE, stderr=err)
        out = p.stdout.read()
        _, status, usage = os.wait4(p.pid, 0)
        p.returncode = os.waitstatus_to_exitcode(status)
        wall = time.perf_counter() - start
        if p.returncode != 0:
            err.seek(0)
            sys.exit(f"failed ({p.returncode}): {shlex.join(cmd)}\n{err.read().decode()}")
    return out.decode(), wall, usage.ru_utime + usage.ru_stime


def peak_rss_mb(cmd):
    p = subprocess.Popen(cmd, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    _, status, usage = os.wait4(p.pid, 0)
    if status != 0:
        sys.exit(f"failed: {shlex.join(cmd)}")
    return usage.ru_maxrss / 1024.0


def ours(bin_, dem, eps, work, extra):
    cmd = [bin_, "mesh", dem, "-o", os.path.join(work, "m.obj"), "--epsilon", str(eps), "--json"] + extra
    out, wall, cpu = run_measured(cmd)
    j = json.loads(out)
    return {"tri": j["triangles"], "ms": j["timings_ms"]["insert"], "cpu": j["timings_ms"].get("insert_cpu", float("nan")),
            "wall": wall, "err": j["max_error"], "mesher": j.get("mesher", "?"), "cmd": cmd}


def hmm(hmm_bin, png, eps, scale, work):
    stl = os.path.join(work, "h.stl")
    cmd = [hmm_bin, png, stl, "-z", "65535", "-e", repr(eps * scale / 65535.0)]
    out, wall, cpu = run_measured(cmd)
    ms = 1000.0 * float(re.search(r"triangulating\.\.\. ([0-9.e+-]+)s", out).group(1))
    tri = int(re.search(r"triangles = (\d+)", out).group(1))
    return {"tri": tri, "ms": ms, "cpu": 1000.0 * cpu, "wall": wall, "stl": stl, "cmd": cmd}


def median(rows, key):
    return statistics.median(r[key] for r in rows)


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--hmm", default=os.environ.get("HMM", ""), help="path of the hmm executable")
    ap.add_argument("--build", default=os.path.join(ROOT, "build"))
    ap.add_argument("--runs", type=int, default=5)
    ap.add_argument("--eps", type=float, nargs="+", default=[1, 2, 5, 10, 20])
    ap.add_argument("--extra", default="", help="extra flags for splinewave mesh")
    ap.add_argument("--large", action="store_true", help="also the 10 x 10 mirrored DEM at 5 m")
    ap.add_argument("--large-runs", type=int, default=3)
    ap.add_argument("--work", default="", help="folder for the PNG, the mirrored DEM and outputs (default: a temp dir)")
    a = ap.parse_args()
    bin_ = os.path.join(a.build, "bin", "splinewave")
    if not os.access(bin_, os.X_OK):
        sys.exit(f"no {bin_}: build the splinewave target first")
    have_hmm = bool(a.hmm) and os.access(a.hmm, os.X_OK)
    if not have_hmm:
        print(f"hmm not found ({a.hmm or 'no --hmm given'}): build fogleman/hmm in a scratch folder and pass "
              "--hmm PATH; printing splinewave's side only", file=sys.stderr)
    extra = shlex.split(a.extra)
    work = a.work or tempfile.mkdtemp(prefix="bench_terrain_hmm_")
    os.makedirs(work, exist_ok=True)
    values = read_dem(DEM)
    png = os.path.join(work, "dem.png")
    lo, scale = png_of(values, png)
    load = os.getloadavg()
    commit = subprocess.run(["git", "-C", ROOT, "rev-parse", "--short", "HEAD"], capture_output=True, text=True).stdout.strip()
    print(f"{time.strftime('%Y-%m-%d %H:%M UTC', time.gmtime())}, commit {commit}, load {load[0]:.2f} {load[1]:.2f}, "
          f"medians of {a.runs}; ours: {shlex.join([bin_, 'mesh', DEM, '-o', 'm.obj', '--epsilon', 'E', '--json'] + extra)}"
          + (f"; hmm: {a.hmm} dem.png h.stl -z 65535 -e E/65535" if have_hmm else ""))
    print()
    print("| ε (m) | ours: triangles | ours: max error (m) | ours: time (ms) | hmm: triangles | hmm: max error (m) | "
          "hmm: time (ms) | triangles ÷ hmm | time ÷ hmm | CPU ours / hmm whole process (ms) | wall of the commands ours / hmm (s) |")
    print("|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|")
    for eps in a.eps:
        mine, theirs = [], []
        for _ in range(a.runs):
            mine.append(ours(bin_, DEM, eps, work, extra))
            if have_hmm:
                theirs.append(hmm(a.hmm, png, eps, scale, work))
        t, ms = mine[0]["tri"], median(mine, "ms")
        row = f"| {eps:g} | {t:,} | {mine[0]['err']:.4f} | {ms:.1f} |"
        if have_hmm:
            herr, unc = stl_max_error(theirs[-1]["stl"], values, lo, scale)
            ht, hms = theirs[0]["tri"], median(theirs, "ms")
            row += (f" {ht:,} | {herr:.4f}{' (' + str(unc) + ' uncovered)' if unc else ''} | {hms:.1f} | "
                    f"{t / ht:.3f} | {ms / hms:.3f} | {median(mine, 'cpu'):.0f} / {median(theirs, 'cpu'):.0f} | "
                    f"{median(mine, 'wall'):.2f} / {median(theirs, 'wall'):.2f} |")
        else:
            row += " – | – | – | – | – | – | – |"
        print(row, flush=True)
    print(f"\nours: mesher {mine[0]['mesher']}")
    if a.large:
        big = os.path.join(work, "dem_mirrored_10x10.tif")
        if not os.path.exists(big):
            tile = np.block([[values, values[:, ::-1]], [values[::-1, :], values[::-1, ::-1]]])
            write_tif(big, np.tile(tile, (5, 5)))
        bvals = read_dem(big)
        print(f"\nMirrored DEM {bvals.shape[1]} x {bvals.shape[0]} = {bvals.size / 1e6:.1f} M samples at ε = 5 m "
              f"(medians of {a.large_runs}):\n")
        print("| mesher | triangles | max error (m) | meshing time (s) | whole command (s) | peak RSS (GB) |")
        print("|---|---:|---:|---:|---:|---:|")
        runs = [ours(bin_, big, 5, work, extra) for _ in range(a.large_runs)]
        rss = peak_rss_mb(runs[0]["cmd"])
        print(f"| splinewave ({runs[0]['mesher']}) | {runs[0]['tri']:,} | {runs[0]['err']:.4f} | "
              f"{median(runs, 'ms') / 1000:.2f} | {median(runs, 'wall'):.2f} | {rss / 1024:.2f} |", flush=True)
        if have_hmm:
            bpng = os.path.join(work, "dem_mirrored.png")
            blo, bscale = png_of(bvals, bpng)
            hr = [hmm(a.hmm, bpng, 5, bscale, work) for _ in range(a.large_runs)]
            hrss = peak_rss_mb(hr[0]["cmd"])
            print(f"| hmm | {hr[0]['tri']:,} | – | {median(hr, 'ms') / 1000:.2f} | {median(hr, 'wall'):.2f} | "
                  f"{hrss / 1024:.2f} |")
        print(f"\nsamples ×{bvals.size / values.size:.1f} (403 x 344 → {bvals.shape[1]} x {bvals.shape[0]})")


if __name__ == "__main__":
    main()
