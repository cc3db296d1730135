#!/usr/bin/env bash
# splinewave-studio command line: --screenshot writes a PNG of the requested size and exits 0;
# a missing file, a bad --size and an unwritable output exit non-zero with a message, no crash.
# (The other option errors are covered by studio_options_test without starting the program.)
# Usage: studio_cli_test.sh STUDIO SAMPLE_DATA_DIR OUTPUT_DIR
set -uo pipefail
studio=$1 data=$2 out=$3
dem=$data/terrain/jacksboro_fault_dem.tif
failures=0
fail() { echo "FAIL: $*"; failures=$((failures + 1)); }

# expect_error NAME EXPECTED_RC PATTERN ARGS...: exit code EXPECTED_RC (not a signal), stderr ~ PATTERN
expect_error() {
  local name=$1 want=$2 pattern=$3; shift 3
  local err rc
  err=$("$studio" "$@" 2>&1 >/dev/null); rc=$?
  if [[ $rc -ne $want ]]; then fail "$name: exit code $rc, expected $want ($err)"; return; fi
  if ! grep -qiE -- "$pattern" <<<"$err"; then fail "$name: message '$err' lacks /$pattern/"; return; fi
  echo "ok: $name ($rc: $(grep -i error <<<"$err" | head -1))"
}

png=$out/studio_cli_dem.png
rm -f "$png"
if "$studio" "$dem" --screenshot "$png" --size 320x200; then
  if [[ ! -s $png ]]; then fail "screenshot: no file"; else
    size=$(python3 -c "import struct,sys;d=open(sys.argv[1],'rb').read(24);print('%dx%d'%struct.unpack('>II',d[16:24]))" "$png")
    [[ $size == 320x200 ]] && echo "ok: screenshot $size" || fail "screenshot size $size"
  fi
else
  fail "screenshot: exit code $?"
fi

# --channel-costs: the stream played again one channel at a time, one JSON line per channel.
costs=$("$studio" "$dem" --screenshot "$png" --size 320x200 --channel-costs 2>/dev/null)
lines=$(grep -c '^{"channels": [0-9]*, "triangles": [0-9]*, "refine_ms": .*"worker_ms": [0-9.]*}$' <<< "$costs")
last=$(tail -n 1 <<< "$costs" | sed 's/^{"channels": \([0-9]*\),.*/\1/')
if [[ $lines -ge 4 && $lines == "$last" ]]; then echo "ok: --channel-costs, $lines channels"; else
  fail "--channel-costs printed $lines lines, last channel $last: $costs"; fi
expect_error channel-costs-without-screenshot 2 "--channel-costs needs --screenshot" "$dem" --channel-costs

# --first-picture: what opening draws first, without the compression; it says how long that took.
png=$out/studio_cli_first.png
rm -f "$png"
if said=$("$studio" "$dem" --screenshot "$png" --size 320x200 --first-picture); then
  [[ -s $png ]] && echo "ok: first picture" || fail "first picture: no file"
  [[ $said == *"first picture of"*" ms"* ]] && echo "ok: first picture timed" || fail "first picture: said '$said'"
else
  fail "first picture: exit code $?"
fi

# A project: opens it, compresses, meshes and renders the reconstruction from 3 channels.
project=$data/projects/terrain_constraint_ellipse.swproj
png=$out/studio_cli_project.png
rm -f "$png"
if "$studio" "$project" --screenshot "$png" --size 320x200 --channels 3; then
  [[ -s $png ]] && echo "ok: project screenshot" || fail "project screenshot: no file"
else
  fail "project screenshot: exit code $?"
fi
head -c 300 "$project" > "$out/truncated.swproj"
expect_error truncated-project 1 "truncated\.swproj.*not a valid project file" "$out/truncated.swproj" --screenshot "$out/x.png"
sed 's/"version": 1/"version": 7/' "$project" > "$out/newer.swproj"
expect_error newer-project 1 "newer Splinewave Studio" "$out/newer.swproj" --screenshot "$out/x.png"

expect_error missing-file 1 "no-such-file\.tif" "$out/no-such-file.tif" --screenshot "$out/x.png"
expect_error bad-size 2 "--size" "$dem" --screenshot "$out/x.png" --size 12by34
expect_error unwritable-output 1 "does not exist" "$dem" --screenshot /nonexistent-dir/x.png
expect_error screenshot-without-file 2 "needs a FILE" --screenshot "$out/x.png"

exit $((failures > 0))
