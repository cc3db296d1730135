#!/usr/bin/env bash
# Builds the .swv decoder fuzzer with clang (libFuzzer + ASan + UBSan) and runs it, then the two
# HTTP fuzzers (server request parsing, client response handling) for SPLINEWAVE_NET_FUZZ_SECONDS
# each (default 20).
# Usage: scripts/fuzz.sh [SECONDS]   (default 60; the README reports a long run)
# Prints libFuzzer's final stats; exits non-zero on a crash (the reproducer is left in build-fuzz/).
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=${1:-60}
./scripts/install_deps.sh --with-peers >/dev/null
CC=clang CXX=clang++ cmake -S . -B build-fuzz -DCMAKE_BUILD_TYPE=RelWithDebInfo -DSPLINEWAVE_BUILD_GUI=OFF \
  -DSPLINEWAVE_BUILD_TESTS=OFF -DSPLINEWAVE_BUILD_BENCHMARKS=OFF -DSPLINEWAVE_BUILD_FUZZERS=ON >/dev/null
cmake --build build-fuzz -j "$(nproc)" --target stream_decoder_fuzz make_seeds http_request_fuzz http_response_fuzz >/dev/null
corpus=build-fuzz/corpus
mkdir -p "$corpus"
ASAN_OPTIONS=detect_leaks=0 ./build-fuzz/bin/make_seeds "$corpus"
cd build-fuzz
ASAN_OPTIONS=detect_leaks=1 ./bin/stream_decoder_fuzz -max_total_time="$seconds" -rss_limit_mb=4096 \
  -print_final_stats=1 corpus 2>&1 | tail -n 25
net_seconds=${SPLINEWAVE_NET_FUZZ_SECONDS:-20}
mkdir -p corpus-http-request corpus-http-response
printf '/a.swv\nbytes=0-99\ncx=1&cy=2&rx=3&ry=4&angle=30\n' > corpus-http-request/seed1
printf '/%%2e%%2e/a.swv\nbytes=-5\ncx=1&cy=2&cz=3&rx=1&ry=1&rz=1&psnr=40\n' > corpus-http-request/seed2
printf '\x00\x00\xff\x00\x00\x10\x03\x00HTTP/1.1 206 Partial Content\r\nContent-Range: bytes 0-255/4096\r\nETag: "v"\r\n' > corpus-http-response/seed1
printf '\x10\x00\x20\x00\x00\x10\x00\x00HTTP/1.1 200 OK\r\nContent-Length: 4096\r\nLast-Modified: x\r\n' > corpus-http-response/seed2
for f in http_request_fuzz http_response_fuzz; do
  echo "== $f for ${net_seconds} s"
  ASAN_OPTIONS=detect_leaks=1 ./bin/$f -max_total_time="$net_seconds" -rss_limit_mb=2048 -max_len=4096 \
    -print_final_stats=1 "corpus-$(echo ${f%_fuzz} | tr _ -)" 2>&1 | tail -n 4
done
