#!/usr/bin/env bash
# Medical formats end to end: a DICOM series written from the sample MRI with pydicom
# (tests/data/make_dicom_series.py) converts to NIfTI, NRRD and MetaImage sample for sample
# (slope x voxel + intercept) with its spacing and its orientation in the NIfTI qform/sform;
# several series are listed and --series picks one; gaps, unequal spacing and an undecodable
# transfer syntax each give their message. The sample MRI through .nrrd / .nhdr / .mha / .mhd
# and back is unchanged, and independent readers agree: teem's unu reads our NRRD, VTK's
# vtkMetaImageReader our MetaImage, and we read the NRRD unu writes.
# Usage: bash medical_formats_test.sh SPLINEWAVE_BINARY SAMPLE_DATA_DIR OUTPUT_DIR
set -euo pipefail
bin=$1
data=$2
out=$3/cli_medical
here=$(cd "$(dirname "$0")" && pwd)
rm -rf "$out"
mkdir -p "$out"
fail() { echo "FAIL: $*" >&2; exit 1; }
py=/usr/bin/python3 # Debian's interpreter: python3-pydicom, python3-vtk9
[ -x "$py" ] || py=python3
mri="$data/volume/colin27_t1_1mm.nii.gz"
"$py" "$here/../data/make_dicom_series.py" "$mri" "$out/dicom" > "$out/dicom.json" || fail "pydicom series"
"$bin" convert "$mri" -o "$out/mri.raw" -q || fail "MRI to raw"

# DICOM folder -> NIfTI / NRRD / MetaImage, each back to raw and compared with 2 x MRI - 10.
for ext in nii.gz nrrd mha; do
  "$bin" convert "$out/dicom/series" -o "$out/head.$ext" -q || fail "convert series -o head.$ext"
  "$bin" convert "$out/head.$ext" -o "$out/head_$ext.raw" -q || fail "head.$ext to raw"
done
"$py" - "$out" <<'PY' || fail "DICOM volume differs"
import gzip, json, struct, sys
import numpy as np
d = sys.argv[1]
info = json.load(open(d + "/dicom.json"))
meta = json.load(open(d + "/mri.json"))
mri = np.fromfile(d + "/mri.raw", dtype=np.uint8).astype(float)
expected = info["slope"] * mri + info["intercept"]
for ext in ("nii.gz", "nrrd", "mha"):
    m = json.load(open(d + "/head_%s.json" % ext))
    assert m["dims"] == meta["dims"], (ext, m["dims"])
    dtype = {"uint16": "<u2", "int16": "<i2", "float32": "<f4", "float64": "<f8"}[m["type"]]
    v = np.fromfile(d + "/head_%s.raw" % ext, dtype=dtype).astype(float)
    assert m["type"] == "int16", (ext, m["type"])  # 2 x uint8 - 10 fits int16 (no scaling field in raw)
    assert np.array_equal(v, expected), (ext, np.abs(v - expected).max())
    assert np.allclose(m["spacing"], info["spacing"], atol=1e-6), (ext, m["spacing"])
# NIfTI header: scl_slope/inter, qform/sform codes and the sform = the series' affine in RAS.
h = gzip.open(d + "/head.nii.gz", "rb").read(348)
slope, inter = struct.unpack("<ff", h[112:120])
qcode, scode = struct.unpack("<hh", h[252:256])
srow = np.array(struct.unpack("<12f", h[280:328])).reshape(3, 4)
assert (slope, inter) == (2.0, -10.0) and qcode == 1 and scode == 1, (slope, inter, qcode, scode)
flip = np.array([-1.0, -1.0, 1.0])
for a, key in enumerate(("row_dir", "col_dir", "normal")):
    assert np.allclose(srow[:, a], flip * np.array(info[key]) * info["spacing"][a], atol=1e-5), (a, srow[:, a])
assert np.allclose(srow[:, 3], flip * np.array(info["first"]), atol=1e-4), srow[:, 3]
PY

# One file of the series reads the series; a multi-frame file reads its frames in position order.
one=$(ls "$out/dicom/series" | head -1)
"$bin" convert "$out/dicom/series/$one" -o "$out/one.nrrd" -q || fail "convert one file of the series"
grep -aq "^sizes: 181 217 181$" "$out/one.nrrd" || fail "one file did not give the whole series"
"$bin" convert "$out/dicom/multiframe" -o "$out/multi.nhdr" -q || fail "convert multi-frame"
grep -q "^sizes: 181 217 12$" "$out/multi.nhdr" || fail "multi-frame sizes"

