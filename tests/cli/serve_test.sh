#!/usr/bin/env bash
# SPDX-License-Identifier: AGPL-3.0-or-later
# `splinewave serve` over real sockets on 127.0.0.1 (curl): catalogue, single and suffix ranges,
# 416 with `bytes */N`, malformed Range (ignored: 200), If-Range, CORS, traversal attempts
# (.., %2e%2e, absolute, a symlink out), ROI 303 → immutable stream that decodes, 400 with a
# message, 429 when the job queue is full, oversized request headers, a stalled client cut off
# after the idle timeout; then a URL decode.
# Usage: bash serve_test.sh SPLINEWAVE_BINARY SAMPLE_DATA_DIR OUTPUT_DIR
set -euo pipefail
bin=$1 data=$2
out=$3/cli_serve
rm -rf "$out"
mkdir -p "$out/dir" "$out/cache"
fail() { echo "FAIL: $*" >&2; exit 1; }
cp "$data/terrain/jacksboro_fault_dem.tif" "$out/dir/dem.tif"
"$bin" compress "$out/dir/dem.tif" -o "$out/dir/dem.swv" --bpp 2 >/dev/null
echo secret > "$out/secret.swv"
ln -s "$out/secret.swv" "$out/dir/link.swv"
size=$(stat -c %s "$out/dir/dem.swv")

"$bin" serve "$out/dir" --port 0 --max-jobs 1 --cache-dir "$out/cache" --timeout 2 --exit-after 240 > "$out/serve.log" 2>&1 &
pid=$!
trap 'kill $pid 2>/dev/null || true; wait $pid 2>/dev/null || true' EXIT
for _ in $(seq 1 100); do grep -q "http://" "$out/serve.log" 2>/dev/null && break; sleep 0.1; done
port=$(sed -n 's|.*http://127.0.0.1:\([0-9]*\)/.*|\1|p' "$out/serve.log")
[[ -n "$port" ]] || fail "serve did not start: $(cat "$out/serve.log")"
url=http://127.0.0.1:$port
status() { curl -s -o /dev/null -w '%{http_code}' --max-time 60 "$@"; }
header() { curl -s -D - -o /dev/null --max-time 60 "${@:2}" | tr -d '\r' | sed -n "s/^$1: //Ip"; }

curl -s --max-time 10 "$url/" | python3 -c 'import json,sys; j=json.load(sys.stdin); assert [s["name"] for s in j["streams"]] == ["dem.swv"], j'
[[ $(status -r 0-99 "$url/dem.swv") == 206 ]] || fail "range"
[[ $(header Content-Range -r 0-99 "$url/dem.swv") == "bytes 0-99/$size" ]] || fail "Content-Range"
curl -s -r -100 "$url/dem.swv" | cmp - <(tail -c 100 "$out/dir/dem.swv") || fail "suffix range bytes"
curl -s -r 1000-1999 "$url/dem.swv" | cmp - <(tail -c +1001 "$out/dir/dem.swv" | head -c 1000) || fail "range bytes"
[[ $(status -r "$size-" "$url/dem.swv") == 416 ]] || fail "416"
[[ $(header Content-Range -r "$size-" "$url/dem.swv") == "bytes */$size" ]] || fail "416 Content-Range"
[[ $(status -H "Range: bytes=9-1" "$url/dem.swv") == 200 ]] || fail "malformed Range is ignored"
[[ $(status -H "Range: bytes=0-1,5-9" "$url/dem.swv") == 200 ]] || fail "multi-range gets the whole file"
etag=$(header ETag "$url/dem.swv")
[[ $etag == \"sha256:* ]] || fail "strong ETag: $etag"
[[ $(status -r 0-9 -H "If-Range: $etag" "$url/dem.swv") == 206 ]] || fail "If-Range match"
[[ $(status -r 0-9 -H 'If-Range: "other"' "$url/dem.swv") == 200 ]] || fail "If-Range mismatch"
[[ $(header Access-Control-Allow-Origin "$url/dem.swv") == "*" ]] || fail "CORS origin"
header Access-Control-Expose-Headers "$url/dem.swv" | grep -q "Content-Range" || fail "CORS expose"
header Access-Control-Allow-Headers -X OPTIONS "$url/dem.swv" | grep -q "If-Range" || fail "CORS preflight"
[[ -z $(header Content-Encoding -H "Accept-Encoding: gzip" "$url/dem.swv") ]] || fail "Content-Encoding"

for p in "/../secret.swv" "/%2e%2e/secret.swv" "/..%2fsecret.swv" "/%2F..%2F..%2Fetc%2Fpasswd" "//etc/passwd" "/link.swv" "/dem.tif"; do
  s=$(status --path-as-is "$url$p")
  [[ $s == 403 || $s == 404 ]] || fail "traversal $p answered $s"
done
s=$(status -H "X-Big: $(head -c 40000 /dev/zero | tr '\0' a)" "$url/dem.swv")
[[ $s == 431 || $s == 413 || $s == 400 || $s == 414 ]] || fail "oversized header answered $s"

# A slow client (half a request line, then nothing) is disconnected after the idle timeout.
python3 - "$port" <<'PY' || fail "a stalled client was not disconnected"
import socket, sys, time
s = socket.create_connection(("127.0.0.1", int(sys.argv[1])), timeout=10)
s.sendall(b"GET /dem.swv HTTP/1.1\r\nHost: x\r\n")
t0 = time.time()
data = s.recv(4096)  # b"" once the server closes; a timeout here raises and fails the test
assert data == b"" or data.startswith(b"HTTP/1.1 408"), data[:40]
assert time.time() - t0 < 8, time.time() - t0
PY

roi="$url/roi/dem.swv?cx=200&cy=170&rx=40&ry=25&angle=30&falloff=4"
[[ $(status "$roi") == 303 ]] || fail "ROI 303"
loc=$(header Location "$roi")
[[ $loc == /roi-streams/dem.roi-*.swv ]] || fail "ROI Location $loc"
header Cache-Control "$url$loc" | grep -q immutable || fail "immutable"
"$bin" decompress "$roi" -o "$out/roi.tif" >/dev/null || fail "ROI stream does not decode"
[[ $(status "$url/roi/dem.swv?cx=200&cy=170&rx=-4&ry=25") == 400 ]] || fail "ROI 400"
curl -s "$url/roi/dem.swv?cx=200&cy=170&rx=4&ry=25&zoom=3" | grep -q 'unknown parameter "zoom"' || fail "ROI 400 message"
# A full queue: one long job (PSNR search) holds the only slot; another region meanwhile is 429.
curl -s -o /dev/null --max-time 120 "$url/roi/dem.tif?cx=100&cy=100&rx=50&ry=50&psnr=60" &
long=$!
busy=0
for _ in $(seq 1 100); do
  s=$(status "$url/roi/dem.tif?cx=101&cy=100&rx=50&ry=50&psnr=60")
  if [[ $s == 429 ]]; then busy=1; break; fi
  sleep 0.02
done
wait $long
[[ $busy == 1 ]] || fail "no 429 while the queue was full"
"$bin" decompress "$url/dem.swv" -o "$out/url.tif" >/dev/null
"$bin" decompress "$out/dir/dem.swv" -o "$out/local.tif" >/dev/null
cmp "$out/url.tif" "$out/local.tif" || fail "URL decode differs"
echo "serve_test: ok"
