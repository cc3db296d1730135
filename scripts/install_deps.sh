#!/usr/bin/env bash
# Installs the Debian 12 packages Splinewave needs, skipping those already installed.
# Usage: scripts/install_deps.sh [--with-peers]   (--with-peers adds zfp, OpenJPEG, VTK, clang
# for the comparison benchmarks and the fuzzer)
set -euo pipefail

packages=(
  build-essential cmake pkg-config git
  qt6-base-dev libqt6opengl6-dev qt6-charts-dev libgl-dev   # Qt6 Widgets, OpenGLWidgets, Charts
  libeigen3-dev            # linear algebra
  libopenmesh-dev          # triangle meshes, OBJ
  libtet1.5-dev            # TetGen tetrahedralization (AGPL-3.0+)
  libgdal-dev gdal-bin     # GeoTIFF and every other GDAL raster
  libnifti2-dev            # NIfTI-1/2 (niftiio, znz)
  libgdcm-dev              # DICOM series (GDCM: parsing, pixel decoding)
  libgtest-dev libgmock-dev libbenchmark-dev
  libcli11-dev nlohmann-json3-dev zlib1g-dev
  xvfb xauth libgl1-mesa-dri   # GUI tests under Xvfb on Mesa's software renderer
  python3 python3-numpy python3-vtk9   # VTU validation with VTK's own reader
  libcurl4-openssl-dev libssl-dev libmicrohttpd-dev   # remote streams: client (libcurl), SHA-256, `serve`
  nginx-light curl           # network tests: a real nginx on 127.0.0.1, curl for the serve tests
  python3-pydicom teem-apps            # DICOM test series; NRRD read back by teem's unu
)
if [[ "${1:-}" == "--with-peers" ]]; then
  packages+=(zfp libopenjp2-tools gzip bzip2 zstd xz-utils clang libclang-rt-14-dev python3-pywt)
fi

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done
if [[ ${#missing[@]} -eq 0 ]]; then
  echo "install_deps: all ${#packages[@]} packages present"
  exit 0
fi
echo "install_deps: installing ${missing[*]}"
SUDO=""
if [[ $(id -u) -ne 0 ]]; then SUDO="sudo"; fi
$SUDO apt-get update -qq
DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
