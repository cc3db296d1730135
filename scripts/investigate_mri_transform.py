#!/usr/bin/env python3
# SPDX-License-Identifier: AGPL-3.0-or-later
"""Why is the cubic B-spline so far behind CDF 9/7 at equal N on the MRI? (issue 13, part 2)

N-term approximation without quantisation (31 bits), as in bench_compression.py section (5):
PSNR of keeping N coefficients with the greedy oracle, B-spline order 4 (cubic, the default) and 2
(linear), against CDF 9/7 (pywt bior4.4, symmetric extension) keeping its N largest — on the
sample MRI and on variants that each remove one candidate cause:

  mri          the sample MRI (float32 copy of the uint8 volume)
  mri-smooth   the MRI smoothed by a binomial [1 4 6 4 1]/16 filter on every axis: its noise and
               finest texture removed (interpolation amplifies noise: gain 3 at Nyquist for cubic)
  mri-clean0   the MRI with its background (value < 12) set to exactly 0 (the zero background)
  phantom      piecewise-constant ellipsoids of the head's values, no noise (sharp edges: ringing)
  phantom-soft the phantom smoothed as mri-smooth (the same edges, blurred over ~2 samples)

N is a fraction of the samples: 5.5 % and 24 % (the counts the 0.25 and 1 bpv rows kept on the MRI).
If the cubic gap shrinks on mri-smooth / phantom-soft, the cause is the high-frequency content
(noise, sharp edges) that the interpolating prefilter amplifies; if it stays on phantom-soft but
the linear one does not, it is the support; if it shrinks with mri-clean0, the background.

Usage: scripts/investigate_mri_transform.py [--binary build/bin/splinewave] [--work DIR]
       [--fractions 0.055,0.24] [--variants mri,mri-smooth,...]
Prints a markdown table (docs/benchmarks-compression.md, "MRI transform investigation").
Needs numpy and pywt (python3-numpy, python3-pywt). ~10-20 minutes on 2 cores.
"""
import os
import sys

from debian_python import require

np = require("numpy", "python3-numpy")

import argparse
import json
import math
import subprocess
import tempfile
import time

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


def run(cmd):
    p = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE)
    if p.returncode != 0:
        raise RuntimeError("%s failed (%d): %s" % (" ".join(cmd), p.returncode, p.stderr.decode(errors="replace")))
    return p.stdout


def write_raw(a, path):
    """a (C order = reversed dims) as float32 raw + JSON sidecar."""
    a.astype("<f4").tofile(path)
    with open(os.path.splitext(path)[0] + ".json", "w") as f:
        json.dump({"dims": list(reversed(a.shape)), "type": "float32", "byte_order": "little"}, f)


def read_raw(path):
    meta = json.load(open(os.path.splitext(path)[0] + ".json"))
    types = {"uint8": np.uint8, "int16": np.int16, "float32": np.float32, "float64": np.float64}
    a = np.fromfile(path, dtype=np.dtype(types[meta["type"]]).newbyteorder("<"))
    return a.astype(np.float64).reshape(list(reversed(meta["dims"])))


def psnr(orig, dec):
    rng = float(orig.max() - orig.min())
    rmse = float(np.sqrt(np.mean((dec - orig) ** 2)))
    return 20 * math.log10(rng / rmse) if rmse > 0 else float("inf")


def binomial(a):
    """[1 4 6 4 1]/16 along every axis, edges replicated."""
    k = np.array([1, 4, 6, 4, 1], dtype=np.float64) / 16
    for axis in range(a.ndim):
        pad = [(0, 0)] * a.ndim
        pad[axis] = (2, 2)
        p = np.pad(a, pad, mode="edge")
        n = a.shape[axis]
        a = sum(k[i] * np.take(p, range(i, i + n), axis=axis) for i in range(5))
    return a


