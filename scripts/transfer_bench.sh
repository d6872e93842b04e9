#!/usr/bin/env bash
# The transfer benchmark of docs/dyna.md ("Transfer"): does a policy trained inside the
# self-model work on the real robot? For every robot in $ROBOTS, seed in $SEEDS and |D| in
# $SIZES it runs the arms in $ARMS (walk task, mean-action evaluation, 10 real episodes):
#   plain     the paper's Dyna: PPO in the self-model, full 100-step imagined episodes
#   penalty   + MOPO-style penalty lambda * u, u = max pairwise disagreement ($PENALTY)
#   penNNN    the same with lambda = 0.NNN (pen003: 0.003, pen01: 0.01, pen03: 0.03)
#   halt      + MOReL HALT above $HALT x the data's largest disagreement, reward $HALT_REWARD
#   iter      iterative: $ROUNDS rounds of real policy episodes under the same |D|
#   iterpenNNN  iterative and the penalty 0.NNN (max pairwise)
#   gauss     plain Dyna in a probabilistic model (gaussian members, K = 7, E = 5 elites)
#   gausspenNNN the same with the penalty 0.NNN on u = max_k ||sigma_k|| (MOPO's u)
#   chosen    configs/transfer.yaml as it is (the configuration chosen on development seeds)
#   modelfree PPO on the same |D| real transitions (--budget |D|)
#   random    uniform random actions
# and writes $OUT/summary.md: real return, normalised score (R - R_rand) / (R_ref - R_rand)
# (R_ref from configs/reference_returns.yaml), imagined/real ratio, paired differences with 95 %
# t-intervals over seeds.
#
#   scripts/transfer_bench.sh run       # every missing run (resumable; outputs are reused)
#   scripts/transfer_bench.sh summary   # $OUT/summary.md and summary.json
#
# Development (choosing settings): SEEDS="100 101 102 103 104" ROBOTS="hopper half_cheetah".
# Test (reported figures): SEEDS="0 1 2 3 4", once, with the settings fixed in
# configs/transfer.yaml. Needs ./build and python3.
set -euo pipefail
cd "$(dirname "$0")/.."
OUT=${OUT:-/work/runs/transfer}
B=${BUILD:-build}/apps
SEEDS=${SEEDS:-"100"}
ROBOTS=${ROBOTS:-"hopper"}
SIZES=${SIZES:-"10000"}
ARMS=${ARMS:-"plain penalty chosen modelfree random"}
STEPS=${STEPS:-300032}
EVAL_EVERY=${EVAL_EVERY:-10}
PENALTY=${PENALTY:-0.01}
HALT=${HALT:-0.5}
HALT_REWARD=${HALT_REWARD:--1}
ROUNDS=${ROUNDS:-2}
NICE=${NICE:-"nice -n 5"}
mkdir -p "$OUT"

arm_flags() {
  case $1 in
    plain) echo "";;
    penalty) echo "--set dyna.model_env.uncertainty_penalty=$PENALTY";;
    halt) echo "--set dyna.model_env.halt_threshold=$HALT --set dyna.model_env.halt_reward=$HALT_REWARD";;
    pen[0-9]*) echo "--set dyna.model_env.uncertainty_penalty=0.${1#pen}";;
    iter) echo "--set dyna.iterative.rounds=$ROUNDS";;
    iterpen[0-9]*) echo "--set dyna.iterative.rounds=$ROUNDS --set dyna.model_env.uncertainty_penalty=0.${1#iterpen}";;
    gauss) echo "";;
    gausspen[0-9]*) echo "--set dyna.model_env.uncertainty_penalty=0.${1#gausspen} --set dyna.model_env.uncertainty=max_sigma";;
    chosen) echo "--config configs/transfer.yaml";;
    *) echo "unknown arm $1" >&2; exit 2;;
  esac
}

run_all() {
  for robot in $ROBOTS; do
    for seed in $SEEDS; do
      local max=0
      for s in $SIZES; do (( s > max )) && max=$s; done
      local data=$OUT/$robot.s$seed.npz
      [[ -f $data ]] || $NICE "$B/selfmodel-collect" --robot "$robot" --steps "$max" --seed "$seed" -q --out "$data"
      for size in $SIZES; do
        local tag=$robot.s$seed.d$size model=$OUT/$robot.s$seed.d$size.smself
        for arm in $ARMS; do
          local dir=$OUT/$tag.$arm
          [[ -f $dir/summary.json || -f $dir.json ]] && continue
          case $arm in
            random)
              $NICE "$B/selfmodel-eval" --baseline random --robot "$robot" --task walk --episodes 10 \
                --seed "$seed" -q > "$dir.json.tmp" && mv "$dir.json.tmp" "$dir.json";;
            modelfree)
              $NICE "$B/selfmodel-train-policy" --env real --robot "$robot" --task walk --budget "$size" \
                --seed "$seed" -q --force --out "$dir.train" > "$dir.log" 2>&1
              $NICE "$B/selfmodel-eval" --policy "$dir.train/policy.smpol" --episodes 10 --seed "$seed" \
                -q > "$dir.json.tmp" && mv "$dir.json.tmp" "$dir.json";;
            iter|iterpen*)
              # The iterative mode fits its own models, round by round, on the same |D|.
              # shellcheck disable=SC2046
              $NICE "$B/selfmodel-train-policy" --env model --robot "$robot" --task walk --data "$data" \
                --set model.transitions="$size" --steps "$STEPS" --eval-every "$EVAL_EVERY" --seed "$seed" \
                $(arm_flags "$arm") -q --force --out "$dir" > "$dir.log" 2>&1;;
            gauss*)
              local gmodel=$OUT/$tag.gauss.smself
              [[ -f $gmodel ]] || $NICE "$B/selfmodel-train-model" --data "$data" --out "$gmodel" --seed "$seed" \
                --set model.transitions="$size" --set model.member=gaussian --set model.ensemble=7 \
                --set model.elites=5 -q --force > "$OUT/$tag.gaussmodel.log"
              # shellcheck disable=SC2046
              $NICE "$B/selfmodel-train-policy" --env model --robot "$robot" --task walk --model "$gmodel" \
                --data "$data" --steps "$STEPS" --eval-every "$EVAL_EVERY" --seed "$seed" $(arm_flags "$arm") \
                -q --force --out "$dir" > "$dir.log" 2>&1;;
            *)
              [[ -f $model ]] || $NICE "$B/selfmodel-train-model" --data "$data" --out "$model" --seed "$seed" \
                --set model.transitions="$size" -q --force > "$OUT/$tag.model.log"
              # shellcheck disable=SC2046
              $NICE "$B/selfmodel-train-policy" --env model --robot "$robot" --task walk --model "$model" \
                --data "$data" --steps "$STEPS" --eval-every "$EVAL_EVERY" --seed "$seed" $(arm_flags "$arm") \
                -q --force --out "$dir" > "$dir.log" 2>&1;;
          esac
        done
      done
    done
  done
}

case ${1:-run} in
  run) run_all;;
  summary) python3 scripts/transfer_summary.py "$OUT" configs/reference_returns.yaml;;
  *) echo "usage: $0 run|summary" >&2; exit 2;;
esac
