#!/usr/bin/env bash
# PPO locomotion check for docs/ppo.md (not CI). Trains PPO with CleanRL's defaults on the real
# Bullet robots and evaluates each policy deterministically (10 episodes). Results go to
# $OUT/<task>/<robot>/seed<S>/{train,eval}; each train dir holds ppo.csv and summary.json.
#
#   scripts/ppo_locomotion.sh pybullet   # HalfCheetah and Ant, pybullet task, 2M steps, seeds 1 2 3
#   scripts/ppo_locomotion.sh walk       # every robot, walk task (100-step episodes), 200k steps, seed 1
#
# Environment overrides: OUT (default runs/ppo_locomotion), BUILD (default build), STEPS, SEEDS,
# ROBOTS. Runs one training at a time (nice'd); finished runs (summary.json present) are skipped,
# so the script can be restarted.
set -euo pipefail
cd "$(dirname "$0")/.."
BUILD=${BUILD:-build}
OUT=${OUT:-runs/ppo_locomotion}
MODE=${1:-pybullet}
case "$MODE" in
  pybullet) ROBOTS=${ROBOTS:-"half_cheetah ant"}; STEPS=${STEPS:-2000000}; SEEDS=${SEEDS:-"1 2 3"} ;;
  walk) ROBOTS=${ROBOTS:-"hopper walker2d half_cheetah ant quadruped4 quadruped8 quadruped12 humanoid"}
        STEPS=${STEPS:-200000}; SEEDS=${SEEDS:-"1"} ;;
  *) echo "usage: $0 pybullet|walk" >&2; exit 2 ;;
esac
for seed in $SEEDS; do
  for robot in $ROBOTS; do
    dir="$OUT/$MODE/$robot/seed$seed"
    if [ -f "$dir/train/summary.json" ] && [ -f "$dir/eval/summary.json" ]; then continue; fi
    echo "== $MODE $robot seed $seed ($STEPS steps) $(date -u +%FT%TZ)"
    nice "$BUILD/apps/selfmodel-train-policy" --env real --robot "$robot" --task "$MODE" \
      --steps "$STEPS" --seed "$seed" --out "$dir/train" --force --progress-interval 60
    nice "$BUILD/apps/selfmodel-eval" --robot "$robot" --task "$MODE" \
      --policy "$dir/train/policy.smpol" --episodes 10 --seed 1000 --out "$dir/eval" --force -q \
      > /dev/null
    python3 -c "import json,sys; d=json.load(open(sys.argv[1])); print('   eval mean return', d['mean_return'], 'ci95', d['ci95'])" "$dir/eval/summary.json" || true
  done
done
