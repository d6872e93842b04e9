#!/usr/bin/env bash
# The Dyna results of docs/dyna.md (issue 6, item 4): for every robot in $ROBOTS, seed in $SEEDS
# and |D| in $SIZES, the real-env walking distance in 100 steps (task walk, mean-action, 10
# episodes) of
#   (a) PPO trained inside a self-model fitted on the first |D| random-motion transitions
#       ($DYNA_STEPS imagined steps, 16 imagined envs, evaluated every $EVAL_EVERY updates),
#   (b) PPO trained on |D| real transitions (selfmodel-train-policy --env real --transitions |D|),
#   (c) a random policy (uniform actions),
# plus the imagined-minus-real gap of (a). Then the summary table (95% CIs over seeds) and
# the Figure 4/5 plots for ant (seed 0, |D| = max size): path of the walk policy; torso height
# of the jump policy, the walk policy and no policy (zero actions).
#
#   scripts/dyna_results.sh collect-fit-train ROBOT   # one robot's runs (resumable)
#   scripts/dyna_results.sh mbpo ROBOT                # (a) with MBPO-style 10-step branches, |D| = max
#   scripts/dyna_results.sh figures                   # ant jump policy + Figures 4, 5
#   scripts/dyna_results.sh summary                   # OUT/summary.md and OUT/summary.json
#
# Everything goes to $OUT (default /work/runs/dyna); existing outputs are reused, so an
# interrupted run resumes. Seeds are fixed: 0..4. Needs ./build (scripts/build.sh) and python3.
set -euo pipefail
OUT=${OUT:-/work/runs/dyna}
BUILD=${BUILD:-build}
SEEDS=${SEEDS:-"0 1 2 3 4"}
SIZES=${SIZES:-"1000 10000 100000"}
DYNA_STEPS=${DYNA_STEPS:-1000000}
EVAL_EVERY=${EVAL_EVERY:-50}
NICE=${NICE:-"nice -n 10"}
B=$BUILD/apps
mkdir -p "$OUT"
# shellcheck source=scripts/figure_lib.sh
source "$(dirname "$0")/figure_lib.sh"
max_size=0
for s in $SIZES; do (( s > max_size )) && max_size=$s; done

run_robot() {
  local robot=$1
  for seed in $SEEDS; do
    local data=$OUT/$robot.s$seed.npz
    [[ -f $data ]] || $NICE "$B/selfmodel-collect" --robot "$robot" --steps "$max_size" --seed "$seed" -q --out "$data"
    # (c) random policy: does not depend on |D|
    local rnd=$OUT/$robot.s$seed.random.json
    if [[ ! -f $rnd ]]; then
      $NICE "$B/selfmodel-eval" --baseline random --robot "$robot" --task walk --episodes 10 \
        --seed "$seed" -q > "$rnd.tmp"
      mv "$rnd.tmp" "$rnd"
    fi
    for size in $SIZES; do
      local tag=$robot.s$seed.d$size
      local model=$OUT/$tag.smself
      [[ -f $model ]] || $NICE "$B/selfmodel-train-model" --data "$data" --out "$model" \
        --seed "$seed" --set model.transitions="$size" -q --force > "$OUT/$tag.model.log"
      # (a) PPO in the self-model
      [[ -f $OUT/$tag.dyna/summary.json ]] || $NICE "$B/selfmodel-train-policy" --env model \
        --robot "$robot" --task walk --model "$model" --data "$data" --steps "$DYNA_STEPS" \
        --eval-every "$EVAL_EVERY" --seed "$seed" -q --force --out "$OUT/$tag.dyna" > "$OUT/$tag.dyna.log"
      # (b) model-free PPO on the same |D| real transitions, then its real evaluation
      [[ -f $OUT/$tag.real/summary.json ]] || $NICE "$B/selfmodel-train-policy" --env real \
        --robot "$robot" --task walk --transitions "$size" --seed "$seed" -q --force \
        --out "$OUT/$tag.real" > "$OUT/$tag.real.log"
      if [[ ! -f $OUT/$tag.real.eval.json ]]; then
        $NICE "$B/selfmodel-eval" --policy "$OUT/$tag.real/policy.smpol" --episodes 10 \
          --seed "$seed" -q > "$OUT/$tag.real.eval.json.tmp"
        mv "$OUT/$tag.real.eval.json.tmp" "$OUT/$tag.real.eval.json"
      fi
    done
  done
}

