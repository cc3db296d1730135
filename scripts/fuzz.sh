#!/usr/bin/env bash
# Builds the .swv decoder fuzzer with clang (libFuzzer + ASan + UBSan) and runs it.
# Usage: scripts/fuzz.sh [SECONDS]   (default 60; the README reports a long run)
# Prints libFuzzer's final stats; exits non-zero on a crash (the reproducer is left in build-fuzz/).
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=${1:-60}
./scripts/install_deps.sh --with-peers >/dev/null
CC=clang CXX=clang++ cmake -S . -B build-fuzz -DCMAKE_BUILD_TYPE=RelWithDebInfo -DSPLINEWAVE_BUILD_GUI=OFF \
  -DSPLINEWAVE_BUILD_TESTS=OFF -DSPLINEWAVE_BUILD_BENCHMARKS=OFF -DSPLINEWAVE_BUILD_FUZZERS=ON >/dev/null
cmake --build build-fuzz -j "$(nproc)" --target stream_decoder_fuzz make_seeds >/dev/null
corpus=build-fuzz/corpus
mkdir -p "$corpus"
ASAN_OPTIONS=detect_leaks=0 ./build-fuzz/bin/make_seeds "$corpus"
cd build-fuzz
ASAN_OPTIONS=detect_leaks=1 ./bin/stream_decoder_fuzz -max_total_time="$seconds" -rss_limit_mb=4096 \
  -print_final_stats=1 corpus 2>&1 | tail -n 25
