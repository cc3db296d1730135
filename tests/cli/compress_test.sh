#!/usr/bin/env bash
# splinewave compress / decompress / info on the sample DEM: several targets, the --json report
# (keys checked with python3's json module), decompression to GeoTIFF with the input's dims,
# a --channels prefix, --dump-quantized, and rejection of bad option combinations.
# Usage: bash compress_test.sh SPLINEWAVE_BINARY SAMPLE_DATA_DIR OUTPUT_DIR
set -euo pipefail
bin=$1
data=$2
out=$3/cli_compress
rm -rf "$out"
mkdir -p "$out"
fail() { echo "FAIL: $*" >&2; exit 1; }
dem="$data/terrain/jacksboro_fault_dem.tif"

# One JSON object on stdout with every required key; prints "key=value" lines for checks.
check_json() {
  python3 - "$1" <<'PY'
import json, sys
text = open(sys.argv[1]).read()
j = json.loads(text)  # fails on anything but exactly one JSON document
keys = ["dims", "original_bytes", "compressed_bytes", "ratio", "bits_per_value", "psnr_db", "rmse",
        "max_abs_error", "kept_coefficients", "total_coefficients", "channels", "levels", "quant_bits",
        "timings_ms"]
missing = [k for k in keys if k not in j]
assert not missing, "missing keys: %s" % missing
assert j["dims"] == [403, 344], j["dims"]
assert j["original_bytes"] == 403 * 344 * 2, j["original_bytes"]
assert isinstance(j["channels"], list) and len(j["channels"]) == j["levels"] + 1
for c in j["channels"]:
    assert set(["bytes", "coefficients", "nonzero"]) <= set(c), c
    assert c["nonzero"] <= c["coefficients"]
assert sum(c["coefficients"] for c in j["channels"]) == j["total_coefficients"]
assert 0 < j["kept_coefficients"] <= j["total_coefficients"]
for stage in ["read", "write"]:
    assert stage in j["timings_ms"], "timings_ms lacks %s" % stage
assert abs(j["ratio"] - j["original_bytes"] / j["compressed_bytes"]) < 1e-6 * j["ratio"]
print("psnr=%.6f" % (j["psnr_db"] if j["psnr_db"] is not None else 1e9))
print("bpp=%.6f" % j["bits_per_value"])
print("bits=%d" % j["quant_bits"])
print("kept=%d" % j["kept_coefficients"])
print("total=%d" % j["total_coefficients"])
print("bytes=%d" % j["compressed_bytes"])
PY
}
value() { grep "^$1=" "$2" | cut -d= -f2; }
ge() { python3 -c "import sys; sys.exit(0 if float('$1') >= float('$2') else 1)"; }

# Keep everything (default 12 bits).
"$bin" compress "$dem" -o "$out/all.swv" --json > "$out/all.json" || fail "compress (keep all)"
check_json "$out/all.json" > "$out/all.kv" || fail "bad --json for keep-all: $(cat "$out/all.json")"
[[ $(value kept "$out/all.kv") == $(value total "$out/all.kv") ]] || fail "keep-all did not keep all"
[[ $(value bits "$out/all.kv") == 12 ]] || fail "default quantisation bits are not 12"
[[ $(stat -c %s "$out/all.swv") == $(value bytes "$out/all.kv") ]] || fail "file size differs from compressed_bytes"

# Keep 10 % with the greedy oracle; the dump has one int32 per coefficient.
"$bin" compress "$dem" -o "$out/keep.swv" --keep 0.1 --bits 10 --coder paper --json --dump-quantized "$out/keep.i32" > "$out/keep.json" ||
  fail "compress --keep 0.1"
