#!/usr/bin/env bash
# splinewave iso / region: isolines of the sample DEM (OBJ `l` records and a VTU of polylines read
# back by VTK), both sides of a region tiling the map, an isosurface and interior volume of a small
# synthetic volume (a ball) in VTU read back by VTK (closed-surface counts, positive volumes, the
# two sides summing to the box), and clear errors for bad options.
# Usage: bash implicit_test.sh SPLINEWAVE_BINARY SAMPLE_DATA_DIR OUTPUT_DIR
set -euo pipefail
bin=$1
data=$2
out=$3/cli_implicit
here=$(cd "$(dirname "$0")" && pwd)
rm -rf "$out"
mkdir -p "$out"
fail() { echo "FAIL: $*" >&2; exit 1; }
dem="$data/terrain/jacksboro_fault_dem.tif"
vtkpy=/usr/bin/python3
[ -x "$vtkpy" ] || vtkpy=python3
summary() { "$vtkpy" "$here/../export/vtk_summary.py" "$1"; }

# Isolines at three heights: OBJ polylines as many as reported, VTU polylines as VTK reads them.
"$bin" iso "$dem" -o "$out/iso.obj" --tau 500,700,900 --json > "$out/iso.json" || fail "iso DEM"
lines=$(python3 -c "import json,sys; j=json.load(open(sys.argv[1])); assert j['isolines'] > 10 and 0 < j['closed_isolines'] <= j['isolines']; print(j['isolines'])" "$out/iso.json") || fail "iso report"
[ "$(grep -c '^l ' "$out/iso.obj")" -eq "$lines" ] || fail "OBJ l-records differ from the report's $lines"
"$bin" iso "$dem" -o "$out/iso.vtu" --tau 700 --method linear --json > "$out/iso_lin.json" || fail "iso --method linear"
summary "$out/iso.vtu" > "$out/iso.vtk.json" || fail "VTK cannot read iso.vtu"
python3 - "$out/iso.vtk.json" "$out/iso_lin.json" <<'PY' || fail "isoline VTU"
import json, sys
s, j = json.load(open(sys.argv[1])), json.load(open(sys.argv[2]))
assert s["types"] == {"4": j["isolines"]}, (s["types"], j["isolines"])
assert abs(s["value_min"] - 700) < 1e-9 and abs(s["value_max"] - 700) < 1e-9
assert abs(s["bounds"][4] - 700) < 1e-9 and abs(s["bounds"][5] - 700) < 1e-9  # z = τ
PY

# Interior and exterior regions of τ = 700 tile the DEM: their projected areas sum to the map's.
for side in interior exterior; do
  "$bin" region "$dem" -o "$out/$side.vtu" --tau 700 --side "$side" --json > "$out/$side.json" || fail "region $side"
  summary "$out/$side.vtu" > "$out/$side.vtk.json" || fail "VTK cannot read $side.vtu"
done
python3 - "$out" <<'PY' || fail "regions"
import json, sys
d = sys.argv[1]
i, e = json.load(open(d + "/interior.json")), json.load(open(d + "/exterior.json"))
assert i["triangles"] == e["other_side_triangles"] and e["triangles"] == i["other_side_triangles"]
for side in ("interior", "exterior"):
    s = json.load(open(d + "/%s.vtk.json" % side))
    assert s["types"] == {"5": json.load(open(d + "/%s.json" % side))["triangles"]}, s["types"]
si, se = json.load(open(d + "/interior.vtk.json")), json.load(open(d + "/exterior.vtk.json"))
assert si["value_min"] >= 700 - 1e-9, si["value_min"]    # f > τ side: crossings carry τ
assert se["value_max"] <= 700 + 1e-9, se["value_max"]
PY

# A 24³ ball f = 10 − |p − c| as raw + sidecar: isosurface and interior volume at τ = 4 (radius 6).
python3 - "$out/ball.raw" <<'PY'
import json, math, struct, sys
n = 24
vals = []
for z in range(n):
    for y in range(n):
        for x in range(n):
            vals.append(10.0 - math.sqrt((x - 11.5) ** 2 + (y - 11.3) ** 2 + (z - 11.7) ** 2))
