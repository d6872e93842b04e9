#!/usr/bin/env bash
# ThreadSanitizer run of the multi-threaded code (BulletVecEnv's ShardPool workers, the sweep's
# job pool): builds the library and the chosen tests with -fsanitize=thread in a separate build
# directory and runs them; exits non-zero on any race report. Debian's Bullet is not
# instrumented, so races inside Bullet itself (it keeps a few process-wide statistics counters)
# are not seen. About 5 min on 2 cores for the first build.
#   bash scripts/tsan.sh [BUILD_DIR] [ctest regex]
set -euo pipefail
cd "$(dirname "$0")/.."
dir=${1:-build-tsan}
regex=${2:-BulletVecEnv|SweepItest\.TwoJobs}
cmake -S . -B "$dir" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DSELFMODEL_BUILD_BENCH=OFF -DSELFMODEL_BUILD_APPS=OFF \
  -DCMAKE_CXX_FLAGS=-fsanitize=thread -DCMAKE_EXE_LINKER_FLAGS=-fsanitize=thread \
  -DCMAKE_SHARED_LINKER_FLAGS=-fsanitize=thread >/dev/null
cmake --build "$dir" --parallel "$(nproc)" --target test_env_bullet_vec_env_test test_experiment_sweep_itest
TSAN_OPTIONS="halt_on_error=1 exitcode=66" ctest --test-dir "$dir" -R "$regex" --output-on-failure
