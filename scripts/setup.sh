#!/usr/bin/env bash
# Installs the Debian packages rheomap needs (only those missing) and builds it in build/.
# Sourced by scripts/demo and scripts/test.
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."

PACKAGES=(build-essential cmake pkg-config libhdf5-dev hdf5-tools libeigen3-dev libtoml11-dev nlohmann-json3-dev
          libcli11-dev libgtest-dev libbenchmark-dev libopenmpi-dev openmpi-bin
          libvtk9-dev libegl-dev libegl-mesa0 libgl1-mesa-dri libosmesa6-dev ffmpeg fonts-dejavu-core chromium)
missing=()
for p in "${PACKAGES[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if ((${#missing[@]})); then
  echo "installing: ${missing[*]}"
  export DEBIAN_FRONTEND=noninteractive
  apt-get update -qq
  apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi

cmake -S . -B build -DCMAKE_BUILD_TYPE=Release > /dev/null
cmake --build build -j"$(nproc)"
