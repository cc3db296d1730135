#!/usr/bin/env bash
# The application layer seen from the command line: `analyze`, counts in --json that describe
# the file written, the settings schema's flags on every command, setting errors naming the flag.
set -euo pipefail
bin=$1; data=$2; out=$3/cli_app_layer
rm -rf "$out"; mkdir -p "$out"
fail() { echo "FAIL: $*"; exit 1; }
dem=$data/terrain/jacksboro_fault_dem.tif
py=/usr/bin/python3

# analyze: eq. (5) total = quadrature, exact round trip, the keys the issue names.
"$bin" analyze "$dem" --json > "$out/analyze.json" || fail "analyze"
$py - "$out/analyze.json" <<'PY' || fail "analyze report"
import json, sys
j = json.load(open(sys.argv[1]))
for k in ["dims", "order", "levels", "value_range", "channel_energy", "energy_total", "energy_quadrature",
          "max_reconstruction_error", "timings_ms"]:
    assert k in j, k
assert j["dims"] == [403, 344] and j["order"] == 4 and len(j["channel_energy"]) == j["levels"] + 1
assert abs(j["energy_total"] - j["energy_quadrature"]) <= 1e-9 * j["energy_total"], j
assert abs(sum(j["channel_energy"]) - j["energy_total"]) <= 1e-9 * j["energy_total"]
assert j["max_reconstruction_error"] < 1e-6, j["max_reconstruction_error"]
PY
"$bin" analyze "$dem" --order 2 --levels 3 --json | $py -c "import json,sys; j=json.load(sys.stdin); assert j['order']==2 and j['levels']==3" ||
  fail "analyze --order --levels"

# Counts describe what was written: an OBJ's v / f lines, and no sample errors for isosurfaces.
count() { grep -c "^$2 " "$1" || true; }
"$bin" mesh "$dem" -o "$out/m.obj" --epsilon 5 --json > "$out/m.json" || fail "mesh"
$py - "$out/m.json" "$(count "$out/m.obj" v)" "$(count "$out/m.obj" f)" <<'PY' || fail "mesh counts"
import json, sys
j = json.load(open(sys.argv[1]))
assert j["vertices"] == int(sys.argv[2]) and j["triangles"] == int(sys.argv[3]), (j["vertices"], j["triangles"], sys.argv[2:])
assert j["simplified"] is True and j["max_error"] <= 5 + 1e-9
PY
"$bin" iso "$dem" -o "$out/iso.obj" --tau 500,700 --json > "$out/iso.json" || fail "iso"
$py - "$out/iso.json" "$(count "$out/iso.obj" v)" "$(count "$out/iso.obj" l)" <<'PY' || fail "isoline counts"
import json, sys
j = json.load(open(sys.argv[1]))
assert j["vertices"] == int(sys.argv[2]), (j["vertices"], sys.argv[2])
assert j["polylines"] == j["isolines"] == int(sys.argv[3]), (j["polylines"], sys.argv[3])
assert "max_error" not in j and j["level_set_distance_max"] < 1e-6, j.get("level_set_distance_max")
PY
"$bin" compress "$data/volume/colin27_t1_1mm.nii.gz" -o "$out/mri.swv" --keep 0.02 --json > /dev/null || fail "compress mri"
"$bin" iso "$out/mri.swv" -o "$out/s.obj" --tau 60 --json > "$out/s.json" || fail "isosurface"
$py - "$out/s.json" "$(count "$out/s.obj" v)" "$(count "$out/s.obj" f)" <<'PY' || fail "isosurface counts"
import json, sys
j = json.load(open(sys.argv[1]))
assert j["vertices"] == int(sys.argv[2]) and j["triangles"] == int(sys.argv[3]), (j["vertices"], j["triangles"], sys.argv[2:])
assert "max_error" not in j and "rms_error" not in j
assert j["level_set_distance_max"] < 1e-6, j["level_set_distance_max"]
PY

# Every schema setting of a group is a flag of the commands that take the group.
"$bin" settings --json > "$out/settings.json" || fail "settings"
for cmd in mesh iso region; do
  "$bin" $cmd --help > "$out/help_$cmd.txt"
  $py - "$out/settings.json" "$out/help_$cmd.txt" <<'PY' || fail "$cmd flags"