check_json "$out/keep.json" > "$out/keep.kv" || fail "bad --json for --keep"
total=$(value total "$out/keep.kv")
kept=$(value kept "$out/keep.kv")
python3 -c "import sys; sys.exit(0 if abs($kept - 0.1 * $total) <= 2 else 1)" || fail "--keep 0.1 kept $kept of $total"
[[ $(value bits "$out/keep.kv") == 10 ]] || fail "--bits 10 not used"
[[ $(stat -c %s "$out/keep.i32") -eq $((4 * total)) ]] || fail "--dump-quantized size is not 4 x $total"
python3 - "$out/keep.i32" "$kept" <<'PY' || fail "--dump-quantized has more nonzero values than kept coefficients"
import struct, sys
raw = open(sys.argv[1], "rb").read()
vals = struct.unpack("<%di" % (len(raw) // 4), raw)
nz = sum(1 for v in vals if v != 0)
assert 0 < nz <= int(sys.argv[2]), nz
PY

# The context coder codes the same integers in fewer bytes; info and decompress read it.
"$bin" compress "$dem" -o "$out/ctx.swv" --keep 0.1 --bits 10 --coder context --json --dump-quantized "$out/ctx.i32" > "$out/ctx.json" ||
  fail "compress --coder context"
cmp -s "$out/keep.i32" "$out/ctx.i32" || fail "--coder context quantised different integers"
[[ $(stat -c %s "$out/ctx.swv") -lt $(stat -c %s "$out/keep.swv") ]] || fail "context coder not smaller"
"$bin" info "$out/ctx.swv" > /dev/null || fail "info on a context-coded stream"
"$bin" decompress "$out/ctx.swv" -o "$out/ctx.tif" > /dev/null || fail "decompress a context-coded stream"

# The bit-plane coder: --bpp by truncation (from below), --psnr on the decoded int16 file, info
# lists each channel's passes, version 2.
"$bin" compress "$dem" -o "$out/bp.swv" --bpp 0.5 --coder bitplane --json > "$out/bp.json" || fail "compress --coder bitplane --bpp 0.5"
check_json "$out/bp.json" > "$out/bp.kv" || fail "bad --json for --coder bitplane"
ge 0.5 "$(value bpp "$out/bp.kv")" || fail "--coder bitplane --bpp 0.5 gave $(value bpp "$out/bp.kv") bits/value"
ge "$(value bpp "$out/bp.kv")" 0.499 || fail "--coder bitplane --bpp 0.5 left the budget unfilled"
"$bin" info "$out/bp.swv" > "$out/bp.info" || fail "info on a bit-plane stream"
grep -q "version 2" "$out/bp.info" || fail "bit-plane stream is not version 2"
grep -q "passes (top plane" "$out/bp.info" || fail "info does not list the passes"
"$bin" info --json "$out/bp.swv" | python3 -c "import json,sys; j=json.load(sys.stdin); assert j['version'] == 2 and 'pass_ends' in j['channels'][0]" ||
  fail "info --json lacks the pass ends"
"$bin" compress "$dem" -o "$out/bp_psnr.swv" --psnr 42 --coder bitplane --json > "$out/bp_psnr.json" || fail "compress --coder bitplane --psnr 42"
check_json "$out/bp_psnr.json" > "$out/bp_psnr.kv" || fail "bad --json for --coder bitplane --psnr"
ge "$(value psnr "$out/bp_psnr.kv")" 42 || fail "--coder bitplane --psnr 42 gave $(value psnr "$out/bp_psnr.kv") dB"
ge 42.1 "$(value psnr "$out/bp_psnr.kv")" || fail "--coder bitplane --psnr 42 overshot: $(value psnr "$out/bp_psnr.kv") dB"
"$bin" decompress "$out/bp_psnr.swv" -o "$out/bp_psnr.tif" > /dev/null || fail "decompress a bit-plane stream"

# PSNR target (the default coder "auto" takes the bit-plane coder: truncation, no search) and
# rate target, magnitude oracle (auto keeps the context coder there).
"$bin" compress "$dem" -o "$out/psnr.swv" --psnr 40 --json > "$out/psnr.json" || fail "compress --psnr 40"
check_json "$out/psnr.json" > "$out/psnr.kv" || fail "bad --json for --psnr"
ge "$(value psnr "$out/psnr.kv")" 40 || fail "--psnr 40 gave $(value psnr "$out/psnr.kv") dB"
python3 -c 'import json, sys; j = json.load(open(sys.argv[1])); assert (j["coder"], j["oracle"]) == ("bitplane", "none"), j' \
  "$out/psnr.json" || fail "--psnr with the default coder: $(cat "$out/psnr.json")"
"$bin" compress "$dem" -o "$out/bpp.swv" --bpp 0.5 --oracle magnitude --json > "$out/bpp.json" || fail "compress --bpp 0.5"
check_json "$out/bpp.json" > "$out/bpp.kv" || fail "bad --json for --bpp"
ge 0.5 "$(value bpp "$out/bpp.kv")" || fail "--bpp 0.5 gave $(value bpp "$out/bpp.kv") bits/value"
python3 -c 'import json, sys; j = json.load(open(sys.argv[1])); assert (j["coder"], j["oracle"]) == ("context", "magnitude"), j' \
  "$out/bpp.json" || fail "--bpp with the default coder: $(cat "$out/bpp.json")"

# Regions of interest (2-D angle in degrees, optional strength) and GeoJSON constraints in world
# coordinates (pixel centres of the DEM's geotransform).
python3 - "$dem" "$out/roads.geojson" <<'PY'
import json, subprocess, sys
gt = None
try:
    info = json.loads(subprocess.run(["gdalinfo", "-json", sys.argv[1]], capture_output=True, check=True).stdout)
    gt = info["geoTransform"]
except Exception:
    gt = [0, 1, 0, 0, 0, 1]
def world(i, j):
    return [gt[0] + (i + 0.5) * gt[1] + (j + 0.5) * gt[2], gt[3] + (i + 0.5) * gt[4] + (j + 0.5) * gt[5]]
fc = {"type": "FeatureCollection", "features": [
    {"type": "Feature", "properties": {"width": 2 * abs(gt[1])},
     "geometry": {"type": "LineString", "coordinates": [world(10, 10), world(200, 150), world(390, 330)]}},
    {"type": "Feature", "properties": {},
     "geometry": {"type": "Polygon", "coordinates": [[world(50, 50), world(80, 50), world(80, 90), world(50, 50)]]}}]}
json.dump(fc, open(sys.argv[2], "w"))
PY
"$bin" compress "$dem" -o "$out/roi.swv" --keep 0.05 --roi "200,170;30,20;30;5" --roi "50,300;10,10;0;0;100" \
  --constraints "$out/roads.geojson" --json > "$out/roi.json" || fail "compress with --roi and --constraints"
check_json "$out/roi.json" > /dev/null || fail "bad --json with --roi"
python3 -c "import json; j=json.load(open('$out/roi.json')); assert j['constraint_polylines'] == 2 and j['regions'] == 2, j" ||
  fail "regions / constraints not reported"

# Human summary without --json.
summary=$("$bin" compress "$dem" -o "$out/human.swv" --keep 0.2)
[[ $summary == *PSNR* && $summary == *bits/value* ]] || fail "no human summary: $summary"

# Decompress: dims, georeference, --channels prefix, --json.
"$bin" decompress "$out/keep.swv" -o "$out/keep.tif" --json > "$out/dec.json" || fail "decompress"
python3 - "$out/dec.json" <<'PY' || fail "bad decompress --json: $(cat "$out/dec.json")"
import json, sys
j = json.load(open(sys.argv[1]))
for k in ["dims", "channels_used", "channels_total", "bytes_read", "timings_ms"]:
    assert k in j, k
assert j["dims"] == [403, 344] and j["channels_used"] == j["channels_total"]
PY
if command -v gdalinfo > /dev/null; then
  gdalinfo "$out/keep.tif" | grep -q "Size is 403, 344" || fail "decompressed GeoTIFF has the wrong size"
  [[ $(gdalinfo "$dem" | grep "Origin =") == $(gdalinfo "$out/keep.tif" | grep "Origin =") ]] || fail "georeference lost"
  gdalinfo "$out/keep.tif" | grep -q "Type=Int16" || fail "source type int16 not kept"
fi
"$bin" decompress "$out/keep.swv" -o "$out/keep_c1.tif" --channels 1 --json > "$out/dec1.json" || fail "decompress --channels 1"
python3 -c "import json; j=json.load(open('$out/dec1.json')); assert j['channels_used'] == 1 and j['dims'] == [403, 344], j" ||
  fail "--channels 1 report"
"$bin" convert "$out/keep_c1.tif" -o "$out/keep_c1.raw" -q || fail "reading the --channels 1 output"
[[ $(stat -c %s "$out/keep_c1.raw") -eq $((403 * 344 * 2)) ]] || fail "--channels 1 output has the wrong size"
# --window: part of the grid at its samples (the full decode cropped, placed where it lies);
# --max-side: the continuous B-spline on a coarser lattice.
"$bin" decompress "$out/keep.swv" -o "$out/win.tif" --window 100:199,50:149 --json > "$out/win_report.json" || fail "decompress --window"
"$bin" convert "$out/win.tif" -o "$out/win.raw" -q || fail "reading the --window output"
"$bin" decompress "$out/keep.swv" -o "$out/keep_all.raw" > /dev/null || fail "decompress to raw"
python3 - "$out/win_report.json" "$out/win.raw" "$out/keep_all.raw" <<'PY' || fail "--window: $(cat "$out/win_report.json")"
import json, struct, sys
j = json.load(open(sys.argv[1]))
assert j["dims"] == [100, 100] and j["lattice"]["first"] == [100, 50] and j["lattice"]["step"] == [1, 1], j
win = struct.unpack("<10000h", open(sys.argv[2], "rb").read())
full = struct.unpack("<%dh" % (403 * 344), open(sys.argv[3], "rb").read())
crop = [full[(100 + i) + 403 * (50 + r)] for r in range(100) for i in range(100)]
worst = max(abs(a - b) for a, b in zip(win, crop))
same = sum(a == b for a, b in zip(win, crop))
assert worst <= 1 and same >= 9990, (worst, same)  # the same spline, rounded to int16
PY
if command -v gdalinfo > /dev/null; then
  python3 - "$dem" "$out/win.tif" <<'PY' || fail "--window: the window's georeference"
import json, subprocess, sys
gt = [json.loads(subprocess.run(["gdalinfo", "-json", f], capture_output=True, check=True).stdout)["geoTransform"] for f in sys.argv[1:]]
assert abs(gt[1][0] - (gt[0][0] + 100 * gt[0][1] + 50 * gt[0][2])) < 1e-6 and abs(gt[1][3] - (gt[0][3] + 100 * gt[0][4] + 50 * gt[0][5])) < 1e-6, gt
assert gt[1][1] == gt[0][1] and gt[1][5] == gt[0][5], gt
PY
fi
"$bin" decompress "$out/keep.swv" -o "$out/side.tif" --max-side 200 --json > "$out/side.json" || fail "decompress --max-side"
python3 -c "import json; j=json.load(open('$out/side.json')); assert max(j['dims']) == 200 and j['dims'][1] < 200, j" ||
  fail "--max-side: $(cat "$out/side.json")"
set +e
msg=$("$bin" decompress "$out/keep.swv" -o "$out/x.tif" --window 150:100,0:10 2>&1); rc=$?
[[ $rc -ne 0 && $msg == *"window: axis 0: the first bound is above the second"* ]] || fail "inverted --window: rc=$rc $msg"
msg=$("$bin" decompress "$out/keep.swv" -o "$out/x.tif" --window 1:5 2>&1); rc=$?
[[ $rc -ne 0 && $msg == *"1 ranges for a grid with 2 axes"* ]] || fail "--window rank: rc=$rc $msg"
msg=$("$bin" decompress "$out/keep.swv" -o "$out/x.tif" --window 1:5,a:b 2>&1); rc=$?
[[ $rc -ne 0 && $msg == *'"a:b" is not FIRST:LAST'* ]] || fail "--window text: rc=$rc $msg"
set -e
"$bin" decompress "$out/keep.swv" -o "$out/keep.nii.gz" > /dev/null || fail "decompress to NIfTI"
[[ -s "$out/keep.nii.gz" ]] || fail "no NIfTI written"

# info: header fields and the channel index, text and JSON.
info=$("$bin" info "$out/keep.swv") || fail "info"
[[ $info == *"dims 403x344"* && $info == *"order 4"* && $info == *"quantisation 10 bits"* && $info == *int16* ]] ||
  fail "info text: $info"
"$bin" info "$out/keep.swv" --json > "$out/info.json" || fail "info --json"
python3 - "$out/info.json" "$total" <<'PY' || fail "info --json: $(cat "$out/info.json")"
import json, sys
j = json.load(open(sys.argv[1]))
assert j["dims"] == [403, 344] and j["valid"] and j["quant_bits"] == 10 and j["oracle"] == "greedy"
assert j["source_type"] == "int16" and j["order"] == 4
assert sum(c["coefficients"] for c in j["channels"]) == int(sys.argv[2])
assert all(c["ok"] and "crc" in c and "offset" in c and "length" in c for c in j["channels"])
PY

# Rejections: exclusive targets, bad --roi (naming the option and the text), bad --oracle.
set +e
msg=$("$bin" compress "$dem" -o "$out/x.swv" --keep 0.1 --psnr 40 2>&1); rc=$?
[[ $rc -ne 0 && $msg == *excludes* ]] || fail "--keep with --psnr accepted: rc=$rc $msg"
msg=$("$bin" compress "$dem" -o "$out/x.swv" --count 100 --bpp 1 2>&1); rc=$?
[[ $rc -ne 0 ]] || fail "--count with --bpp accepted"
msg=$("$bin" compress "$dem" -o "$out/x.swv" --bpp 0.01 2>&1); rc=$?
[[ $rc -eq 1 && $msg == *--bpp* && $msg == *header* && $msg == *bytes* && ! -e "$out/x.swv" ]] || fail "--bpp below the header size: rc=$rc $msg"
msg=$("$bin" compress "$dem" -o "$out/x.swv" --roi "100,1O0;10,10;0;5" 2>&1); rc=$?
[[ $rc -eq 1 && $msg == *--roi* && $msg == *1O0* ]] || fail "bad --roi number: rc=$rc $msg"
msg=$("$bin" compress "$dem" -o "$out/x.swv" --roi "100,100" 2>&1); rc=$?
[[ $rc -eq 1 && $msg == *--roi* ]] || fail "--roi without radii: rc=$rc $msg"
msg=$("$bin" compress "$dem" -o "$out/x.swv" --roi "1,2,3;4,5,6;0;1" 2>&1); rc=$?
[[ $rc -eq 1 && $msg == *--roi* && $msg == *axes* ]] || fail "3-D --roi on a 2-D grid: rc=$rc $msg"
msg=$("$bin" compress "$dem" -o "$out/x.swv" --oracle best 2>&1); rc=$?
[[ $rc -ne 0 ]] || fail "--oracle best accepted"
msg=$("$bin" compress "$dem" -o "$out/x.swv" --keep 1.5 2>&1); rc=$?
[[ $rc -eq 1 && $msg == *--keep* ]] || fail "--keep 1.5: rc=$rc $msg"
echo '{"type": "FeatureCollection", "features": [{"type": "Feature", "properties": {}, "geometry": {"type": "LineString", "coordinates": [[1, "a"]]}}]}' > "$out/bad.geojson"
msg=$("$bin" compress "$dem" -o "$out/x.swv" --constraints "$out/bad.geojson" 2>&1); rc=$?
[[ $rc -eq 1 && $msg == *bad.geojson* && $msg == *"feature 0"* ]] || fail "bad GeoJSON: rc=$rc $msg"
set -e
[[ ! -e "$out/x.swv" ]] || fail "output written for rejected options"
ls "$out" | grep -q 'tmp-' && fail "temporary files left behind"
echo "compress_test: all checks passed"
