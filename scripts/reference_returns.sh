#!/usr/bin/env bash
# Reference returns R_ref for the sweep's normalised gain: model-free PPO with 1M real steps per
# robot (walk task, 100-step episodes, CleanRL defaults, 1 env), seed 0, then 10 deterministic
# real episodes (selfmodel-eval, seed 0). Prints a `reference:` YAML section; store it in
# configs/reference_returns.yaml. Robots not run stay null (the sweep then reports the normalised
# gain as unavailable). About 1M Bullet steps per robot: minutes each on one core.
#   bash scripts/reference_returns.sh [OUT_DIR] [robot ...] > configs/reference_returns.yaml
set -euo pipefail
cd "$(dirname "$0")/.."
out=${1:-/work/runs/reference}
shift || true
robots=("$@")
[ ${#robots[@]} -gt 0 ] || robots=(hopper walker2d half_cheetah ant quadruped12 humanoid)
steps=${REFERENCE_STEPS:-1000000}
mkdir -p "$out"
declare -A ret
for robot in "${robots[@]}"; do
  run="$out/$robot"
  if [ ! -f "$run/summary.json" ]; then
    nice -n 10 ./build/apps/selfmodel-train-policy --robot "$robot" --task walk \
      --set task.walk.episode_steps=100 --steps "$steps" --seed 0 --quiet --force --out "$run" >&2
  fi
  ret[$robot]=$(nice -n 10 ./build/apps/selfmodel-eval --policy "$run/policy.smpol" --episodes 10 --seed 0 --quiet |
    python3 -c 'import json,sys; print(json.load(sys.stdin)["mean_return"])')
done
echo "# R_ref: model-free PPO at ${steps} real steps (walk, 100-step episodes, seed 0), mean of 10"
echo "# deterministic real episodes. Produced by: bash scripts/reference_returns.sh (null: not run)."
echo "reference:"
for robot in hopper walker2d half_cheetah ant quadruped4 quadruped8 quadruped12 humanoid; do
  echo "  $robot: ${ret[$robot]:-null}"
done
