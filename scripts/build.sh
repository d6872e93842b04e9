#!/usr/bin/env bash
# Configures and builds selfmodel in ./build (Release). Extra arguments go to CMake's configure
# step, e.g. bash scripts/build.sh -DSELFMODEL_WERROR=ON
set -euo pipefail
cd "$(dirname "$0")/.."
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release "$@"
cmake --build build --parallel "$(nproc)"
