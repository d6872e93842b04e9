#!/usr/bin/env bash
# Measures every self-model of a scripts/self_model_variants.sh directory again as PPO meets it:
# one member drawn per step and the states clipped to the data's box, beside the ensemble-mean
# figures (selfmodel-train-model --measure, no fit re-run).
#
#   scripts/measure_models.sh DIR
#
# For each DIR/ROBOT.sSEED.dSIZE.VARIANT.model: --data DIR/ROBOT.sSEED.train.npz, --eval-data
# DIR/ROBOT.sSEED.eval.npz, metrics to MODEL.measured.json (existing files are kept, so the run
# resumes). Extra metric settings: $SETS (default: random-member and clipped rollouts). Needs
# ./build (or BUILD=...). Table: /usr/bin/python3 scripts/member_table.py DIR.
set -euo pipefail
cd "$(dirname "$0")/.."
DIR=${1:?usage: scripts/measure_models.sh DIR}
B=${BUILD:-build}/apps
SETS=${SETS:-"--set metrics.random_member_rollouts=true --set metrics.clipped_rollouts=true"}
JOBS=${JOBS:-1}
NICE=${NICE-"nice -n 5"}
jobs_file=$(mktemp)
for model in "$DIR"/*.model; do
  [[ -f $model ]] || continue
  out=$model.measured.json
  [[ -f $out ]] && continue
  base=$(basename "$model")
  stem=${base%%.d[0-9]*}  # ROBOT.sSEED
  echo "$NICE $B/selfmodel-train-model --measure $model --data $DIR/$stem.train.npz --eval-data $DIR/$stem.eval.npz --out $out $SETS -q > $model.measured.log 2>&1" >> "$jobs_file"
done
xargs -P "$JOBS" -I{} bash -c '{}' < "$jobs_file"
rm -f "$jobs_file"
