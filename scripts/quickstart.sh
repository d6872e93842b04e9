#!/usr/bin/env bash
# One command for a newcomer on a fresh Debian 12 machine: installs the dependencies, builds
# selfmodel and runs the main job with the embedded default configuration.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
bash scripts/build.sh
bash scripts/main-job.sh
