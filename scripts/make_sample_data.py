#!/usr/bin/env python3
# SPDX-License-Identifier: AGPL-3.0-or-later
"""Generates the synthetic sample grids in sample_data/ (raw float64 + JSON sidecar):

  parametric/goblet.{raw,json}  100 x 100 x 3: control mesh of a parametric B-spline surface of
                                revolution (foot, thin shaft, cup), in the spirit of the paper's
                                Fig. 9/17; the last axis stacks the x, y and z coordinate grids
                                ("components": ["x", "y", "z"]); axis 0 runs along the profile
                                (foot centre -> rim -> shaft -> cup -> lip -> inside bottom),
                                axis 1 around the axis of revolution (closed: first = last column).
  curve/spiral.{raw,json}       1000: a smooth non-parametric 1-D signal, x(t) of a decaying
                                spiral, t in [0, 1].
  curve/spiral_xy.{raw,json}    500 x 2: the parametric 2-D spiral (x(t), y(t)),
                                "components": ["x", "y"].

Pure Python (numpy is not required). Deterministic: rerunning gives identical bytes.
Usage: python3 scripts/make_sample_data.py [SAMPLE_DATA_DIR]   (default: sample_data/)

Large data (issue 12: memory and the studio at scale), generated, never committed:
  python3 scripts/make_sample_data.py --large [OUT_DIR] [--splinewave BIN]
      (default OUT_DIR build/large, BIN build/bin/splinewave; needs numpy: Debian python3-numpy,
      run with /usr/bin/python3) writes
  dem_10x.tif    2015 x 688   the sample DEM mirrored 5 x 2  (1.39 M samples, 10x)
  dem_100x.tif   4030 x 3440  the sample DEM mirrored 10 x 10 (13.9 M samples, 100x)
  mri_8x.nii.gz  362 x 434 x 362  the sample MRI upsampled 2x per axis, trilinear (56.9 M voxels,
                 uint8, 0.5 mm)
  Mirroring (every other tile flipped) keeps the terrain continuous across tile borders.
"""
import json
import math
import os
import struct
import sys


def write_grid(base, dims, values, spacing=None, origin=None, components=None):
    """Writes base.raw (little-endian float64, x fastest) and base.json (sidecar)."""
    count = 1
    for d in dims:
        count *= d
    assert len(values) == count, (base, len(values), count)
    os.makedirs(os.path.dirname(base), exist_ok=True)
    with open(base + ".raw", "wb") as f:
        f.write(struct.pack("<%dd" % count, *values))
    sidecar = {
        "dims": dims,
        "type": "float64",
        "spacing": spacing or [1.0] * len(dims),
        "origin": origin or [0.0] * len(dims),
        "byte_order": "little",
    }
    if components:
        sidecar["components"] = components
    with open(base + ".json", "w") as f:
        json.dump(sidecar, f, indent=2)
        f.write("\n")


def catmull_rom(points, samples):
    """Samples a centripetal-free (uniform) Catmull-Rom spline through points, spacing the
    samples by chord length so that the profile is evenly covered."""
    pts = [points[0]] + points + [points[-1]]
    seg_len = [math.dist(points[i], points[i + 1]) for i in range(len(points) - 1)]
    total = sum(seg_len)
    out = []
    for k in range(samples):
        s = total * k / (samples - 1)
        i = 0
        while i < len(seg_len) - 1 and s > seg_len[i]:
            s -= seg_len[i]
            i += 1
        t = min(1.0, s / seg_len[i]) if seg_len[i] > 0 else 0.0
        p0, p1, p2, p3 = pts[i], pts[i + 1], pts[i + 2], pts[i + 3]
        t2, t3 = t * t, t * t * t
        out.append(tuple(
            0.5 * (2 * p1[c] + (-p0[c] + p2[c]) * t + (2 * p0[c] - 5 * p1[c] + 4 * p2[c] - p3[c]) * t2
                   + (-p0[c] + 3 * p1[c] - 3 * p2[c] + p3[c]) * t3)
            for c in range(2)))
    return out


def goblet(n_profile=100, n_around=100):
    # (radius, height) key points of the profile: foot, shaft, cup outside, lip, cup inside.
    profile = [
        (0.0, 0.0), (0.55, 0.0), (0.95, 0.02), (1.0, 0.06), (0.8, 0.12), (0.4, 0.2),
        (0.16, 0.32), (0.1, 0.5), (0.09, 0.8), (0.1, 1.0), (0.2, 1.12), (0.5, 1.22),
        (0.8, 1.42), (0.98, 1.75), (1.05, 2.1), (1.08, 2.4), (1.04, 2.44), (1.0, 2.4),
        (0.96, 2.1), (0.88, 1.8), (0.68, 1.55), (0.35, 1.42), (0.0, 1.38),
    ]
    rz = catmull_rom(profile, n_profile)
    xs, ys, zs = [], [], []
    for j in range(n_around):
        theta = 2.0 * math.pi * j / (n_around - 1)
        for r, z in rz:
            xs.append(r * math.cos(theta))
            ys.append(r * math.sin(theta))
            zs.append(z)
    return xs + ys + zs


def spiral_point(t):
    r = 1.0 - 0.75 * t
    theta = 2.0 * math.pi * 5.0 * t
    return r * math.cos(theta), r * math.sin(theta)


def run(*args):
    import subprocess
    subprocess.run([str(a) for a in args], check=True, stdout=subprocess.DEVNULL)


