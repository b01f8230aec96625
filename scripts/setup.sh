#!/usr/bin/env bash
# SPDX-License-Identifier: BSD-3-Clause
# One-command set-up on Debian 12: installs the Debian packages mcdpr needs, then configures and
# builds it in ./build. Idempotent: running it again only rebuilds what changed.
set -euo pipefail
cd "$(dirname "$0")/.."

packages=(
  build-essential cmake pkg-config
  libeigen3-dev coinor-libipopt-dev libsuitesparse-dev libyaml-cpp-dev nlohmann-json3-dev libcli11-dev
  libfmt-dev libspdlog-dev libgtest-dev libgmock-dev libbenchmark-dev libqhull-dev
  libmujoco-dev libgl-dev libopengl-dev
  libplplot-dev plplot-driver-cairo fonts-dejavu-core
  pybind11-dev python3-dev python3-numpy python3-pytest python3-yaml
  libjs-three chromium chromium-driver python3-selenium python3-pil
  clang-format
)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if ((${#missing[@]})); then
  SUDO=""
  if [ "$(id -u)" -ne 0 ]; then SUDO=sudo; fi
  $SUDO apt-get update
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y --no-install-recommends "${missing[@]}"
fi

cmake -S . -B build -DCMAKE_BUILD_TYPE=Release
cmake --build build -j"$(nproc)"
