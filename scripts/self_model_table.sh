#!/usr/bin/env bash
# Produces the self-model hold-out error table of docs/self-model.md.
#
#   scripts/self_model_table.sh [OUT_DIR]        (default OUT_DIR: self-model-table)
#
# For every robot in $ROBOTS: collects a training set of max($SIZES) random-motion transitions
# (seed 0) and a separate evaluation set of $EVAL_STEPS transitions (seed 1), fits a self-model
# with the default configuration on the first |D| transitions for every |D| in $SIZES
# (--seed 0), evaluates it on the evaluation set, and writes OUT_DIR/table.md. Existing files
# are reused, so an interrupted run resumes. Needs ./build (scripts/build.sh) and python3.
set -euo pipefail
OUT=${1:-self-model-table}
BUILD=${BUILD:-build}
ROBOTS=${ROBOTS:-"hopper walker2d half_cheetah ant quadruped4 quadruped8 quadruped12 humanoid"}
SIZES=${SIZES:-"1000 10000 100000"}
EVAL_STEPS=${EVAL_STEPS:-5000}
mkdir -p "$OUT"
max_size=0
for s in $SIZES; do (( s > max_size )) && max_size=$s; done
for robot in $ROBOTS; do
  train="$OUT/$robot.train.npz"
  eval="$OUT/$robot.eval.npz"
  [[ -f $train ]] || "$BUILD/apps/selfmodel-collect" --robot "$robot" --steps "$max_size" --seed 0 --out "$train" -q
  [[ -f $eval ]] || "$BUILD/apps/selfmodel-collect" --robot "$robot" --steps "$EVAL_STEPS" --seed 1 --out "$eval" -q
  for size in $SIZES; do
    model="$OUT/$robot.$size.model"
    [[ -f $model.metrics.json ]] && continue
    "$BUILD/apps/selfmodel-train-model" --data "$train" --eval-data "$eval" --out "$model" \
      --seed 0 --set model.transitions="$size" -q --force > "$model.log"
  done
done
python3 - "$OUT" "$ROBOTS" "$SIZES" > "$OUT/table.md" <<'PY'
import json, sys
out, robots, sizes = sys.argv[1], sys.argv[2].split(), sys.argv[3].split()
def f(x): return "n/a" if x is None else ("%.3g" % x)
print("| robot | motors | \\|D\\| | fit s: CPU / wall | one-step: model / linear / no-change | H=10: model / linear / no-change | H=100: model / linear / no-change | beats both (1-step, H=10) |")
print("|---|---|---|---|---|---|---|---|")
for r in robots:
    for s in sizes:
        try:
            m = json.load(open("%s/%s.%s.model.metrics.json" % (out, r, s)))
        except FileNotFoundError:
            print("| %s | | %s | not run | | | | |" % (r, s)); continue
        e = m["eval"]; h = e["horizons"]
        i10, i100 = h.index(10), h.index(100)
        def trip(key, i=None):
            g = (lambda p: e[p]["one_step_mse"]) if i is None else (lambda p: e[p]["open_loop_mse"][i])
            return " / ".join(f(g(p)) for p in ("model", "linear", "no_change"))
        ok = all(e["model"]["one_step_mse"] < e[p]["one_step_mse"] and
                 e["model"]["open_loop_mse"][i10] < e[p]["open_loop_mse"][i10] for p in ("linear", "no_change"))
        motors = len([n for n in m["holdout"]["model"]["one_step_mse_per_channel"] if n.startswith("q/")])
        cpu = m["fit"].get("cpu_seconds")
        print("| %s | %d | %s | %s / %.1f | %s | %s | %s | %s |" % (r, motors, s, "n/a" if cpu is None else "%.1f" % cpu, m["fit"]["seconds"],
              trip("one"), trip("h10", i10), trip("h100", i100), "yes" if ok else "**no**"))
PY
cat "$OUT/table.md"