def read_raw(base):
    """A raw grid written by `splinewave convert`: (numpy array [z][y][x], sidecar)."""
    import numpy as np
    meta = json.load(open(base + ".json"))
    data = np.fromfile(base + ".raw", dtype=np.dtype(meta["type"]).newbyteorder("<"))
    return data.reshape(list(reversed(meta["dims"]))), meta


def write_raw(base, array, meta):
    import numpy as np
    meta = dict(meta, dims=list(reversed(array.shape)))
    array.astype(np.dtype(meta["type"]).newbyteorder("<")).tofile(base + ".raw")
    with open(base + ".json", "w") as f:
        json.dump(meta, f, indent=2)


def mirrored(a, tiles_x, tiles_y):
    """a tiled tiles_x by tiles_y times, every other tile flipped so that borders meet."""
    import numpy as np
    rows = []
    for ty in range(tiles_y):
        row = [a[::-1 if ty % 2 else 1, ::-1 if tx % 2 else 1] for tx in range(tiles_x)]
        rows.append(np.concatenate(row, axis=1))
    return np.concatenate(rows, axis=0)


def upsampled(a, factor):
    """Trilinear upsampling of a by factor per axis (n samples -> factor n, end points kept)."""
    import numpy as np
    out = a.astype(np.float32)
    for axis in range(out.ndim):
        n = out.shape[axis]
        x = np.linspace(0, n - 1, factor * n, dtype=np.float64)
        i0 = np.minimum(np.floor(x).astype(np.int64), n - 2)
        w = (x - i0).astype(np.float32)
        shape = [1] * out.ndim
        shape[axis] = -1
        w = w.reshape(shape)
        out = np.take(out, i0, axis=axis) * (1 - w) + np.take(out, i0 + 1, axis=axis) * w
    return out


def make_large(out, splinewave):
    try:
        import numpy as np
    except ImportError:
        sys.exit("make_sample_data.py --large needs numpy (Debian python3-numpy; run with /usr/bin/python3)")
    here = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "sample_data")
    os.makedirs(out, exist_ok=True)
    tmp = os.path.join(out, "tmp")
    os.makedirs(tmp, exist_ok=True)
    run(splinewave, "convert", os.path.join(here, "terrain", "jacksboro_fault_dem.tif"), "-o",
        os.path.join(tmp, "dem.raw"), "-q")
    dem, meta = read_raw(os.path.join(tmp, "dem"))
    for name, tx, ty in (("dem_10x", 5, 2), ("dem_100x", 10, 10)):
        write_raw(os.path.join(tmp, name), mirrored(dem, tx, ty), meta)
        run(splinewave, "convert", os.path.join(tmp, name + ".raw"), "-o", os.path.join(out, name + ".tif"), "-q")
    run(splinewave, "convert", os.path.join(here, "volume", "colin27_t1_1mm.nii.gz"), "-o",
        os.path.join(tmp, "mri.raw"), "-q")
    mri, meta = read_raw(os.path.join(tmp, "mri"))
    big = np.clip(np.rint(upsampled(mri, 2)), 0, 255).astype(np.uint8)
    meta = dict(meta, spacing=[s / 2 for s in meta.get("spacing", [1, 1, 1])])
    write_raw(os.path.join(tmp, "mri_8x"), big, meta)
    run(splinewave, "convert", os.path.join(tmp, "mri_8x.raw"), "-o", os.path.join(out, "mri_8x.nii.gz"), "-q")
    for f in os.listdir(tmp):
        os.remove(os.path.join(tmp, f))
    os.rmdir(tmp)
    print("wrote dem_10x.tif, dem_100x.tif, mri_8x.nii.gz under", out)


def main():
    if any(a in ("-h", "--help") for a in sys.argv[1:]):
        print(__doc__)
        print("Usage: make_sample_data.py [OUT_DIR]  |  make_sample_data.py --large [DIR] [--splinewave BIN]")
        return
    if any(a.startswith("-") and a not in ("--large", "--splinewave") for a in sys.argv[1:]):
        sys.exit("make_sample_data.py: unknown option " + next(a for a in sys.argv[1:] if a.startswith("-")
                                                               and a not in ("--large", "--splinewave")))
    if "--large" in sys.argv:
        args = [a for a in sys.argv[1:] if a != "--large"]
        splinewave = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "build", "bin", "splinewave")
        if "--splinewave" in args:
            i = args.index("--splinewave")
            splinewave = args[i + 1]
            del args[i:i + 2]
        out = args[0] if args else os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "build", "large")
        make_large(os.path.normpath(out), splinewave)
        return
    root = sys.argv[1] if len(sys.argv) > 1 else os.path.join(os.path.dirname(__file__), "..", "sample_data")
    root = os.path.normpath(root)
    write_grid(os.path.join(root, "parametric", "goblet"), [100, 100, 3], goblet(),
               components=["x", "y", "z"])
    n = 1000
    write_grid(os.path.join(root, "curve", "spiral"), [n],
               [spiral_point(i / (n - 1))[0] for i in range(n)], spacing=[1.0 / (n - 1)])
    m = 500
    pts = [spiral_point(i / (m - 1)) for i in range(m)]
    write_grid(os.path.join(root, "curve", "spiral_xy"), [m, 2],
               [p[0] for p in pts] + [p[1] for p in pts], spacing=[1.0 / (m - 1), 1.0],
               components=["x", "y"])
    print("wrote sample grids under", root)


if __name__ == "__main__":
    main()
