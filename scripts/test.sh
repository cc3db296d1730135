#!/usr/bin/env bash
# One command on a fresh Debian 12 machine: install, build, run every test (core, command line,
# GUI under Xvfb). Ends with ctest's summary. Extra arguments go to CMake's configure step
# (for example -DSPLINEWAVE_BUILD_GUI=OFF, or -DSPLINEWAVE_SANITIZE=ON with a separate build dir
# via SPLINEWAVE_BUILD_DIR=build-asan).
set -euo pipefail
cd "$(dirname "$0")/.."
./scripts/install_deps.sh
dir=${SPLINEWAVE_BUILD_DIR:-build}
jobs=$(nproc 2>/dev/null || echo 2)
cmake -S . -B "$dir" -DCMAKE_BUILD_TYPE=Release "$@"
cmake --build "$dir" -j "$jobs"
cd "$dir"
export QT_QPA_PLATFORM=${QT_QPA_PLATFORM:-xcb}
xvfb-run -a -s "-screen 0 1600x1000x24" ctest --output-on-failure -j "$jobs"
