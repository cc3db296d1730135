#!/usr/bin/env bash
# SPDX-License-Identifier: AGPL-3.0-or-later
# CTest fixture setup: writes the test streams into WORK/data and starts nginx on them.
#   dem.swv    the sample DEM at 2 bits/value (smaller than the client's first 64 KiB request)
#   synth.swv  a generated 512 x 512 grid, every coefficient at 22 bits (384 KB; channels 0-6
#              end past 64 KiB, so prefixes need range requests)
# Usage: nginx_setup.sh SPLINEWAVE_BINARY SAMPLE_DATA_DIR WORK
set -euo pipefail
bin=$1 sample=$2 work=$3
here=$(cd "$(dirname "$0")" && pwd)
mkdir -p "$work/data"
if [[ ! -s "$work/data/dem.swv" ]]; then
  "$bin" compress "$sample/terrain/jacksboro_fault_dem.tif" -o "$work/data/dem.swv" --bpp 2 >/dev/null
fi
if [[ ! -s "$work/data/synth.swv" ]]; then
  python3 "$here/make_grid.py" "$work/synth.raw" 512
  "$bin" compress "$work/synth.raw" -o "$work/data/synth.swv" --oracle none --bits 22 >/dev/null
fi
exec bash "$here/nginx_fixture.sh" start "$work/server" "$work/data"
