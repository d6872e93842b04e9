#!/usr/bin/env bash
# The main job: the most complete pipeline that exists so far, with default settings.
# Today, for each robot of the paper's DoF axis: |D| = 1000 random-motion transitions
# (selfmodel-collect), then a self-model fitted on them (selfmodel-train-model), with its
# hold-out errors against the "nothing changes" and linear baselines. The DoF-versus-benefit
# sweep (selfmodel-sweep) replaces this once it lands.
set -euo pipefail
cd "$(dirname "$0")/.."
out=runs/quickstart
mkdir -p "$out"
for robot in hopper walker2d half_cheetah ant quadruped12 humanoid; do
  echo "== $robot"
  ./build/apps/selfmodel-collect --robot "$robot" --steps 1000 --seed 0 --force --quiet \
    --out "$out/$robot.npz"
  ./build/apps/selfmodel-train-model --data "$out/$robot.npz" --out "$out/$robot.model" \
    --seed 0 --force --quiet
done
echo "datasets, self-models and their metrics (*.metrics.json) are in $out/"
