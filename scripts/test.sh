#!/usr/bin/env bash
# One command on a fresh Debian 12 machine: install, build, run every test (core, command line,
# GUI under Xvfb). Ends with ctest's summary. Extra arguments go to CMake's configure step
# (for example -DSPLINEWAVE_BUILD_GUI=OFF, or -DSPLINEWAVE_SANITIZE=ON with a separate build dir
# via SPLINEWAVE_BUILD_DIR=build-asan). In CI (CI=true) or with SPLINEWAVE_FUZZ_SECONDS=N it
# first runs the stream-decoder fuzzer for 60 s (or N s) with clang, ASan and UBSan, then the two
# HTTP fuzzers for SPLINEWAVE_NET_FUZZ_SECONDS (default 20) each.
set -euo pipefail
cd "$(dirname "$0")/.."
./scripts/install_deps.sh
dir=${SPLINEWAVE_BUILD_DIR:-build}
jobs=$(nproc 2>/dev/null || echo 2)
cmake -S . -B "$dir" -DCMAKE_BUILD_TYPE=Release "$@"
cmake --build "$dir" -j "$jobs"
fuzz_seconds=${SPLINEWAVE_FUZZ_SECONDS:-}
if [[ -z "$fuzz_seconds" && "${CI:-}" == "true" ]]; then fuzz_seconds=60; fi
if [[ -n "$fuzz_seconds" && "$fuzz_seconds" != "0" ]]; then
  echo "== fuzzing the stream decoder for ${fuzz_seconds} s"
  ./scripts/fuzz.sh "$fuzz_seconds"
fi
cd "$dir"
export QT_QPA_PLATFORM=${QT_QPA_PLATFORM:-xcb}
xvfb-run -a -s "-screen 0 1600x1000x24" ctest --output-on-failure -j "$jobs"
