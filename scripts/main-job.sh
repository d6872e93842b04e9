#!/usr/bin/env bash
# The main job: the most complete pipeline that exists so far, with default settings.
set -euo pipefail
cd "$(dirname "$0")/.."
echo "(no pipeline app yet)"
