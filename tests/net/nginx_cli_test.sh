#!/usr/bin/env bash
# SPDX-License-Identifier: AGPL-3.0-or-later
# Every command that reads a stream takes an http:// URL (served by the nginx fixture) and gives
# exactly what it gives for the local file: info, decompress (whole and --channels), mesh, iso,
# region; a missing URL is a clear error naming it.
# Usage: bash nginx_cli_test.sh SPLINEWAVE_BINARY NGINX_WORK_DIR
set -euo pipefail
bin=$1 work=$2
out=$work/cli
rm -rf "$out"
mkdir -p "$out"
fail() { echo "FAIL: $*" >&2; exit 1; }
port=$(cat "$work/server/port")
url=http://127.0.0.1:$port
dem=$work/data/dem.swv

"$bin" info "$url/dem.swv" --json > "$out/info_url.json"
"$bin" info "$dem" --json > "$out/info_local.json"
python3 - "$out/info_url.json" "$out/info_local.json" <<'PY'
import json, sys
a, b = (json.load(open(p)) for p in sys.argv[1:])
for j in (a, b):
    j.pop("file")
assert a == b, "info over HTTP differs from the local file"
assert a["valid"]
PY

for k in "" "--channels 2"; do
  "$bin" decompress "$url/dem.swv" -o "$out/url.tif" $k >/dev/null
  "$bin" decompress "$dem" -o "$out/local.tif" $k >/dev/null
  cmp "$out/url.tif" "$out/local.tif" || fail "decompress $k over HTTP differs"
done
"$bin" decompress "$url/norange/synth.swv" -o "$out/url.raw" --channels 7 >/dev/null
"$bin" decompress "$work/data/synth.swv" -o "$out/local.raw" --channels 7 >/dev/null
cmp "$out/url.raw" "$out/local.raw" || fail "decompress over a host that ignores Range differs"

"$bin" mesh "$url/dem.swv" -o "$out/url.obj" --channels 3 >/dev/null
"$bin" mesh "$dem" -o "$out/local.obj" --channels 3 >/dev/null
cmp "$out/url.obj" "$out/local.obj" || fail "mesh over HTTP differs"
"$bin" iso "$url/dem.swv" -o "$out/url_iso.obj" --tau 600 >/dev/null
"$bin" iso "$dem" -o "$out/local_iso.obj" --tau 600 >/dev/null
cmp "$out/url_iso.obj" "$out/local_iso.obj" || fail "iso over HTTP differs"
"$bin" region "$url/dem.swv" -o "$out/url_region.obj" --tau 600 >/dev/null
"$bin" region "$dem" -o "$out/local_region.obj" --tau 600 >/dev/null
cmp "$out/url_region.obj" "$out/local_region.obj" || fail "region over HTTP differs"

if "$bin" decompress "$url/missing.swv" -o "$out/x.tif" 2> "$out/err.txt"; then fail "a missing URL succeeded"; fi
grep -q "$url/missing.swv: HTTP 404" "$out/err.txt" || fail "unclear error: $(cat "$out/err.txt")"
echo "nginx_cli_test: ok"
