#!/usr/bin/env bash
# The main job: the most complete pipeline that exists so far, with default settings.
# Today: random-motion data collection on every shipped robot (the first stage of the paper's
# pipeline). The DoF-versus-benefit sweep replaces this once it lands.
set -euo pipefail
cd "$(dirname "$0")/.."
out=runs/quickstart
mkdir -p "$out"
for robot in hopper walker2d half_cheetah ant quadruped12 humanoid; do
  ./build/apps/selfmodel-collect --robot "$robot" --steps 1000 --seed 0 --force --out "$out/$robot.npz"
done
echo "datasets in $out/ (read them with numpy.load; see docs/data-format.md)"
