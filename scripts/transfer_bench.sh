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
#   richplain plain Dyna with the richer state (torso height z and foot contacts appended;
#             its own collection, same seed: the paper's values are identical)
#   richchosen  configs/transfer.yaml with the richer state
#   modelfree PPO on the same |D| real transitions (--transitions |D|)
#   random    uniform random actions
# and writes $OUT/summary.md: real return, normalised score (R - R_rand) / (R_ref - R_rand)
# (R_ref from configs/reference_returns.yaml), imagined/real ratio, paired differences with 95 %
# t-intervals over seeds.
#
#   scripts/transfer_bench.sh run       # every missing run (resumable; outputs are reused)
#   scripts/transfer_bench.sh summary   # $OUT/summary.md and summary.json
#   scripts/transfer_bench.sh figures   # Figures 4 and 5 with the chosen configuration
#
# Development (choosing settings): SEEDS="100 101 102 103 104" ROBOTS="hopper half_cheetah".
# Test (reported figures): SEEDS="0 1 2 3 4", once, with the settings fixed in
# configs/transfer.yaml. COLLECT_STEPS=100000 makes every run's dataset the same 100k collection
# whatever $SIZES (so that runs of several |D| can go in separate processes). Needs ./build
# (or BUILD=an install prefix with apps -> bin) and python3.
set -euo pipefail
cd "$(dirname "$0")/.."
OUT=${OUT:-/work/runs/transfer}
B=${BUILD:-build}/apps
SEEDS=${SEEDS:-"100"}
ROBOTS=${ROBOTS:-"hopper"}
SIZES=${SIZES:-"10000"}
ARMS=${ARMS:-"plain penalty chosen modelfree random"}
STEPS=${STEPS:-300032}
EVAL_EVERY=${EVAL_EVERY:-10}  # imagined and real evaluation every K updates (dyna.csv)
PENALTY=${PENALTY:-0.01}
HALT=${HALT:-0.5}
HALT_REWARD=${HALT_REWARD:--1}
ROUNDS=${ROUNDS:-2}
RICH_ENV="--set env.state.torso_height=true --set env.state.foot_contacts=true"
NICE=${NICE-"nice -n 5"}  # NICE= (empty) runs at the caller's priority
mkdir -p "$OUT"
# shellcheck source=scripts/figure_lib.sh
source "$(dirname "$0")/figure_lib.sh"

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
    chosen) echo "--config configs/transfer.yaml --set model.transitions=$2";;
    richplain) echo "$RICH_ENV";;
    richchosen) echo "--config configs/transfer.yaml --set model.transitions=$2 $RICH_ENV";;
    *) echo "unknown arm $1" >&2; exit 2;;
  esac
}

# The arms' helpers; they read robot, seed, size, data, arm and dir of run_all's loop.
# fit_model MODEL LOG [--set ...]: fit MODEL on the first |D| transitions unless it exists.
fit_model() {
  local out=$1 log=$2
  shift 2
  [[ -f $out ]] || $NICE "$B/selfmodel-train-model" --data "$data" --out "$out" --seed "$seed" \
    --set model.transitions="$size" "$@" -q --force > "$log"
}
# train_in_model [--model M]: PPO inside the self-model with the arm's flags, into $dir.
train_in_model() {
  # shellcheck disable=SC2046
  $NICE "$B/selfmodel-train-policy" --env model --robot "$robot" --task walk "$@" --data "$data" \
    --steps "$STEPS" --eval-every "$EVAL_EVERY" --seed "$seed" $(arm_flags "$arm" "$size") \
    -q --force --out "$dir" > "$dir.log" 2>&1
}

run_all() {
  for robot in $ROBOTS; do
    for seed in $SEEDS; do
      local max=${COLLECT_STEPS:-0}  # the dataset: COLLECT_STEPS, or the largest |D|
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
              $NICE "$B/selfmodel-train-policy" --env real --robot "$robot" --task walk --transitions "$size" \
                --seed "$seed" -q --force --out "$dir.train" > "$dir.log" 2>&1
              $NICE "$B/selfmodel-eval" --policy "$dir.train/policy.smpol" --episodes 10 --seed "$seed" \
                -q > "$dir.json.tmp" && mv "$dir.json.tmp" "$dir.json";;
            iter|iterpen*)
              # The iterative mode fits its own models, round by round, on the same |D|.
              train_in_model --set model.transitions="$size";;
            gauss*)
              fit_model "$OUT/$tag.gauss.smself" "$OUT/$tag.gaussmodel.log" --set model.member=gaussian \
                --set model.ensemble=7 --set model.elites=5
              train_in_model --model "$OUT/$tag.gauss.smself";;
            rich*)
              # The richer state needs its own collection (same seed and actions as $data).
              local rdata=$OUT/$robot.s$seed.rich.npz
              # shellcheck disable=SC2046
              [[ -f $rdata ]] || $NICE "$B/selfmodel-collect" --robot "$robot" --steps "$max" --seed "$seed" \
                $(echo "$RICH_ENV" | sed 's/env\.state/collect.state/g') -q --out "$rdata"
              if [[ $arm == richplain ]]; then
                data=$rdata fit_model "$OUT/$tag.rich.smself" "$OUT/$tag.richmodel.log"
                data=$rdata train_in_model --model "$OUT/$tag.rich.smself"
              else
                data=$rdata train_in_model
              fi;;
            chosen)
              # configs/transfer.yaml as a user runs it. With a `model` section or the iterative
              # mode, the run fits its own model on the first |D| transitions (model.smself in
              # the run); otherwise it trains in the default model that the other arms share
              # (the same fit: selfmodel-train-model with the same seed and |D|).
              if grep -qE '^model:|^  iterative:' configs/transfer.yaml; then
                train_in_model
              else
                fit_model "$model" "$OUT/$tag.model.log"
                train_in_model --model "$model"
              fi;;
            *)
              fit_model "$model" "$OUT/$tag.model.log"
              train_in_model --model "$model";;
          esac
        done
      done
    done
  done
}