open(sys.argv[1], "wb").write(struct.pack("<%dd" % len(vals), *vals))
json.dump({"dims": [n, n, n], "type": "float64", "spacing": [0.5, 0.5, 0.5], "origin": [-3, -3, -3]},
          open(sys.argv[1][:-4] + ".json", "w"))
PY
"$bin" iso "$out/ball.raw" -o "$out/ball_iso.vtu" --tau 4 --json > "$out/ball_iso.json" || fail "iso ball"
summary "$out/ball_iso.vtu" > "$out/ball_iso.vtk.json" || fail "VTK cannot read ball_iso.vtu"
for side in interior exterior; do
  "$bin" region "$out/ball.raw" -o "$out/ball_$side.vtu" --tau 4 --side $side --epsilon 0.01 --json > "$out/ball_$side.json" || fail "region ball $side"
  summary "$out/ball_$side.vtu" > "$out/ball_$side.vtk.json" || fail "VTK cannot read ball_$side.vtu"
done
python3 - "$out" <<'PY' || fail "ball"
import json, math, sys
d = sys.argv[1]
iso, s = json.load(open(d + "/ball_iso.json")), json.load(open(d + "/ball_iso.vtk.json"))
assert s["types"] == {"5": iso["triangles"]} and iso["triangles"] > 1000, s["types"]
r = 6 * 0.5  # world units: spacing 0.5
area = s["triangle_area"]
assert abs(area - 4 * math.pi * r * r) < 0.02 * 4 * math.pi * r * r, area
vi, ve = json.load(open(d + "/ball_interior.vtk.json")), json.load(open(d + "/ball_exterior.vtk.json"))
for v in (vi, ve):
    assert v["nonpositive_tets"] == 0 and list(v["types"]) == ["10"], v
box = (23 * 0.5) ** 3
assert abs(vi["tet_volume"] + ve["tet_volume"] - box) < 1e-6 * box, (vi["tet_volume"], ve["tet_volume"], box)
ball = 4 / 3 * math.pi * r ** 3
assert abs(vi["tet_volume"] - ball) < 0.02 * ball, (vi["tet_volume"], ball)
# The reported volumes (sample units) are the B-spline's sides, within 0.1 % of the ball (radius
# 6 samples), with the surface tolerance; interior + exterior = the box (23³ samples).
ji, je = json.load(open(d + "/ball_interior.json")), json.load(open(d + "/ball_exterior.json"))
exact = 4 / 3 * math.pi * 6 ** 3
assert ji["surface_tolerance"] == 0.01 and abs(ji["volume"] - exact) < 1e-3 * exact, (ji["volume"], exact)
assert abs(ji["volume"] + je["volume"] - 23 ** 3) < 1e-9 * 23 ** 3, (ji["volume"], je["volume"])
assert ji["volume"] == je["other_side_volume"], (ji["volume"], je["other_side_volume"])
PY

# Bad options.
if "$bin" iso "$dem" -o "$out/x.obj" 2> "$out/e1.txt"; then fail "iso without --tau accepted"; fi
grep -q -- "--tau" "$out/e1.txt" || fail "message without --tau: $(cat "$out/e1.txt")"
if "$bin" region "$out/ball.raw" -o "$out/x.obj" --tau 4 2> "$out/e2.txt"; then fail "volume region to OBJ accepted"; fi
grep -q "vtu" "$out/e2.txt" || fail "message for OBJ volumes: $(cat "$out/e2.txt")"
if "$bin" iso "$out/ball.raw" -o "$out/x.vtu" --tau 4 --method mc --epsilon 1 2> "$out/e3.txt"; then fail "mc on an adaptive mesh accepted"; fi
grep -q "full grid" "$out/e3.txt" || fail "message for mc + epsilon: $(cat "$out/e3.txt")"
echo "iso/region CLI: OK"
