#!/usr/bin/env bash
# Crash-safety check of selfmodel-train-policy's outputs (see scripts/kill_resume.sh for the
# description): bash scripts/kill_resume.sh policy [KILLS (20)] [WORK (runs/kill_resume_policy)].
# Env: KILL_RESUME_SEED (1), KILL_MIN_S (0.2), KILL_MAX_S (the reference run's time),
# SELFMODEL_APPS (build/apps), POLICY_STEPS (16384 imagined steps: 16 updates of 4 x 256).
set -euo pipefail
cd "$(dirname "$0")/.."
source scripts/kill_lib.sh
kills=${1:-20}
work=${2:-runs/kill_resume_policy}
apps=${SELFMODEL_APPS:-build/apps}
lo=${KILL_MIN_S:-0.2}
RANDOM=${KILL_RESUME_SEED:-1}
rm -rf "$work"
mkdir -p "$work"
"$apps/selfmodel-collect" --robot hopper --steps 600 --seed 1 -q --out "$work/hopper.npz"
args=(--env model --robot hopper --task walk --data "$work/hopper.npz" --steps "${POLICY_STEPS:-16384}" --seed 1 -q
      --set model.hidden=[32] --set model.ensemble=2 --set model.max_epochs=5 --set dyna.eval_episodes=3
      --eval-every 1 --set dyna.model_env.num_envs=4 --set dyna.ppo.num_steps=256)
t0=$(date +%s.%N)
"$apps/selfmodel-train-policy" "${args[@]}" --out "$work/reference" > "$work/reference.log" 2>&1
ref_s=$(awk -v a="$t0" -v b="$(date +%s.%N)" 'BEGIN { printf "%.2f", b - a }')
hi=${KILL_MAX_S:-$ref_s}
echo "kill_resume policy: reference run ${ref_s} s; kills uniform in [${lo}, ${hi}] s after each start"

# check RUN [final]: the checks after a kill (see kill_resume.sh); with "final", the byte
# comparisons against the reference as well. Prints "ppo_rows dyna_rows".
check() {
  python3 - "$work/reference" "$1" "${2:-}" <<'EOF'
import json, pathlib, sys
ref, run, final = pathlib.Path(sys.argv[1]), pathlib.Path(sys.argv[2]), sys.argv[3] == "final"
TIMING = {"steps_per_s", "env_s", "learner_s"}  # ppo.csv's wall-clock columns
def rows(path, strict):
    text = path.read_bytes().decode()
    if strict and not text.endswith("\n"):
        sys.exit(f"FAIL: {path} ends in a torn row: {text.splitlines()[-1]!r}")
    lines = text.split("\n")[:-1]
    header = lines[0].split(",")
    keep = [i for i, h in enumerate(header) if h not in TIMING]
    out = []
    for n, line in enumerate(lines[1:], start=2):
        cells = line.split(",")
        if len(cells) != len(header):
            sys.exit(f"FAIL: {path}:{n}: {len(cells)} cells, the header has {len(header)}")
        out.append([cells[i] for i in keep])
    return out
counts = []
for name in ("ppo.csv", "dyna.csv"):
    if not (run / name).exists():
        counts.append("-")
        continue
    got, want = rows(run / name, True), rows(ref / name, True)
    if got != want[: len(got)]:
        sys.exit(f"FAIL: {run / name}: its rows are not the first {len(got)} rows of the reference")
    if final and len(got) != len(want):
        sys.exit(f"FAIL: {run / name}: {len(got)} rows, the reference has {len(want)}")
    counts.append(str(len(got)))
for f in run.glob("*.json"):
    json.loads(f.read_text())  # a torn JSON file raises here
strip = lambda d: {k: v for k, v in d.items() if not (k.endswith("_s") or k in ("learner_share", "steps_per_s", "seconds", "cpu_seconds"))}
def model_parts(path):
    """model.smself without the fit's wall and CPU seconds in its metadata: the metadata JSON
    (timings left out) and every byte after it but the envelope's CRC-32 (which covers them)."""
    b = path.read_bytes()
    start = b.index(b'{"')
    meta, end = json.JSONDecoder().raw_decode(b[start:].decode("latin-1"))
    meta["info"]["fit"] = strip(meta["info"]["fit"])
    return meta, b[start + end : -4]
if final:
    for name in ("policy.smpol", "dyna.csv"):
        if (run / name).read_bytes() != (ref / name).read_bytes():
            sys.exit(f"FAIL: {name} differs from the uninterrupted run")
    if model_parts(run / "model.smself") != model_parts(ref / "model.smself"):
        sys.exit("FAIL: model.smself differs from the uninterrupted run (beyond the fit's timings)")
    if strip(json.loads((run / "summary.json").read_text())) != strip(json.loads((ref / "summary.json").read_text())):
        sys.exit("FAIL: summary.json differs from the uninterrupted run (timings left out)")
print(" ".join(counts))
EOF
}

hits=0
for i in $(seq 1 "$kills"); do
  r=$RANDOM
  delay=$(random_delay "$r" "$lo" "$hi")
  run_and_kill "$delay" "$work/killed.log" "$apps/selfmodel-train-policy" "${args[@]}" --force --out "$work/killed"
  counts=$(check "$work/killed") || { echo "kill_resume policy: kill $i after ${delay} s: $counts"; exit 1; }
  for f in ppo.csv dyna.csv; do
    [ -f "$work/killed/$f" ] || continue
    if ! "$apps/selfmodel-plot-curves" --csv "$work/killed/$f" -x update -y update --force --out "$work/plot.svg" \
         > "$work/plot_$i.txt" 2>&1 || grep -q unfinished "$work/plot_$i.txt"; then
      echo "kill_resume policy: FAIL: selfmodel-plot-curves on $f after kill $i:"; cat "$work/plot_$i.txt"; exit 1
    fi
  done
  echo "kill_resume policy: kill $i after ${delay} s: rows (ppo.csv dyna.csv) $counts"
done
"$apps/selfmodel-train-policy" "${args[@]}" --force --out "$work/killed" >> "$work/killed.log" 2>&1
counts=$(check "$work/killed" final) || { echo "kill_resume policy: $counts"; exit 1; }
echo "kill_resume policy: after the final rerun: rows $counts; policy.smpol and dyna.csv byte-identical; ppo.csv, summary.json and model.smself identical but for timings"
leftovers=$(find "$work/killed" -name '.*.tmp.*' | wc -l)
echo "kill_resume policy: $kills kills, $hits of them hit a running train-policy; $leftovers temporary files of killed atomic writes left in the run directory (never read)"