# Figures 4 and 5 with the chosen configuration, for each robot in $FIG_ROBOTS at |D| = $FIG_SIZE
# and seed $FIG_SEED (after `run` has made that robot's `chosen` walk policy): a jump policy
# trained in the same self-model with no new real data (the walk run's model.smself; the
# iterative rounds off), then 5 real episodes each of the walk policy, the jump policy (jump
# task without its early end, so every trace is 100 steps) and no policy (all actions 0).
# Writes docs/figures/transfer_<robot>_fig4_path.svg, _fig5_height.svg, the training curves and
# the filmstrips of the same episodes (_fig4_filmstrip.svg, _fig5_filmstrip.svg; figure_lib.sh).
figures() {
  local size=${FIG_SIZE:-100000} seed=${FIG_SEED:-0}
  mkdir -p docs/figures
  for robot in ${FIG_ROBOTS:-ant quadruped12}; do
    local tag=$robot.s$seed.d$size walk=$OUT/$robot.s$seed.d$size.chosen
    [[ -f $walk/summary.json ]] || { echo "figures: $walk/summary.json missing (run first)" >&2; exit 2; }
    local jump_model=$walk/model.smself  # the walk run's own model, else the shared one
    [[ -f $jump_model ]] || jump_model=$OUT/$tag.smself
    [[ -f $OUT/$tag.jump/summary.json ]] || $NICE "$B/selfmodel-train-policy" --env model --robot "$robot" \
      --task jump --config configs/transfer.yaml --model "$jump_model" --data "$OUT/$robot.s$seed.npz" \
      --set dyna.iterative.rounds=0 --steps "$STEPS" --eval-every "$EVAL_EVERY" --seed "$seed" -q --force \
      --out "$OUT/$tag.jump" > "$OUT/$tag.jump.log" 2>&1
    $NICE "$B/selfmodel-eval" --policy "$walk/policy.smpol" --episodes 5 --seed "$seed" -q --force \
      --out "$OUT/$tag.fig.walk" > "$OUT/$tag.fig.walk.json"
    $NICE "$B/selfmodel-eval" --policy "$OUT/$tag.jump/policy.smpol" --episodes 5 --seed "$seed" -q --force \
      --set task.jump.target_height=1000 --out "$OUT/$tag.fig.jump" > "$OUT/$tag.fig.jump.json"
    $NICE "$B/selfmodel-eval" --baseline zero --robot "$robot" --task walk --episodes 5 --seed "$seed" -q \
      --force --out "$OUT/$tag.fig.none" > "$OUT/$tag.fig.none.json"
    height_figure "$B" "$OUT/$tag.fig" "$robot, configs/transfer.yaml (|D| = $size, seed $seed): torso height" \
      "docs/figures/transfer_${robot}_fig5_height.svg"
    cp "$OUT/$tag.fig.walk/path.svg" "docs/figures/transfer_${robot}_fig4_path.svg"
    cp "$walk/dyna.svg" "docs/figures/transfer_${robot}_walk_curve.svg"
    cp "$OUT/$tag.jump/dyna.svg" "docs/figures/transfer_${robot}_jump_curve.svg"
    local model_data=$walk/real_data.npz  # the iterative run's data (its final model's), else the collection
    [[ -f $model_data ]] || model_data=$OUT/$robot.s$seed.npz
    filmstrips "$B" "$robot" "$walk/policy.smpol" "$OUT/$tag.jump/policy.smpol" "$jump_model" \
      "$model_data" "$seed" "$OUT/$tag.fig" "docs/figures/transfer_${robot}"
  done
}

case ${1:-run} in
  run) run_all;;
  figures) figures;;
  summary) python3 scripts/transfer_summary.py "$OUT" configs/reference_returns.yaml;;
  *) echo "usage: $0 run|summary|figures" >&2; exit 2;;
esac
