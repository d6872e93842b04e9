#!/usr/bin/env bash
# Installs every build and run dependency of selfmodel from Debian 12 packages.
# Usage: bash scripts/install-deps.sh      (as root, or with sudo available)
set -euo pipefail
SUDO=""
if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi
PACKAGES=(
  build-essential cmake pkg-config git
  libbullet-dev libeigen3-dev liburdfdom-dev liburdfdom-headers-dev
  libyaml-cpp-dev libcli11-dev libspdlog-dev libfmt-dev nlohmann-json3-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  python3-dev python3-numpy python3-pytest pybind11-dev
  libopenmpi-dev openmpi-bin
  libassimp-dev libtinyxml-dev
  doxygen
  libjs-three chromium libpng-dev   # the 3D viewer page (three.js), its browser test and screenshots
)
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update
$SUDO apt-get install -y --no-install-recommends "${PACKAGES[@]}"
