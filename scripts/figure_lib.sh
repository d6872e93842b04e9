# Shared by scripts/dyna_results.sh and scripts/transfer_bench.sh (source it): Figure 5 of the
# paper, the torso height of episode 0 of three selfmodel-eval runs PREFIX.walk, PREFIX.jump and
# PREFIX.none (each with trajectories.csv), as one SVG.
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
