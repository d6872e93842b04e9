#!/usr/bin/env bash
# Builds the libFuzzer harnesses (fuzz/, clang-14 with -fsanitize=fuzzer,address,undefined) in
# their own build directory and runs each for a set time, seeded from tests/data, configs/,
# robots/ and fuzz/seeds/. The corpus grows in runs/fuzz/corpus/<harness>/ across runs. Every
# crashing, hanging, leaking or out-of-memory input is copied into fuzz/regression/<harness>/
# (commit it: ctest replays that folder in the normal build, test fuzz_regression_<harness>),
# and the script then exits 1. Per-harness logs with libFuzzer's final statistics (executions,
# coverage) go to runs/fuzz/logs/, the CPU time each harness received to runs/fuzz/logs/<h>.time
# (user, sys, wall seconds; /usr/bin/time). See docs/fuzzing.md.
#   bash scripts/fuzz.sh [CPU_SECONDS_PER_HARNESS (default 1800)] [HARNESS...]
#   (SELFMODEL_FUZZ_NO_BUILD=1: skip configure and build, use the harnesses already in build-fuzz;
#   scratch files go to $TMPDIR, default /dev/shm where it exists)
#   harnesses: urdf robot_yaml config npz self_model policy actions_csv
set -euo pipefail
cd "$(dirname "$0")/.."
secs=${1:-1800}
shift || true
if [ $# -gt 0 ]; then harnesses=("$@"); else harnesses=(urdf robot_yaml config npz self_model policy actions_csv); fi
dir=${SELFMODEL_FUZZ_BUILD:-build-fuzz}
work=${SELFMODEL_FUZZ_WORK:-runs/fuzz}
cxx=${SELFMODEL_FUZZ_CXX:-clang++-14}
command -v "$cxx" >/dev/null || { echo "fuzz.sh: expected $cxx (apt-get install clang-14 libclang-rt-14-dev)" >&2; exit 2; }
if [ -z "${SELFMODEL_FUZZ_NO_BUILD:-}" ]; then  # set it to reuse an existing build
  cmake -S . -B "$dir" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_COMPILER="$cxx" -DSELFMODEL_FUZZ=ON >/dev/null
  targets=()
  for h in "${harnesses[@]}"; do targets+=("fuzz_$h"); done
  cmake --build "$dir" --parallel "$(nproc)" --target "${targets[@]}"
fi

seed() {  # seed HARNESS FILES... : copies existing seed files into the harness's corpus
  local h=$1; shift
  for f in "$@"; do [ -f "$f" ] && cp -n "$f" "$work/corpus/$h/" || true; done
}
# The harnesses write each input to a scratch file under TMPDIR; on a disk that is writeback I/O
# (fuzz_npz: 22 MB/s, 15-25 % of a core), so it goes to tmpfs when the machine has one.
if [ -z "${TMPDIR:-}" ] && [ -d /dev/shm ] && [ -w /dev/shm ]; then export TMPDIR=/dev/shm; fi
export ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=1:abort_on_error=1}
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}
found=0
for h in "${harnesses[@]}"; do
  mkdir -p "$work/corpus/$h" "$work/artifacts/$h" "$work/logs"
  rm -f "$work/logs/$h.rounds" "$work/logs/$h.round.time" "$work/logs/$h.time"
  case $h in
    urdf) seed "$h" tests/data/robots/*.urdf tests/data/robots_bad/*.urdf robots/*.urdf ;;
    robot_yaml) seed "$h" tests/data/robots/*.yaml tests/data/robots_bad/*.yaml configs/robots/*.yaml ;;
    config) seed "$h" configs/*.yaml tests/data/*.yaml ;;
  esac
  seed "$h" fuzz/seeds/"$h"/* fuzz/regression/"$h"/*
  echo "fuzz.sh: $h for ${secs} CPU-seconds ($(ls "$work/corpus/$h" | wc -l) corpus files)"
  # libFuzzer's -max_total_time is wall time; on a shared machine a harness gets less CPU than
  # that, so the harness runs again on its grown corpus until it has received SECONDS of CPU time
  # (user + sys, /usr/bin/time) in all, or stops early with a finding.
  cpu=0; round=0; rc=0
  : > "$work/logs/$h.log"
  while [ "$rc" -eq 0 ] && awk -v c="$cpu" -v s="$secs" 'BEGIN { exit !(c < s) }'; do
    round=$((round + 1))
    left=$(awk -v c="$cpu" -v s="$secs" 'BEGIN { l = int(s - c + 0.999); print (l < 30 ? 30 : l) }')
    set +e
    timer=()
    [ -x /usr/bin/time ] && timer=(/usr/bin/time -f "%U %S %e" -o "$work/logs/$h.round.time")
    echo "fuzz.sh: $h round $round, -max_total_time=$left" >> "$work/logs/$h.log"
    "${timer[@]}" "$dir/fuzz/fuzz_$h" -max_total_time="$left" -timeout=10 -rss_limit_mb=2048 -print_final_stats=1 \
      -artifact_prefix="$work/artifacts/$h/" "$work/corpus/$h" >> "$work/logs/$h.log" 2>&1
    rc=$?
    set -e
    [ -f "$work/logs/$h.round.time" ] || break  # no /usr/bin/time: one wall-clock run only
    tail -1 "$work/logs/$h.round.time" >> "$work/logs/$h.rounds"
    cpu=$(awk '{ c += $1 + $2 } END { printf "%.2f", c }' "$work/logs/$h.rounds")
  done
  if [ -f "$work/logs/$h.rounds" ]; then  # totals over the rounds: user, sys, wall seconds
    awk '{ u += $1; s += $2; w += $3 } END { printf "%.2f %.2f %.2f\n", u, s, w }' "$work/logs/$h.rounds" > "$work/logs/$h.time"
    rm -f "$work/logs/$h.rounds" "$work/logs/$h.round.time"
  fi
  grep -E "^stat::number_of_executed_units|^stat::peak_rss_mb|cov: " "$work/logs/$h.log" | tail -3 || true
  grep "^stat::number_of_executed_units" "$work/logs/$h.log" |
    awk -v h="$h" '{ n += $2 } END { printf "fuzz.sh: %s executed %d inputs over all rounds\n", h, n }'
  [ -f "$work/logs/$h.time" ] && tail -1 "$work/logs/$h.time" |
    awk -v h="$h" -v r="$round" '{ printf "fuzz.sh: %s received %.2f CPU-minutes (user %.1f s + sys %.1f s) in %.1f wall minutes, %d rounds\n", h, ($1 + $2) / 60, $1, $2, $3 / 60, r }'
  for a in "$work/artifacts/$h"/*; do
    [ -f "$a" ] || continue
    mkdir -p "fuzz/regression/$h"
    cp "$a" "fuzz/regression/$h/"
    echo "fuzz.sh: FINDING in $h: $a (copied to fuzz/regression/$h/; see $work/logs/$h.log)"
    found=1
  done
  if [ $rc -ne 0 ] && [ $found -eq 0 ]; then echo "fuzz.sh: $h exited $rc without an artifact (see $work/logs/$h.log)"; found=1; fi
done
exit $found
