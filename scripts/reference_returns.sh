#!/usr/bin/env bash
# Reference returns R_ref for the normalised score (R - R_rand) / (R_ref - R_rand): model-free PPO
# with 1M real steps per robot and seed (walk task, 100-step episodes, CleanRL defaults, 1 env),
# then 10 deterministic real episodes (selfmodel-eval, same seed). R_ref is the mean over the seeds
# in $REF_SEEDS (default 0 1 2); the per-seed returns and the 95 % t-interval are written as
# comments. Prints the YAML file; store it in configs/reference_returns.yaml. Robots not run
# stay null (the sweep then reports the normalised gain as unavailable). Resumable: a finished
# run (summary.json) is reused. About 1M Bullet steps per robot and seed: a minute or two each.
#   bash scripts/reference_returns.sh [OUT_DIR] [robot ...] > configs/reference_returns.yaml
# Env: REF_SEEDS, REFERENCE_STEPS (default 1000000), BUILD (default build; apps in $BUILD/apps),
# NICE (default "nice -n 10").
set -euo pipefail
cd "$(dirname "$0")/.."
out=${1:-/work/runs/reference}
shift || true
robots=("$@")
[ ${#robots[@]} -gt 0 ] || robots=(hopper walker2d half_cheetah ant quadruped12 humanoid)
steps=${REFERENCE_STEPS:-1000000}
seeds=${REF_SEEDS:-"0 1 2"}
B=${BUILD:-build}/apps
NICE=${NICE-"nice -n 10"}  # NICE= (empty): the caller's priority
mkdir -p "$out"
declare -A vals
for robot in "${robots[@]}"; do
  for seed in $seeds; do
    run="$out/$robot.s$seed"
    if [ ! -f "$run/summary.json" ]; then
      $NICE "$B/selfmodel-train-policy" --robot "$robot" --task walk \
        --set task.walk.episode_steps=100 --steps "$steps" --seed "$seed" --quiet --force --out "$run" >&2
    fi
    r=$($NICE "$B/selfmodel-eval" --policy "$run/policy.smpol" --episodes 10 --seed "$seed" --quiet |
      python3 -c 'import json,sys; print(repr(json.load(sys.stdin)["mean_return"]))')
    vals[$robot]="${vals[$robot]:-} $r"
  done
done
stats() {  # mean, 95 % t half-width, values
  python3 - "$@" <<'PY'
import math, sys
x = [float(v) for v in sys.argv[1:]]
n = len(x); m = sum(x) / n
t = {1: 12.706, 2: 4.303, 3: 3.182, 4: 2.776, 5: 2.571}.get(n - 1, 2.571)
h = t * math.sqrt(sum((v - m) ** 2 for v in x) / (n - 1)) / math.sqrt(n) if n > 1 else float("nan")
print(repr(m), f"{h:.3f}", " ".join(f"{v:.3f}" for v in x))
PY
}
echo "# R_ref per robot: model-free PPO at ${steps} real steps (walk, 100-step episodes, CleanRL"
echo "# defaults, 1 env), mean of 10 deterministic real episodes per seed, mean over seeds ${seeds}."
echo "# Produced by: bash scripts/reference_returns.sh (null: not run). Per robot: 95 % t-interval"
echo "# half-width over the seeds, and each seed's return, in metres per 100-step episode:"
for robot in hopper walker2d half_cheetah ant quadruped4 quadruped8 quadruped12 humanoid; do
  if [ -n "${vals[$robot]:-}" ]; then
    # shellcheck disable=SC2086
    read -r m h each <<< "$(stats ${vals[$robot]})"
    echo "#   $robot: ± $h; seeds: $each"
  fi
done
echo "reference:"
for robot in hopper walker2d half_cheetah ant quadruped4 quadruped8 quadruped12 humanoid; do
  if [ -n "${vals[$robot]:-}" ]; then
    # shellcheck disable=SC2086
    read -r m h each <<< "$(stats ${vals[$robot]})"
    echo "  $robot: $m"
  else
    echo "  $robot: null"
  fi
done
