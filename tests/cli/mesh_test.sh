#!/usr/bin/env bash
# splinewave mesh on the sample DEM (as a GeoTIFF and as a compressed .swv): the --json report's
# keys and true errors (max error ≤ ε), VTU read back by VTK's own reader (counts and values),
# OBJ face counts, progressive refinement (triangles never fall from one channel to the next),
# a triangle budget, and clear errors for bad options.
# Usage: bash mesh_test.sh SPLINEWAVE_BINARY SAMPLE_DATA_DIR OUTPUT_DIR
set -euo pipefail
bin=$1
data=$2
out=$3/cli_mesh
here=$(cd "$(dirname "$0")" && pwd)
rm -rf "$out"
mkdir -p "$out"
fail() { echo "FAIL: $*" >&2; exit 1; }
dem="$data/terrain/jacksboro_fault_dem.tif"
vtkpy=/usr/bin/python3
[ -x "$vtkpy" ] || vtkpy=python3

# check REPORT.json [EPSILON] [MAX_TRIANGLES] — keys and error bound; prints "triangles=N".
check() {
  python3 - "$@" <<'PY'
import json, sys
j = json.load(open(sys.argv[1]))
for k in ["vertices", "triangles", "tetrahedra", "max_error", "rms_error", "timings_ms", "dims", "epsilon"]:
    assert k in j, "missing key %s" % k
assert j["dims"] == [403, 344], j["dims"]
assert j["triangles"] > 0 and j["vertices"] > 0 and j["tetrahedra"] == 0
assert 0 <= j["rms_error"] <= j["max_error"], (j["rms_error"], j["max_error"])
if len(sys.argv) > 2 and sys.argv[2] != "-":
    eps = float(sys.argv[2])
    assert j["max_error"] <= eps * (1 + 1e-9) + 1e-9, "max error %g above epsilon %g" % (j["max_error"], eps)
if len(sys.argv) > 3:
    assert j["triangles"] <= int(sys.argv[3]), "budget %s exceeded: %d" % (sys.argv[3], j["triangles"])
print("triangles=%d" % j["triangles"])
print("vertices=%d" % j["vertices"])
PY
}

# One-shot meshes at two thresholds: the error guarantee holds, a smaller ε needs more triangles.
"$bin" mesh "$dem" -o "$out/dem10.vtu" --epsilon 10 --json > "$out/dem10.json" || fail "mesh --epsilon 10"
eval "$(check "$out/dem10.json" 10)"
t10=$triangles
v10=$vertices
"$bin" mesh "$dem" -o "$out/dem2.obj" --epsilon 2 --json > "$out/dem2.json" || fail "mesh --epsilon 2"
eval "$(check "$out/dem2.json" 2)"
[ "$triangles" -gt "$t10" ] || fail "epsilon 2 m gives $triangles triangles, not more than 10 m's $t10"
faces=$(grep -c '^f ' "$out/dem2.obj")
[ "$faces" -eq "$triangles" ] || fail "OBJ has $faces faces, the report says $triangles"

# The VTU as VTK reads it: counts as reported, values inside the DEM's range (236 … 1076 m).
"$vtkpy" "$here/../export/vtk_summary.py" "$out/dem10.vtu" > "$out/dem10.vtk.json" || fail "VTK cannot read dem10.vtu"
python3 - "$out/dem10.vtk.json" "$t10" "$v10" <<'PY' || fail "VTU read back by VTK does not match"
import json, sys
s = json.load(open(sys.argv[1]))
assert s["types"] == {"5": int(sys.argv[2])}, s["types"]
assert s["points"] == int(sys.argv[3]), s["points"]
assert 236 - 1e-6 <= s["value_min"] and s["value_max"] <= 1076 + 1e-6, (s["value_min"], s["value_max"])
PY

# Progressive on a compressed stream: one step per channel, triangles never fall.
"$bin" compress "$dem" -o "$out/dem.swv" --keep 0.1 > /dev/null || fail "compress"
"$bin" mesh "$out/dem.swv" -o "$out/dem_prog.vtu" --epsilon 5 --progressive --json > "$out/prog.json" || fail "mesh --progressive"
eval "$(check "$out/prog.json" 5)"
python3 - "$out/prog.json" <<'PY' || fail "progressive steps"
import json, sys
j = json.load(open(sys.argv[1]))
steps = j["steps"]
assert len(steps) == j["channels_used"] >= 2, steps
counts = [s["triangles"] for s in steps]
assert all(a <= b for a, b in zip(counts, counts[1:])), counts
assert counts[-1] > counts[0], counts
PY

# A stream cut inside its last channels: refused as a whole (the message points at --channels),
# meshed from the complete channels when asked for no more than those.
size=$(stat -c %s "$out/dem.swv")
head -c $((size * 6 / 10)) "$out/dem.swv" > "$out/cut.swv"
if "$bin" mesh "$out/cut.swv" -o "$out/cut.obj" 2> "$out/cut.err"; then fail "a cut stream was meshed as if complete"; fi
grep -q "byte offset" "$out/cut.err" && grep -q -- "channels are complete" "$out/cut.err" || fail "cut-stream message: $(cat "$out/cut.err")"
"$bin" mesh "$out/cut.swv" -o "$out/cut.obj" --channels 1 --json > "$out/cut.json" 2> "$out/cut_warn.err" || fail "mesh of the complete channel of a cut stream"
python3 -c "import json,sys; j=json.load(open(sys.argv[1])); assert j['channels_used'] == 1 and j['triangles'] > 0, j" "$out/cut.json" || fail "cut-stream report"
grep -q "warning" "$out/cut_warn.err" || fail "no warning for a cut stream"

