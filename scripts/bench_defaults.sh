#!/usr/bin/env bash
# SPDX-License-Identifier: AGPL-3.0-or-later
# The numbers behind the README's "Defaults that differ from the paper" table, on the sample DEM:
# each default against the paper's choice, one command each, printed as a table.
# Usage: scripts/bench_defaults.sh [BUILD_DIR]   (default build)
set -euo pipefail
cd "$(dirname "$0")/.."
bin=${1:-build}/bin/splinewave
dem=sample_data/terrain/jacksboro_fault_dem.tif
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
field() { /usr/bin/python3 -c "import json,sys; j=json.load(open(sys.argv[1])); print(eval(sys.argv[2]))" "$@"; }
echo "| setting | variant | command | result |"
echo "|---|---|---|---|"
for coder in context paper; do
  "$bin" compress "$dem" -o "$tmp/c.swv" --coder "$coder" --json > "$tmp/c.json"
  echo "| coder | $coder | compress DEM --coder $coder | $(field "$tmp/c.json" 'j["compressed_bytes"]') bytes, $(field "$tmp/c.json" 'round(j["psnr_db"], 2)') dB |"
done
for bits in 12 20; do
  "$bin" compress "$dem" -o "$tmp/b.swv" --bits "$bits" --json > "$tmp/b.json"
  echo "| bits | $bits | compress DEM --bits $bits | $(field "$tmp/b.json" 'j["compressed_bytes"]') bytes, $(field "$tmp/b.json" 'round(j["psnr_db"], 2)') dB |"
done
for m in greedy quadtree; do
  "$bin" mesh "$dem" -o "$tmp/m.obj" --epsilon 5 --mesher "$m" --json > "$tmp/m.json"
  echo "| mesher | $m | mesh DEM --epsilon 5 --mesher $m | $(field "$tmp/m.json" 'j["triangles"]') triangles, max error $(field "$tmp/m.json" 'round(j["max_error"], 6)') m, insertion $(field "$tmp/m.json" 'round(j["timings_ms"]["insert"])') ms |"
done
for s in --simplify --no-simplify; do
  "$bin" mesh "$dem" -o "$tmp/m.obj" --epsilon 5 "$s" --json > "$tmp/m.json"
  echo "| simplify | $s | mesh DEM --epsilon 5 $s | $(field "$tmp/m.json" 'j["triangles"]') triangles, max error $(field "$tmp/m.json" 'round(j["max_error"], 6)') m, insertion $(field "$tmp/m.json" 'round(j["timings_ms"]["insert"])') ms |"
done
for t in all paper; do
  "$bin" mesh "$dem" -o "$tmp/m.obj" --epsilon 5 --no-simplify --split-test "$t" --json > "$tmp/m.json"
  echo "| split_test | $t | mesh DEM --epsilon 5 --no-simplify --split-test $t | $(field "$tmp/m.json" 'j["triangles"]') triangles, max error $(field "$tmp/m.json" 'round(j["max_error"], 6)') m |"
done
