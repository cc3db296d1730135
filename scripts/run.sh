#!/usr/bin/env bash
# One command on a fresh Debian 12 machine: install what is missing, build, open the studio on
# the sample DEM. Extra arguments are passed to splinewave-studio.
set -euo pipefail
cd "$(dirname "$0")/.."
./scripts/install_deps.sh
./scripts/build.sh
if [[ $# -eq 0 ]]; then set -- sample_data/terrain/jacksboro_fault_dem.tif; fi
exec ./build/bin/splinewave-studio "$@"