import json, sys
help = open(sys.argv[2]).read()
for s in json.load(open(sys.argv[1])):
    if s["group"] == "reconstruction":
        assert s["flag"] in help, s["flag"]
PY
done
"$bin" compress --help | grep -q -- "--coder" || fail "compress --coder"

# Setting errors: the core names the setting, the command line its flag.
if "$bin" compress "$dem" -o "$out/x.swv" --bits 40 2> "$out/e1.txt"; then fail "--bits 40 accepted"; fi
grep -q -- "--bits: quantisation bits must be 0…31, got 40" "$out/e1.txt" || fail "bits message: $(cat "$out/e1.txt")"
if "$bin" iso "$dem" -o "$out/x.obj" --tau 500 --method marching_cubes 2> "$out/e2.txt"; then fail "bad method accepted"; fi
grep -q -- "--method: crossing method must be one of auto, bspline, linear, mc, bspline-mc" "$out/e2.txt" || fail "method message: $(cat "$out/e2.txt")"
if "$bin" compress "$dem" -o "$out/x.swv" --keep 2 2> "$out/e3.txt"; then fail "--keep 2 accepted"; fi
grep -q -- "--keep: the kept fraction must be in (0, 1]" "$out/e3.txt" || fail "keep message: $(cat "$out/e3.txt")"
[[ ! -e "$out/x.swv" && ! -e "$out/x.obj" ]] || fail "output written on error"

# A parametric surface compresses as the studio does: three coordinate streams (x, y, z) in one
# component bundle, which info, decompress and mesh read; --as-volume keeps the one-grid way.
goblet=$data/parametric/goblet.json
"$bin" compress "$goblet" -o "$out/goblet.swv" --psnr 45 --json > "$out/goblet.json" || fail "compress goblet"
"$bin" compress "$goblet" -o "$out/goblet_volume.swv" --psnr 45 --as-volume --json > "$out/goblet_volume.json" ||
  fail "compress goblet --as-volume"
$py - "$out/goblet.json" "$out/goblet_volume.json" "$out/goblet.swv" <<'PY' || fail "goblet report"
import json, os, sys
j, v = json.load(open(sys.argv[1])), json.load(open(sys.argv[2]))
assert set(j["coordinate_streams"]) == {"x", "y", "z"}, j
assert j["compressed_bytes"] == os.path.getsize(sys.argv[3]) > sum(j["coordinate_streams"].values())
assert "coordinate_streams" not in v
# The target holds for the whole surface, and levels along u and v pay: fewer bytes.
assert 45 <= j["psnr_db"] < 46 and v["psnr_db"] >= 45, (j["psnr_db"], v["psnr_db"])
assert j["compressed_bytes"] < 0.6 * v["compressed_bytes"], (j["compressed_bytes"], v["compressed_bytes"])
PY
"$bin" info "$out/goblet.swv" --json > "$out/goblet_info.json" || fail "info goblet"
$py -c "import json,sys; j=json.load(open(sys.argv[1])); assert j['bundle'] and [c['name'] for c in j['components']]==['x','y','z'] and all(c['valid'] and c['dims']==[100,100] for c in j['components']), j" "$out/goblet_info.json" || fail "info bundle"
"$bin" decompress "$out/goblet.swv" -o "$out/goblet_back.json" --channels 2 --json > "$out/goblet_back_report.json" || fail "decompress goblet"
$py -c "import json,sys; j=json.load(open(sys.argv[1])); assert j['dims']==[100,100,3] and j['channels_used']==2, j" "$out/goblet_back_report.json" || fail "decompress bundle"
"$bin" mesh "$out/goblet.swv" -o "$out/goblet.obj" --json > "$out/goblet_mesh.json" || fail "mesh goblet bundle"
[[ $(count "$out/goblet.obj" f) -gt 100 ]] || fail "goblet mesh empty"
if "$bin" iso "$out/goblet.swv" -o "$out/g.obj" --tau 0 2> "$out/e4.txt"; then fail "iso of a parametric surface accepted"; fi
head -c 100 "$out/goblet.swv" > "$out/goblet_cut.swv"
if "$bin" info "$out/goblet_cut.swv" 2> "$out/e5.txt"; then fail "cut bundle accepted"; fi
grep -q "goblet_cut.swv.*exceeds the file.*byte offset" "$out/e5.txt" || fail "cut bundle message: $(cat "$out/e5.txt")"
echo "app_layer_test: all checks passed"
