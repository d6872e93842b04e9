# Shared by scripts/kill_resume.sh and scripts/kill_resume_policy.sh (sourced, not run).

# random_delay R LO HI: prints LO + (HI - LO) * R / 32767 with 2 decimals (R from $RANDOM).
random_delay() {
  awk -v r="$1" -v lo="$2" -v hi="$3" 'BEGIN { printf "%.2f", lo + (hi - lo) * r / 32767 }'
}

# run_and_kill DELAY LOG CMD...: starts CMD in the background (stdout and stderr appended to LOG),
# SIGKILLs it DELAY seconds later if it is still running (then adds 1 to $hits) and waits for it.
run_and_kill() {
  local delay=$1 log=$2 pid
  shift 2
  "$@" >> "$log" 2>&1 &
  pid=$!
  sleep "$delay"
  if kill -0 "$pid" 2>/dev/null; then
    kill -KILL "$pid"
    hits=$((hits + 1))
  fi
  wait "$pid" 2>/dev/null || true
}