# (a) again at |D| = $MBPO_SIZES (default: the largest size), with MBPO-style branches of 10 steps from any dataset state.
run_mbpo() {
  local robot=$1
  for seed in $SEEDS; do
   for size in ${MBPO_SIZES:-$max_size}; do
    local tag=$robot.s$seed.d$size
    [[ -f $OUT/$tag.mbpo10/summary.json ]] || $NICE "$B/selfmodel-train-policy" --env model \
      --robot "$robot" --task walk --model "$OUT/$tag.smself" --data "$OUT/$robot.s$seed.npz" \
      --steps "$DYNA_STEPS" --eval-every "$EVAL_EVERY" --rollout-length 10 --seed "$seed" -q --force \
      --out "$OUT/$tag.mbpo10" > "$OUT/$tag.mbpo10.log"
   done
  done
}

figures() {
  # The paper's task switch: the same ant model (seed 0, |D| = max size) trains a jump policy.
  local tag=ant.s0.d$max_size
  [[ -f $OUT/$tag.jump/summary.json ]] || $NICE "$B/selfmodel-train-policy" --env model \
    --robot ant --task jump --model "$OUT/$tag.smself" --data "$OUT/ant.s0.npz" \
    --steps "$DYNA_STEPS" --eval-every "$EVAL_EVERY" --seed 0 -q --force --out "$OUT/$tag.jump" > "$OUT/$tag.jump.log"
  # Figure 4: path of the walk policy; Figure 5: torso height of jump, walk and no policy. The
  # height runs use the jump task's 100-step episodes without its early end (target 1000 m) so
  # that every trace is 100 steps long.
  $NICE "$B/selfmodel-eval" --policy "$OUT/$tag.dyna/policy.smpol" --episodes 5 --seed 0 -q --force \
    --out "$OUT/fig.walk" > /dev/null
  $NICE "$B/selfmodel-eval" --policy "$OUT/$tag.jump/policy.smpol" --episodes 5 --seed 0 -q --force \
    --set task.jump.target_height=1000 --out "$OUT/fig.jump" > /dev/null
  $NICE "$B/selfmodel-eval" --baseline zero --robot ant --task walk --episodes 5 --seed 0 -q --force \
    --out "$OUT/fig.none" > /dev/null
  mkdir -p docs/figures
  height_figure "$B" "$OUT/fig" "ant, policies trained in the self-model (|D| = $max_size, seed 0): torso height" \
    docs/figures/dyna_ant_fig5_height.svg
  cp "$OUT/fig.walk/path.svg" docs/figures/dyna_ant_fig4_path.svg
  cp "$OUT/$tag.dyna/dyna.svg" docs/figures/dyna_ant_walk_curve.svg
  cp "$OUT/$tag.jump/dyna.svg" docs/figures/dyna_ant_jump_curve.svg
  # The same episodes as filmstrips (episode 0, seed 0; the real robot and the same policy's
  # imagined episode in the model from the same start), and the README's gait still: the walk
  # policy from the self-model against model-free PPO on the same |D| real steps, same start.
  filmstrips "$B" ant "$OUT/$tag.dyna/policy.smpol" "$OUT/$tag.jump/policy.smpol" "$OUT/$tag.smself" \
    "$OUT/ant.s0.npz" 0 "$OUT/fig" docs/figures/dyna_ant
  $NICE "$B/selfmodel-view" --policy "$OUT/$tag.dyna/policy.smpol" --policy "$OUT/$tag.real/policy.smpol" \
    --label "walk policy trained in the self-model (|D| = $max_size)" \
    --label "model-free PPO on the same $max_size real steps" --episodes 1 --seed 0 -q --force \
    --filmstrip docs/figures/dyna_ant_gait_filmstrip.svg --filmstrip-every 20 --out "$OUT/fig.gait.html" > /dev/null
}

