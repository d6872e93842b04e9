#!/usr/bin/env bash
# Self-model variants side by side: held-out open-loop errors against the linear model.
#
#   scripts/self_model_variants.sh OUT_DIR
#
# For every robot in $ROBOTS and seed in $SEEDS: a training collection of max($SIZES)
# random-motion transitions (--seed S) and a separate evaluation collection of $EVAL_STEPS
# (--seed S+50); for every |D| in $SIZES and variant in $VARIANTS (NAME=FLAGS, FLAGS a
# comma-separated list of --set assignments, empty for the default fit) a fit with --seed S on
# the first |D| transitions, evaluated on the evaluation collection. Writes OUT_DIR/table.md:
# per robot, |D| and variant the mean over seeds of the open-loop error (state-variance units)
# at H = 1, 10, 25, 100 with the linear model's beside it, h* and the fit's CPU seconds.
# Resumable (existing metrics files are reused). Development seeds are 100 and up; the reported
# test seeds are 0-9. Needs ./build (or BUILD=...) and /usr/bin/python3.
set -euo pipefail
cd "$(dirname "$0")/.."
OUT=${1:?usage: scripts/self_model_variants.sh OUT_DIR}
B=${BUILD:-build}/apps
ROBOTS=${ROBOTS:-"hopper walker2d half_cheetah ant quadruped12"}
SEEDS=${SEEDS:-"100 101"}
SIZES=${SIZES:-"10000"}
EVAL_STEPS=${EVAL_STEPS:-5000}
VARIANTS=${VARIANTS:-"onestep= multistep=model.rollout_loss.horizon=10,model.rollout_loss.decay=0.9,model.selection_horizon=25,model.grad_clip=10"}
JOBS=${JOBS:-1}
NICE=${NICE-"nice -n 5"}
mkdir -p "$OUT"
max=0
for s in $SIZES; do (( s > max )) && max=$s; done
jobs_file=$(mktemp)
for robot in $ROBOTS; do
  for seed in $SEEDS; do
    train=$OUT/$robot.s$seed.train.npz
    eval=$OUT/$robot.s$seed.eval.npz
    [[ -f $train ]] || $NICE "$B/selfmodel-collect" --robot "$robot" --steps "$max" --seed "$seed" --out "$train" -q
    [[ -f $eval ]] || $NICE "$B/selfmodel-collect" --robot "$robot" --steps "$EVAL_STEPS" --seed $((seed + 50)) --out "$eval" -q
    for size in $SIZES; do
      for v in $VARIANTS; do
        name=${v%%=*} flags=${v#*=}
        model=$OUT/$robot.s$seed.d$size.$name.model
        [[ -f $model.metrics.json ]] && continue
        sets="--set model.transitions=$size"
        IFS=, read -ra kv <<< "$flags"
        for a in "${kv[@]}"; do [[ -n $a ]] && sets+=" --set $a"; done
        echo "$NICE $B/selfmodel-train-model --data $train --eval-data $eval --out $model --seed $seed $sets -q --force > $model.log 2>&1" >> "$jobs_file"
      done
    done
  done
done
xargs -P "$JOBS" -I{} bash -c '{}' < "$jobs_file"
rm -f "$jobs_file"
/usr/bin/python3 - "$OUT" "$ROBOTS" "$SEEDS" "$SIZES" "$VARIANTS" > "$OUT/table.md" <<'PY'
import json, sys, statistics as st
out, robots, seeds, sizes, variants = sys.argv[1], sys.argv[2].split(), sys.argv[3].split(), sys.argv[4].split(), [v.split("=", 1)[0] for v in sys.argv[5].split()]
def f(x): return "n/a" if x is None else ("%.3g" % x)
print("Mean over seeds %s; open-loop error after H steps in state-variance units (model / linear); h*: trusted horizon (eval data)." % " ".join(seeds))
print()
print("| robot | \\|D\\| | variant | H=1 | H=10 | H=25 | H=100 | h* | fit CPU s |")
print("|---|---|---|---|---|---|---|---|---|")
for r in robots:
    for s in sizes:
        for v in variants:
            ms = []
            for seed in seeds:
                try: ms.append(json.load(open("%s/%s.s%s.d%s.%s.model.metrics.json" % (out, r, seed, s, v))))
                except FileNotFoundError: pass
            if not ms:
                print("| %s | %s | %s | not run | | | | | |" % (r, s, v)); continue
            cells = []
            for H in (1, 10, 25, 100):
                i = ms[0]["eval"]["horizons"].index(H)
                mo = st.mean(m["eval"]["model"]["open_loop_mse"][i] for m in ms)
                li = st.mean(m["eval"]["linear"]["open_loop_mse"][i] for m in ms)
                cells.append(("**%s**" if mo < li else "%s") % f(mo) + " / " + f(li))
            hs = st.mean(m["eval"]["trusted_horizon"]["h_star"] for m in ms)
            cpu = st.mean(m["fit"]["cpu_seconds"] for m in ms)
            print("| %s | %s | %s | %s | %.1f | %.0f |" % (r, s, v, " | ".join(cells), hs, cpu))
PY
cat "$OUT/table.md"
