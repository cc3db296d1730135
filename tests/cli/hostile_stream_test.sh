#!/usr/bin/env bash
# Damaged .swv streams through decompress and info: a stream cut inside a channel, a flipped bit
# in a channel, a flipped bit in the header, garbage and an empty file must each exit 1 with one
# message naming the file, what is wrong, the byte offset and (for channels) the channel number;
# a missing file must say so. Nothing may be written for a bad stream.
# Usage: bash hostile_stream_test.sh SPLINEWAVE_BINARY SAMPLE_DATA_DIR OUTPUT_DIR
set -euo pipefail
bin=$1
data=$2
out=$3/cli_hostile_stream
rm -rf "$out"
mkdir -p "$out"
fail() { echo "FAIL: $*" >&2; exit 1; }
dem="$data/terrain/jacksboro_fault_dem.tif"

"$bin" compress "$dem" -o "$out/good.swv" --keep 0.2 > /dev/null || fail "compress"
"$bin" info "$out/good.swv" --json > "$out/info.json" || fail "info on the good stream"
# Offsets of channel 2 (middle of it) and of the header.
read -r ch2_offset ch2_length size < <(python3 -c "
import json; j = json.load(open('$out/info.json')); c = j['channels'][2]
print(c['offset'], c['length'], j['file_bytes'])")
[[ $ch2_length -gt 4 ]] || fail "channel 2 too short for the test"

# expect_failure NAME FILE NEEDLE...: decompress and info both exit 1 with all needles.
expect_failure() {
  local name=$1 file=$2
  shift 2
  local cmd msg rc
  for cmd in decompress info; do
    set +e
    if [[ $cmd == decompress ]]; then
      msg=$("$bin" decompress "$file" -o "$out/$name.tif" 2>&1 > /dev/null)
    else
      msg=$("$bin" info "$file" 2>&1 > /dev/null)
    fi
    rc=$?
    set -e
    [[ $rc -eq 1 ]] || fail "$name: $cmd exit code $rc (want 1): $msg"
    [[ $(printf '%s\n' "$msg" | wc -l) -eq 1 ]] || fail "$name: $cmd printed more than one line: $msg"
    [[ $msg == *"$file"* ]] || fail "$name: $cmd message does not name the file: $msg"
    local needle
    for needle in "$@"; do
      [[ $msg == *"$needle"* ]] || fail "$name: $cmd message lacks \"$needle\": $msg"
    done
    [[ ! -e "$out/$name.tif" ]] || fail "$name: output written for a bad stream"
  done
}

# Cut in the middle of channel 2.
cut=$((ch2_offset + ch2_length / 2))
head -c "$cut" "$out/good.swv" > "$out/truncated.swv"
expect_failure truncated "$out/truncated.swv" "byte offset" "channel 2"
set +e
msg=$("$bin" decompress "$out/truncated.swv" -o "$out/t.tif" 2>&1)
set -e
[[ $msg == *"byte offset $cut"* ]] || fail "truncation offset not $cut: $msg"

# One flipped bit inside channel 2.
python3 - "$out/good.swv" "$out/flipped.swv" "$((ch2_offset + ch2_length / 2))" <<'PY'
import sys
d = bytearray(open(sys.argv[1], "rb").read())
d[int(sys.argv[3])] ^= 0x08
open(sys.argv[2], "wb").write(d)
PY
expect_failure flipped "$out/flipped.swv" "CRC" "channel 2" "byte offset $ch2_offset"

# A flipped bit in the header (dims field area) is caught by the header checks / CRC.
python3 - "$out/good.swv" "$out/header.swv" <<'PY'
import sys
d = bytearray(open(sys.argv[1], "rb").read())
d[20] ^= 0x01
open(sys.argv[2], "wb").write(d)
PY
expect_failure header "$out/header.swv" "byte offset"

# Cut inside the header, garbage, and an empty file.
head -c 37 "$out/good.swv" > "$out/short.swv"
expect_failure short "$out/short.swv" "byte offset"
head -c 4096 /dev/urandom > "$out/garbage.swv"
expect_failure garbage "$out/garbage.swv" "byte offset"
: > "$out/empty.swv"
expect_failure empty "$out/empty.swv" "byte offset"

# Trailing bytes after the stream.
cp "$out/good.swv" "$out/trailing.swv"
printf 'xyz' >> "$out/trailing.swv"
expect_failure trailing "$out/trailing.swv" "trailing" "byte offset $size"

# A missing file.
for cmd in decompress info; do
  set +e
  if [[ $cmd == decompress ]]; then msg=$("$bin" decompress "$out/missing.swv" -o "$out/m.tif" 2>&1); else msg=$("$bin" info "$out/missing.swv" 2>&1); fi
  rc=$?
  set -e
  [[ $rc -eq 1 && $msg == *missing.swv* && $msg == *"file not found"* ]] || fail "missing file ($cmd): rc=$rc $msg"
done

# --channels beyond the stream.
set +e
msg=$("$bin" decompress "$out/good.swv" -o "$out/c.tif" --channels 40 2>&1); rc=$?
set -e
[[ $rc -eq 1 && $msg == *--channels* ]] || fail "--channels 40: rc=$rc $msg"
ls "$out" | grep -q 'tmp-' && fail "temporary files left behind"
echo "hostile_stream_test: all checks passed"