summary() {
  python3 - "$OUT" "$SEEDS" "$SIZES" <<'PY'
import json, math, os, sys
out, seeds, sizes = sys.argv[1], sys.argv[2].split(), sys.argv[3].split()
T95 = {1: 12.706, 2: 4.303, 3: 3.182, 4: 2.776, 5: 2.571, 6: 2.447, 7: 2.365, 8: 2.306, 9: 2.262}
def ci(xs):
    n = len(xs)
    if n == 0: return None
    m = sum(xs) / n
    if n < 2: return (m, float("nan"), n)
    sd = math.sqrt(sum((x - m) ** 2 for x in xs) / (n - 1))
    return (m, T95[n - 1] * sd / math.sqrt(n), n)
def load(p):
    try:
        with open(p) as f: return json.load(f)
    except (OSError, ValueError): return None
def fmt(c):
    if c is None: return "—"
    m, h, n = c
    return ("%.3f ± %.3f" % (m, h) if h == h else "%.3f" % m) + (" (n=%d)" % n if n != len(seeds) else "")
rows, js, mbpo_rows = [], {}, []
for robot in ("ant", "half_cheetah"):
    rnd = [j["mean_return"] for s in seeds if (j := load(f"{out}/{robot}.s{s}.random.json"))]
    for size in sizes:
        dyna, gap, imag, real, a_b, a_c = [], [], [], [], [], []
        for s in seeds:
            tag = f"{out}/{robot}.s{s}.d{size}"
            d = load(tag + ".dyna/summary.json")
            if d:
                dyna.append(d["real_eval"]["mean_return"]); imag.append(d["imagined_eval"]["mean_return"])
                gap.append(d["imagined_minus_real"])
            r = load(tag + ".real.eval.json")
            if r: real.append(r["mean_return"])
            c0 = load(f"{out}/{robot}.s{s}.random.json")
            if d and r: a_b.append(d["real_eval"]["mean_return"] - r["mean_return"])
            if d and c0: a_c.append(d["real_eval"]["mean_return"] - c0["mean_return"])
        mb, mb_gap, mb_b, mb_a = [], [], [], []
        for s in seeds:
            tag = f"{out}/{robot}.s{s}.d{size}"
            m = load(tag + ".mbpo10/summary.json")
            r = load(tag + ".real.eval.json")
            if m:
                mb.append(m["real_eval"]["mean_return"]); mb_gap.append(m["imagined_minus_real"])
                if r: mb_b.append(m["real_eval"]["mean_return"] - r["mean_return"])
                a0 = load(tag + ".dyna/summary.json")
                if a0: mb_a.append(m["real_eval"]["mean_return"] - a0["real_eval"]["mean_return"])
        if mb:
            mbpo_rows.append(f"| {robot} | {size} | {fmt(ci(mb))} | {fmt(ci(mb_a))} | {fmt(ci(mb_b))} | {fmt(ci(mb_gap))} |")
        c = dict(dyna=ci(dyna), imagined=ci(imag), gap=ci(gap), real_ppo=ci(real), random=ci(rnd),
                 dyna_minus_real_ppo=ci(a_b), dyna_minus_random=ci(a_c))
        js[f"{robot}/{size}"] = {k: v and {"mean": v[0], "ci95_half": v[1], "n": v[2]} for k, v in c.items()}
        rows.append(f"| {robot} | {size} | {fmt(c['dyna'])} | {fmt(c['real_ppo'])} | {fmt(c['random'])} | {fmt(c['dyna_minus_real_ppo'])} | {fmt(c['dyna_minus_random'])} | {fmt(c['imagined'])} | {fmt(c['gap'])} |")
print("| robot | \\|D\\| | (a) PPO in the self-model | (b) PPO on \\|D\\| real steps | (c) random | (a) − (b), paired | (a) − (c), paired | (a) imagined return | (a) imagined − real |")
print("|---|---|---|---|---|---|---|---|---|")
print("\n".join(rows))
if mbpo_rows:
    print()
    print("| robot | \\|D\\| | (a') MBPO-style, k = 10 | (a') − (a), paired | (a') − (b), paired | (a') imagined − real |")
    print("|---|---|---|---|---|---|")
    print("\n".join(mbpo_rows))
with open(os.path.join(out, "summary.json"), "w") as f: json.dump(js, f, indent=1)
PY
}

case ${1:-} in
  collect-fit-train) run_robot "${2:?robot}" ;;
  mbpo) run_mbpo "${2:?robot}" ;;
  figures) figures ;;
  summary) summary | tee "$OUT/summary.md" ;;
  *) echo "usage: $0 collect-fit-train ROBOT | mbpo ROBOT | figures | summary" >&2; exit 2 ;;
esac
