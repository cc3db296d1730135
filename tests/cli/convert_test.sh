#!/usr/bin/env bash
# splinewave convert: DEM -> raw -> GeoTIFF -> raw must give identical samples; MRI -> raw; a
# missing input must fail with a message naming the file.
# Usage: bash convert_test.sh SPLINEWAVE_BINARY SAMPLE_DATA_DIR OUTPUT_DIR
set -euo pipefail
bin=$1
data=$2
out=$3/cli_convert
mkdir -p "$out"
fail() { echo "FAIL: $*" >&2; exit 1; }

dem="$data/terrain/jacksboro_fault_dem.tif"
"$bin" convert "$dem" -o "$out/dem.raw" || fail "DEM -> raw"
[[ -f "$out/dem.raw" && -f "$out/dem.json" ]] || fail "raw + sidecar not written"
[[ $(stat -c %s "$out/dem.raw") -eq $((403 * 344 * 2)) ]] || fail "dem.raw has the wrong size"
grep -q '"int16"' "$out/dem.json" || fail "sidecar does not keep int16"
"$bin" convert "$out/dem.json" -o "$out/dem_back.tif" -q || fail "raw -> GeoTIFF"
"$bin" convert "$out/dem_back.tif" -o "$out/dem_again.raw" -q || fail "GeoTIFF -> raw"
cmp "$out/dem.raw" "$out/dem_again.raw" || fail "DEM samples changed over raw -> GeoTIFF -> raw"
ls "$out" | grep -q 'tmp-' && fail "temporary files left behind"

"$bin" convert "$data/volume/colin27_t1_1mm.nii.gz" -o "$out/mri.raw" -q || fail "MRI -> raw"
[[ $(stat -c %s "$out/mri.raw") -eq $((181 * 217 * 181)) ]] || fail "mri.raw has the wrong size"

set +e
msg=$("$bin" convert "$out/does_not_exist.tif" -o "$out/x.raw" 2>&1)
rc=$?
set -e
[[ $rc -ne 0 ]] || fail "missing input did not fail"
[[ $msg == *does_not_exist.tif* && $msg == *"file not found"* ]] || fail "unexpected message: $msg"
[[ ! -e "$out/x.raw" ]] || fail "output written for a missing input"

set +e
msg=$("$bin" convert "$dem" -o "$out/dem.unknown" 2>&1)
rc=$?
set -e
[[ $rc -ne 0 && $msg == *"unknown output format"* ]] || fail "unknown output extension: rc=$rc $msg"
echo "convert_test: all checks passed"