def phantom(shape, mri):
    """Nested ellipsoids with the MRI's typical values (background, skin, skull, CSF, grey, white)."""
    z, y, x = np.meshgrid(*[np.linspace(-1, 1, n) for n in shape], indexing="ij")
    a = np.zeros(shape)
    levels = [np.percentile(mri[mri > 12], q) for q in (20, 95, 35, 60, 80)]
    for (r, v) in zip([0.92, 0.85, 0.78, 0.72, 0.5], levels):
        a[(x / r) ** 2 + (y / (r * 0.95)) ** 2 + (z / (r * 0.9)) ** 2 <= 1] = v
    # A few sharp inner structures (ventricles, nuclei).
    for cx, cy, cz, r, v in [(0.15, 0.1, 0.05, 0.12, levels[2]), (-0.15, 0.1, 0.05, 0.12, levels[2]),
                             (0.3, -0.2, -0.1, 0.08, levels[3]), (-0.3, -0.2, -0.1, 0.08, levels[3])]:
        a[((x - cx) ** 2 + (y - cy) ** 2 + (z - cz) ** 2) <= r * r] = v
    return a


def cdf97(a, n):
    import pywt
    lev = min(5, pywt.dwtn_max_level(a.shape, "bior4.4"))
    arr, sl = pywt.coeffs_to_array(pywt.wavedecn(a, "bior4.4", mode="symmetric", level=lev))
    t = np.partition(np.abs(arr).ravel(), arr.size - n)[arr.size - n]
    rec = pywt.waverecn(pywt.array_to_coeffs(np.where(np.abs(arr) >= t, arr, 0), sl, output_format="wavedecn"),
                        "bior4.4", mode="symmetric")[tuple(slice(0, d) for d in a.shape)]
    return psnr(a, rec)


def bspline(binary, raw, a, n, order, work, tag):
    swv = os.path.join(work, tag + ".swv")
    out = os.path.join(work, tag + "_dec.raw")
    run([binary, "compress", raw, "-o", swv, "--count", str(n), "--bits", "31", "--oracle", "greedy",
         "--order", str(order), "--levels", "3", "--json"])
    run([binary, "decompress", swv, "-o", out])
    return psnr(a, read_raw(out))


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--binary", default=os.path.join(ROOT, "build", "bin", "splinewave"))
    ap.add_argument("--work", default=None)
    ap.add_argument("--fractions", default="0.055,0.24")
    ap.add_argument("--variants", default="mri,mri-smooth,mri-clean0,phantom,phantom-soft")
    a = ap.parse_args()
    work = a.work or tempfile.mkdtemp(prefix="sw_mri_transform_")
    os.makedirs(work, exist_ok=True)
    src = os.path.join(ROOT, "sample_data", "volume", "colin27_t1_1mm.nii.gz")
    base = os.path.join(work, "mri_u8.raw")
    run([a.binary, "convert", src, "-o", base])
    mri = read_raw(base)
    make = {
        "mri": lambda: mri,
        "mri-smooth": lambda: binomial(mri),
        "mri-clean0": lambda: np.where(mri < 12, 0.0, mri),
        "phantom": lambda: phantom(mri.shape, mri),
        "phantom-soft": lambda: binomial(phantom(mri.shape, mri)),
    }
    fractions = [float(f) for f in a.fractions.split(",")]
    rev = subprocess.run(["git", "-C", ROOT, "rev-parse", "--short", "HEAD"], capture_output=True, text=True).stdout.strip()
    print("# investigate_mri_transform: %s, commit %s, MRI %s" % (time.strftime("%Y-%m-%d %H:%M"), rev,
                                                                  "×".join(str(d) for d in reversed(mri.shape))))
    print()
    print("| variant | N (fraction) | cubic k = 4 (dB) | linear k = 2 (dB) | CDF 9/7 (dB) | k = 4 − CDF | k = 2 − CDF |")
    print("|---|---:|---:|---:|---:|---:|---:|")
    for name in a.variants.split(","):
        v = make[name]()
        raw = os.path.join(work, name + ".raw")
        write_raw(v, raw)
        v = read_raw(raw)  # the float32 values the coder sees
        for f in fractions:
            n = int(round(f * v.size))
            k4 = bspline(a.binary, raw, v, n, 4, work, "%s_%g_k4" % (name, f))
            k2 = bspline(a.binary, raw, v, n, 2, work, "%s_%g_k2" % (name, f))
            c = cdf97(v, n)
            print("| %s | %d (%.3f) | %.2f | %.2f | %.2f | %+.2f | %+.2f |" % (name, n, f, k4, k2, c, k4 - c, k2 - c))
            sys.stdout.flush()


if __name__ == "__main__":
    main()