# Several series: listed, --series picks one; each bad series gets its message.
expect_error() { # PATTERN COMMAND...
  local pattern=$1
  shift
  if "$@" > "$out/err.out" 2> "$out/err.txt"; then fail "no error from: $*"; fi
  grep -q -- "$pattern" "$out/err.txt" || fail "message for '$*' lacks '$pattern': $(cat "$out/err.txt")"
}
expect_error "2 DICOM series in this folder" "$bin" convert "$out/dicom/two" -o "$out/two.nii.gz"
grep -q -- "--series UID" "$out/err.txt" || fail "the several-series message does not name --series"
second=$("$py" -c "import json,sys; print(json.load(open(sys.argv[1]))['two_uids'][1])" "$out/dicom.json")
grep -q "$second (MR, \"second of two\", 5 files)" "$out/err.txt" || fail "series not listed: $(cat "$out/err.txt")"
"$bin" convert "$out/dicom/two" --series "$second" -o "$out/two.nhdr" -q || fail "--series"
grep -q "^sizes: 181 217 5$" "$out/two.nhdr" || fail "--series read the wrong series"
expect_error "missing slice: a gap of 3 mm" "$bin" convert "$out/dicom/gap" -o "$out/gap.nii.gz"
expect_error "unequal slice spacing: 2.1 mm" "$bin" convert "$out/dicom/unequal" -o "$out/unequal.nii.gz"
expect_error "unsupported transfer syntax 1.2.840.10008.1.2.4.100" "$bin" convert "$out/dicom/syntax" -o "$out/s.nii.gz"
[ ! -e "$out/gap.nii.gz" ] && [ ! -e "$out/two.nii.gz" ] || fail "a failed conversion left a file"

# The sample MRI through every NRRD / MetaImage flavour and back: unchanged.
for ext in nrrd nhdr mha mhd; do
  "$bin" convert "$mri" -o "$out/mri.$ext" -q || fail "MRI to .$ext"
  "$bin" convert "$out/mri.$ext" -o "$out/mri_$ext.raw" -q || fail ".$ext to raw"
  cmp -s "$out/mri.raw" "$out/mri_$ext.raw" || fail "MRI through .$ext changed"
  cmp -s "$out/mri.json" "$out/mri_$ext.json" || fail "MRI geometry through .$ext changed: $(cat "$out/mri_$ext.json")"
done
# Independent readers: teem's unu (NRRD both ways), VTK (MetaImage).
if command -v teem-unu > /dev/null; then
  teem-unu save -f nrrd -e raw -i "$out/mri.nrrd" -o "$out/unu.nrrd" || fail "unu cannot read our .nrrd"
  tail -c "$(stat -c %s "$out/mri.raw")" "$out/unu.nrrd" | cmp -s - "$out/mri.raw" || fail "unu reads other samples"
  teem-unu save -f nrrd -e gzip -i "$out/mri.nhdr" -o "$out/unu_gz.nrrd" || fail "unu cannot read our .nhdr"
  "$bin" convert "$out/unu_gz.nrrd" -o "$out/unu_gz.raw" -q || fail "we cannot read unu's gzip NRRD"
  cmp -s "$out/unu_gz.raw" "$out/mri.raw" || fail "unu's NRRD reads as other samples"
else
  echo "medical_formats_test: teem-unu not installed (scripts/install_deps.sh), NRRD cross-check skipped" >&2
fi
"$py" - "$out" <<'PY' || fail "VTK reads our MetaImage differently"
import sys
import numpy as np
import vtk
from vtk.util import numpy_support
d = sys.argv[1]
mri = np.fromfile(d + "/mri.raw", dtype=np.uint8)
for f in ("mri.mha", "mri.mhd"):
    r = vtk.vtkMetaImageReader()
    r.SetFileName(d + "/" + f)
    r.Update()
    img = r.GetOutput()
    assert img.GetDimensions() == (181, 217, 181), img.GetDimensions()
    assert img.GetSpacing() == (1.0, 1.0, 1.0), img.GetSpacing()
    v = numpy_support.vtk_to_numpy(img.GetPointData().GetScalars())
    assert np.array_equal(v, mri), f
PY
echo "medical_formats_test: ok"
