#!/usr/bin/env bash
# The main job: the DoF-versus-benefit sweep at CI scale (the embedded configs/ci.yaml), one job
# per core, into runs/sweep-ci; prints the R² of the benefit on DoF against the paper's 0.90.
# Running it again resumes (finished cells are skipped). Any argument is passed on, e.g.
#   bash scripts/main-job.sh --out runs/my-sweep --jobs 2
set -euo pipefail
cd "$(dirname "$0")/.."
exec ./build/apps/selfmodel-sweep "$@"
