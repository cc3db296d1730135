#!/usr/bin/env python3
# SPDX-License-Identifier: AGPL-3.0-or-later
# Writes a deterministic N x N float32 raw grid (+ JSON sidecar) whose full-precision stream is
# far larger than the client's 64 KiB first request: smooth waves plus pseudo-random detail.
# Usage: make_grid.py OUT.raw N
import array, json, math, random, sys
out, n = sys.argv[1], int(sys.argv[2])
rnd = random.Random(7)
a = array.array("f", (math.sin(9 * i / n) * math.cos(7 * j / n) * 100 + rnd.gauss(0, 3)
                      for j in range(n) for i in range(n)))
if sys.byteorder != "little":
    a.byteswap()
with open(out, "wb") as f:
    a.tofile(f)
with open(out[:-4] + ".json", "w") as f:
    json.dump({"dims": [n, n], "type": "float32", "spacing": [1, 1], "origin": [0, 0], "byte_order": "little"}, f)
