#!/usr/bin/env bash
# Installs the Debian packages rheomap needs (only those missing) and builds it in build/.
# Sourced by scripts/demo and scripts/test.
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."

PACKAGES=(build-essential cmake pkg-config libhdf5-dev hdf5-tools libeigen3-dev libtoml11-dev nlohmann-json3-dev
          libcli11-dev libgtest-dev libbenchmark-dev libopenmpi-dev openmpi-bin
          libvtk9-dev libegl-dev libegl-mesa0 libgl1-mesa-dri libosmesa6-dev ffmpeg fonts-dejavu-core chromium)
source scripts/packages.sh
install_missing "${PACKAGES[@]}"

cmake -S . -B build -DCMAKE_BUILD_TYPE=Release > /dev/null
cmake --build build -j"$(nproc)"
