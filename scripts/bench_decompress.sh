#!/usr/bin/env bash
# Decompression speed on one core: runs `splinewave decompress IN.swv --json` N times pinned to
# core 1 and prints decode + reconstruct per run, then the best and the median in ms and MB/s of
# float32-equivalent input (4 bytes × samples). On a shared machine quote the best.
# Usage: scripts/bench_decompress.sh [BINARY] [IN.swv] [N]
#   default: build/bin/splinewave, the sample DEM compressed with default settings, 20 runs
set -euo pipefail
bin=${1:-build/bin/splinewave}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
swv=${2:-}
if [ -z "$swv" ]; then
  swv="$work/dem.swv"
  "$bin" compress sample_data/terrain/jacksboro_fault_dem.tif -o "$swv" > /dev/null
fi
runs=${3:-20}
for _ in $(seq "$runs"); do
  taskset -c 1 "$bin" decompress "$swv" -o "$work/out.raw" --json
done | python3 -c '
import json, statistics, sys
text = sys.stdin.read()
dec = json.JSONDecoder()
reports, i = [], 0
while i < len(text):
    while i < len(text) and text[i].isspace():
        i += 1
    if i >= len(text):
        break
    j, i = dec.raw_decode(text, i)
    reports.append(j)
n = 1
for d in reports[0]["dims"]:
    n *= d
ms = [r["timings_ms"]["decode"] + r["timings_ms"]["reconstruct"] for r in reports]
for m in ms:
    print("%.2f ms" % m)
for label, m in (("best", min(ms)), ("median", statistics.median(ms))):
    print("%s: %.2f ms = %.1f MB/s" % (label, m, 4 * n / 1e3 / m))
'
