#!/usr/bin/env bash
# The main job: the DoF-versus-benefit sweep, protocol v2 at CI scale (the embedded
# configs/ci_v2.yaml), one job per core, into runs/sweep-ci-v2; ends with a brief report: the
# protocol, every benefit metric's slope and R² on DoF with their CIs, and the claim line.
# Running it again resumes (finished cells are skipped). Any argument is passed on, e.g.
#   bash scripts/main-job.sh --out runs/my-sweep --jobs 2
set -euo pipefail
cd "$(dirname "$0")/.."
exec ./build/apps/selfmodel-sweep "$@"
