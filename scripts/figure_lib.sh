# shellcheck shell=bash
# Shared by scripts/dyna_results.sh and scripts/transfer_bench.sh (source it).
# Figure 5 of the paper, the torso height of episode 0 of three selfmodel-eval runs PREFIX.walk,
# PREFIX.jump and PREFIX.none (each with trajectories.csv), as one SVG:
#   height_figure APPS_DIR PREFIX TITLE OUT_SVG
height_figure() {
  local apps=$1 prefix=$2 title=$3 svg=$4 k
  for k in walk jump none; do  # episode 0 of each run: one height trace per controller
    python3 -c 'import sys; rows = open(sys.argv[1]).read().splitlines(); print(rows[0]); print("\n".join(r for r in rows[1:] if r.split(",")[0] == "0"))' \
      "$prefix.$k/trajectories.csv" > "$prefix.$k.ep0.csv"
  done
  "$apps/selfmodel-plot-curves" --csv "$prefix.jump.ep0.csv" --csv "$prefix.walk.ep0.csv" \
    --csv "$prefix.none.ep0.csv" --label "jump policy" --label "walk policy" --label "no policy" \
    -x t -y z --x-label "time (s)" --y-label "torso height z (m)" --title "$title" --force --out "$svg"
}

# Figures 4 and 5 as filmstrips (selfmodel-view, episode 0 of the figures' seed): FIG_PREFIX
# _fig4_filmstrip.svg, the walk policy on the robot and its imagined episode in the model from
# the same start, every 10 steps; FIG_PREFIX_fig5_filmstrip.svg, the jump and the walk policy
# (real and imagined, the jump task without its early end) and no policy (all actions 0, replayed
# by selfmodel-replay from the zero pose: selfmodel-view runs policies, not baselines), every 20
# steps. Pages and the zero-action CSV go to RUN_PREFIX.*; the SVGs are replaced (--force).
#   filmstrips APPS_DIR ROBOT WALK_POLICY JUMP_POLICY MODEL DATA SEED RUN_PREFIX FIG_PREFIX
filmstrips() {
  local apps=$1 robot=$2 walk=$3 jump=$4 model=$5 data=$6 seed=$7 run=$8 fig=$9
  # shellcheck disable=SC2206  # NICE is a command prefix of several words
  local view=(${NICE:-} "$apps/selfmodel-view" --model "$model" --data "$data" --episodes 1 --seed "$seed" -q --force)
  "${view[@]}" --policy "$walk" --label "walk policy" --filmstrip "${fig}_fig4_filmstrip.svg" --filmstrip-every 10 \
    --out "$run.walk.view.html" > /dev/null
  # 100 zero actions in the robot's motor order (selfmodel-replay checks the header).
  python3 - "$robot" "$run.none.actions.csv" <<'PY'
import re, sys
robot, out = sys.argv[1], sys.argv[2]
urdf = open(f"robots/{robot}.urdf").read()
motors = re.findall(r'<joint name="([^"]+)" type="(?:revolute|continuous|prismatic)"', urdf)
with open(out, "w") as f:
    f.write(",".join(motors) + "\n" + ("," .join("0" for _ in motors) + "\n") * 100)
PY
  # shellcheck disable=SC2086
  ${NICE:-} "$apps/selfmodel-replay" --robot "$robot" --actions "$run.none.actions.csv" --init zero -q --force \
    --out "$run.none.replay.csv" > /dev/null
  "${view[@]}" --policy "$jump" --policy "$walk" --trajectory "$run.none.replay.csv" --label "jump policy" \
    --label "walk policy" --label "no policy (zero pose start)" --set task.jump.target_height=1000 \
    --filmstrip "${fig}_fig5_filmstrip.svg" --filmstrip-every 20 --out "$run.jump.view.html" > /dev/null
}
