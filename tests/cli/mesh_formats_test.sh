#!/usr/bin/env bash
# `-o` picks the mesh format by extension in every geometry command: an isosurface of a reduced
# copy of the sample MRI (every 6th voxel, made here) and a terrain mesh of the sample DEM written
# as OBJ, VTU, VTP, PLY and STL, each read back by VTK's own reader (tests/export/mesh_summary.py)
# with the counts --json reports under "written" and the OBJ's triangle corners; isolines in VTP;
# clear errors for formats that cannot hold polylines or tetrahedra.
# Usage: bash mesh_formats_test.sh SPLINEWAVE_BINARY SAMPLE_DATA_DIR OUTPUT_DIR
set -euo pipefail
bin=$1
data=$2
out=$3/cli_mesh_formats
here=$(cd "$(dirname "$0")" && pwd)
rm -rf "$out"
mkdir -p "$out"
fail() { echo "FAIL: $*" >&2; exit 1; }
vtkpy=/usr/bin/python3
[ -x "$vtkpy" ] || vtkpy=python3
summary() { "$vtkpy" "$here/../export/mesh_summary.py" "$@"; }

# A 31 x 37 x 31 head: every 6th voxel of the sample MRI, as raw + sidecar (spacing 6 mm).
"$bin" convert "$data/volume/colin27_t1_1mm.nii.gz" -o "$out/mri.raw" -q || fail "convert MRI"
python3 - "$out" <<'PY'
import json, sys
d = sys.argv[1]
meta = json.load(open(d + "/mri.json"))
nx, ny, nz = meta["dims"]
raw = open(d + "/mri.raw", "rb").read()
small = bytearray()
for z in range(0, nz, 6):
    for y in range(0, ny, 6):
        row = raw[(z * ny + y) * nx:(z * ny + y + 1) * nx]
        small += row[::6]
dims = [len(range(0, n, 6)) for n in (nx, ny, nz)]
open(d + "/head.raw", "wb").write(small)
json.dump({"dims": dims, "type": "uint8", "spacing": [6.0, 6.0, 6.0], "origin": meta["origin"]}, open(d + "/head.json", "w"))
PY

check() { # FILE REPORT REFERENCE_OBJ
  summary "$1" --compare "$3" > "$1.vtk.json" || fail "VTK cannot read $1"
  python3 - "$1" "$1.vtk.json" "$2" <<'PY' || fail "$1 differs from its report or the OBJ"
import json, sys
path, s, j = sys.argv[1], json.load(open(sys.argv[2])), json.load(open(sys.argv[3]))
w = j["written"]
assert w["format"] == path.rsplit(".", 1)[1], w
assert s["triangles"] == w["triangles"] == j["triangles"], (s["triangles"], w, j["triangles"])
if w["format"] == "stl":
    assert w["points"] == 3 * w["triangles"], w        # corners as stored; VTK merges them
else:
    assert s["points"] == w["points"], (s["points"], w)
assert s["max_corner_rel_diff"] < 1e-6, s["max_corner_rel_diff"]
PY
}

for ext in obj vtu vtp ply stl; do
  "$bin" iso "$out/head.json" --tau 80 -o "$out/head.$ext" --json > "$out/iso_$ext.json" || fail "iso -o head.$ext"
done
for ext in obj vtu vtp ply stl; do check "$out/head.$ext" "$out/iso_$ext.json" "$out/head.obj"; done
python3 - "$out/iso_vtp.json" "$out/head.vtp.vtk.json" <<'PY' || fail "isosurface world coordinates"
import json, sys
j, s = json.load(open(sys.argv[1])), json.load(open(sys.argv[2]))
assert j["triangles"] > 1000, j["triangles"]
b = s["bounds"]   # millimetres: origin (-90, -125, -71) + index x 6 mm, inside the 181 x 217 x 181 mm box
assert -91 < b[0] < b[1] < 91 and -126 < b[2] < b[3] < 92 and -72 < b[4] < b[5] < 110, b
assert abs(s["value_min"] - 80) < 1e-9 and abs(s["value_max"] - 80) < 1e-9
PY

# A terrain mesh (mesh) and a region (region) of the DEM in PLY and STL, isolines in VTP.
dem="$data/terrain/jacksboro_fault_dem.tif"
for ext in obj ply stl vtp; do
  "$bin" mesh "$dem" --epsilon 20 -o "$out/dem.$ext" --json > "$out/mesh_$ext.json" || fail "mesh -o dem.$ext"
done
for ext in ply stl vtp; do check "$out/dem.$ext" "$out/mesh_$ext.json" "$out/dem.obj"; done
"$bin" region "$dem" --tau 700 -o "$out/region.ply" --json > "$out/region.json" || fail "region -o .ply"
"$bin" region "$dem" --tau 700 -o "$out/region.obj" --json > /dev/null || fail "region -o .obj"
check "$out/region.ply" "$out/region.json" "$out/region.obj"
"$bin" iso "$dem" --tau 500,700 -o "$out/iso.vtp" --json > "$out/isolines.json" || fail "iso -o .vtp"
summary "$out/iso.vtp" > "$out/iso.vtp.vtk.json" || fail "VTK cannot read iso.vtp"
python3 - "$out/isolines.json" "$out/iso.vtp.vtk.json" <<'PY' || fail "isolines in VTP"
import json, sys
j, s = json.load(open(sys.argv[1])), json.load(open(sys.argv[2]))
assert s["polylines"] == j["isolines"] == j["written"]["polylines"] > 10, (s["polylines"], j["isolines"])
assert s["points"] == j["written"]["points"], (s["points"], j["written"])
PY

# Formats that cannot hold the content: one clear message each, before any work, no file.
expect_error() { # PATTERN COMMAND...
  local pattern=$1
  shift
  if "$@" > "$out/err.out" 2> "$out/err.txt"; then fail "no error from: $*"; fi
  grep -q -- "$pattern" "$out/err.txt" || fail "message for '$*' lacks '$pattern': $(cat "$out/err.txt")"
}
expect_error "iso.stl: polylines need a .obj, .vtu or .vtp file (stl holds triangles only)" \
  "$bin" iso "$dem" --tau 700 -o "$out/iso.stl"
expect_error "vol.ply: tetrahedra need a .vtu file (ply holds no volumes)" "$bin" mesh "$out/head.json" -o "$out/vol.ply"
expect_error "head.off: unknown extension (use .obj, .vtu, .vtp, .ply or .stl)" \
  "$bin" iso "$out/head.json" --tau 80 -o "$out/head.off"
[ ! -e "$out/iso.stl" ] && [ ! -e "$out/vol.ply" ] || fail "a rejected output was written"
echo "mesh_formats_test: ok"
