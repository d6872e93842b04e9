#!/usr/bin/env bash
# Crash-safety check of the sweep: runs it once uninterrupted (the reference), then again into a
# fresh directory, killing it with SIGKILL at random moments KILLS times and resuming each time
# (after each kill `selfmodel-sweep status` reads every cell file back and must succeed: no torn
# file is ever read), and finally lets it finish. results.csv and summary.json must then be
# byte-identical to the reference. Prints the figures (kills, kills that hit a running sweep,
# cells finished between kills) and exits 1 on any difference.
#   bash scripts/kill_resume.sh [KILLS (20)] [CONFIG (the embedded main-job config, configs/ci_v2.yaml)] [JOBS (2)] [WORK (runs/kill_resume)]
# Random kill moments come from $RANDOM seeded by KILL_RESUME_SEED (default 1), uniform in
# [KILL_MIN_S, KILL_MAX_S] seconds after each start (defaults 0.2 and 2 x reference time / KILLS,
# so that the kills spread over the whole sweep instead of landing after it has finished).
# The v1 CI sweep (configs/ci.yaml, 90 cells, ~4 min on 2 idle cores per run):
#   nice -n 10 bash scripts/kill_resume.sh 20 configs/ci.yaml
#
# selfmodel-train-policy (not resumable: a killed run is rerun from the start with --force):
#   bash scripts/kill_resume.sh policy [KILLS (20)] [WORK (runs/kill_resume_policy)]
# a tiny --env model run (fits its self-model, PPO in it, real-env evaluation every update) once
# uninterrupted, then KILLS runs into one directory, each SIGKILLed at a random moment in
# [KILL_MIN_S, reference time]. After each kill: ppo.csv and dyna.csv (if there yet) must hold
# whole rows only (every line ends with a newline and has the header's cell count) whose
# deterministic cells (all but ppo.csv's timings steps_per_s, env_s, learner_s) are the first rows
# of the reference; selfmodel-plot-curves must read them without a torn-row warning; every JSON
# file present must parse. Last, one uninterrupted rerun: policy.smpol and dyna.csv
# byte-identical to the reference; ppo.csv, summary.json and model.smself identical but for
# timings (wall and CPU seconds, which model.smself records of its fit).
set -euo pipefail
cd "$(dirname "$0")/.."
source scripts/kill_lib.sh
if [ "${1:-}" = policy ]; then
  exec bash scripts/kill_resume_policy.sh "${@:2}"
fi
kills=${1:-20}
config=${2:-}
jobs=${3:-2}
work=${4:-runs/kill_resume}
sweep=${SELFMODEL_SWEEP:-build/apps/selfmodel-sweep}
lo=${KILL_MIN_S:-0.2}
RANDOM=${KILL_RESUME_SEED:-1}
cfg_args=()
[ -n "$config" ] && cfg_args=(--config "$config")
rm -rf "$work"
mkdir -p "$work"
t0=$(date +%s)
"$sweep" run "${cfg_args[@]}" --out "$work/reference" --jobs "$jobs" -q > "$work/reference.log" 2>&1
ref_s=$(( $(date +%s) - t0 ))
hi=${KILL_MAX_S:-$(awk -v r="$ref_s" -v k="$kills" 'BEGIN { h = 2 * r / k; printf "%.2f", h < 1 ? 1 : h }')}
echo "kill_resume: reference run ${ref_s} s; kills uniform in [${lo}, ${hi}] s after each start"
finished() { { find "$work/killed/cells" -name result.json 2>/dev/null || true; } | wc -l; }
hits=0
for i in $(seq 1 "$kills"); do
  r=$RANDOM
  delay=$(random_delay "$r" "$lo" "$hi")
  before=$(finished)
  run_and_kill "$delay" "$work/killed.log" "$sweep" run "${cfg_args[@]}" --out "$work/killed" --jobs "$jobs" -q
  # Every file a resumed run reads back must be whole: status parses every cell's result.json.
  if ! "$sweep" status "${cfg_args[@]}" --out "$work/killed" > "$work/status_$i.txt" 2>&1; then
    echo "kill_resume: FAIL: status after kill $i could not read the run directory:"; cat "$work/status_$i.txt"; exit 1
  fi
  echo "kill_resume: kill $i after ${delay} s: $(( $(finished) - before )) cells finished since the last start, $(finished) in all"
done
"$sweep" run "${cfg_args[@]}" --out "$work/killed" --jobs "$jobs" -q >> "$work/killed.log" 2>&1
rc=0
for f in results.csv summary.json; do
  if cmp -s "$work/reference/$f" "$work/killed/$f"; then
    echo "kill_resume: $f byte-identical to the uninterrupted run"
  else
    echo "kill_resume: FAIL: $f differs from the uninterrupted run"; rc=1
  fi
done
echo "kill_resume: $kills kills, $hits of them hit a running sweep; total $(( $(date +%s) - t0 )) s"
exit $rc