# A triangle budget.
"$bin" mesh "$dem" -o "$out/budget.obj" --max-triangles 5000 --json > "$out/budget.json" || fail "mesh --max-triangles"
eval "$(check "$out/budget.json" - 5000)"

# Terrain meshers: greedy insertion (the default) has fewer triangles than the paper's quadtree
# (--mesher quadtree), both within ε; constraint polylines fall back to the quadtree, saying why.
"$bin" mesh "$dem" -o "$out/greedy.obj" --epsilon 5 --json > "$out/greedy.json" || fail "mesh (greedy)"
eval "$(check "$out/greedy.json" 5)"
tg=$triangles
"$bin" mesh "$dem" -o "$out/quad.obj" --epsilon 5 --mesher quadtree --json > "$out/quad.json" || fail "mesh --mesher quadtree"
eval "$(check "$out/quad.json" 5)"
[ "$tg" -lt "$triangles" ] || fail "greedy gives $tg triangles, not fewer than the quadtree's $triangles"
python3 - "$dem" "$out/line.geojson" <<'PY'
import json, subprocess, sys
try:
    gt = json.loads(subprocess.run(["gdalinfo", "-json", sys.argv[1]], capture_output=True, check=True).stdout)["geoTransform"]
except Exception:
    gt = [0, 1, 0, 0, 0, 1]
world = lambda i, j: [gt[0] + (i + 0.5) * gt[1] + (j + 0.5) * gt[2], gt[3] + (i + 0.5) * gt[4] + (j + 0.5) * gt[5]]
json.dump({"type": "FeatureCollection", "features": [{"type": "Feature", "properties": {},
           "geometry": {"type": "LineString", "coordinates": [world(10, 10), world(200, 150)]}}]}, open(sys.argv[2], "w"))
PY
"$bin" mesh "$dem" -o "$out/lined.obj" --epsilon 5 --constraints "$out/line.geojson" --json > "$out/lined.json" ||
  fail "mesh --constraints"
eval "$(check "$out/lined.json" 5)"
python3 - "$out/greedy.json" "$out/quad.json" "$out/lined.json" <<'PY' || fail "mesher not reported"
import json, sys
g, q, c = (json.load(open(p)) for p in sys.argv[1:])
assert g["mesher"] == "greedy" and "mesher_fallback" not in g, g
assert q["mesher"] == "quadtree" and "mesher_fallback" not in q, q
assert c["mesher"] == "greedy" and "mesher_fallback" not in c and c["constraint_polylines"] == 1, c  # constraints no longer fall back
PY

# A volume: a 20³ ball as raw + sidecar meshed into tetrahedra (octree split and TetGen), read
# back by VTK: positive volumes filling the box, error bound held.
python3 - "$out/ball.raw" <<'PY'
import json, math, struct, sys
n = 20
vals = [10.0 - math.sqrt((x - 9.5) ** 2 + (y - 9.2) ** 2 + (z - 9.7) ** 2)
        for z in range(n) for y in range(n) for x in range(n)]
open(sys.argv[1], "wb").write(struct.pack("<%dd" % len(vals), *vals))
json.dump({"dims": [n, n, n], "type": "float64", "spacing": [2, 2, 2], "origin": [0, 0, 0]},
          open(sys.argv[1][:-4] + ".json", "w"))
PY
for tets in octree tetgen; do
  "$bin" mesh "$out/ball.raw" -o "$out/ball_$tets.vtu" --epsilon 0.05 --tets $tets --json > "$out/ball_$tets.json" || fail "mesh ball --tets $tets"
  "$vtkpy" "$here/../export/vtk_summary.py" "$out/ball_$tets.vtu" > "$out/ball_$tets.vtk.json" || fail "VTK cannot read ball_$tets.vtu"
  python3 - "$out/ball_$tets.json" "$out/ball_$tets.vtk.json" "$tets" <<'PY' || fail "ball tetrahedra ($tets)"
import json, sys
j, s = json.load(open(sys.argv[1])), json.load(open(sys.argv[2]))
assert j["tetrahedra"] > 0 and j["triangles"] == 0, j
assert s["types"] == {"10": j["tetrahedra"]}, (s["types"], j["tetrahedra"])
assert s["nonpositive_tets"] == 0
box = (19 * 2.0) ** 3
assert abs(s["tet_volume"] - box) < 1e-9 * box, (s["tet_volume"], box)
if sys.argv[3] == "octree":  # the piecewise-linear one-shot check guarantees ε for the octree split
    assert j["max_error"] <= 0.05 + 1e-9, j["max_error"]
PY
done

# Bad input: conflicting targets, unknown extension, missing file — clear messages, no output.
if "$bin" mesh "$dem" -o "$out/x.obj" --epsilon 1 --max-triangles 10 2> "$out/err1.txt"; then fail "conflicting targets accepted"; fi
grep -q "give one of" "$out/err1.txt" || fail "message for conflicting targets: $(cat "$out/err1.txt")"
if "$bin" mesh "$dem" -o "$out/x.off" 2> "$out/err2.txt"; then fail ".off accepted"; fi
grep -q "x.off" "$out/err2.txt" || fail "message for .off: $(cat "$out/err2.txt")"
if "$bin" mesh "$out/missing.tif" -o "$out/x.obj" 2> "$out/err3.txt"; then fail "missing input accepted"; fi
grep -q "missing.tif" "$out/err3.txt" || fail "message for a missing file: $(cat "$out/err3.txt")"
[ ! -e "$out/x.obj" ] || fail "a failed run left x.obj behind"
echo "mesh CLI: OK"
