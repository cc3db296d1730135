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


def main():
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
