# The selfmodel-sweep app on the tiny config: run with 2 jobs (and its brief report), status, a bad config (exit code 2),
# and, when built, selfmodel-sweep-mpi under `mpirun -np 2` (rank 0 hands out, rank 1 runs),
# whose results.csv and summary.json must equal the app's byte for byte.
# Variables: SWEEP, SWEEP_MPI (empty: no MPI), MPIEXEC, CONFIG, WORK_DIR.
file(REMOVE_RECURSE ${WORK_DIR})
file(MAKE_DIRECTORY ${WORK_DIR})
execute_process(COMMAND ${SWEEP} run --config ${CONFIG} --out ${WORK_DIR}/app --jobs 2 --quiet
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "selfmodel-sweep run failed (${rc}): ${out} ${err}")
endif()
if(NOT out MATCHES "paper R\\^2 = 0.90")
  message(FATAL_ERROR "selfmodel-sweep run did not print the R^2 line: ${out}")
endif()
# The brief report: the protocol it ran, then every metric's slope and R² with their CIs, the
# claim line last.
foreach(want "protocol: [^\n]*sweep_tiny.yaml: hopper \\(3\\), ant \\(8\\). seeds 2. \\|D\\| 200"
             "improvement_pct: slope [^\n]* \\[[^\n]*\\], R\\^2 " "diff_m: slope " "normalised_gain: slope "
             "\nclaim: benefit \\(improvement_pct\\) vs DoF[^\n]*\n$")
  if(NOT out MATCHES "${want}")
    message(FATAL_ERROR "selfmodel-sweep run: the brief report lacks '${want}': ${out}")
  endif()
endforeach()
execute_process(COMMAND ${SWEEP} status --config ${CONFIG} --out ${WORK_DIR}/app
                RESULT_VARIABLE rc OUTPUT_VARIABLE out)
if(NOT rc EQUAL 0 OR NOT out MATCHES "12 finished, 0 missing, 0 stale, 0 failed")
  message(FATAL_ERROR "selfmodel-sweep status: ${rc} ${out}")
endif()
# status --hashes: one "key hash" line per cell (12), each hash 16 hex digits.
execute_process(COMMAND ${SWEEP} status --hashes --config ${CONFIG} RESULT_VARIABLE rc OUTPUT_VARIABLE out)
string(REGEX MATCHALL "[a-z0-9_]+/walk/d200/s[01]/[a-z_]+ [0-9a-f][0-9a-f][0-9a-f][0-9a-f][0-9a-f][0-9a-f][0-9a-f][0-9a-f][0-9a-f][0-9a-f][0-9a-f][0-9a-f][0-9a-f][0-9a-f][0-9a-f][0-9a-f]\n" lines "${out}")
list(LENGTH lines n)
if(NOT rc EQUAL 0 OR NOT n EQUAL 12)
  message(FATAL_ERROR "selfmodel-sweep status --hashes: expected 12 'key hash' lines, found ${n}: ${rc} ${out}")
endif()
# Without --config: the embedded configs/ci_v2.yaml (8 robots x 5 seeds x 4 arms = 160 cells).
execute_process(COMMAND ${SWEEP} status --out ${WORK_DIR}/embedded RESULT_VARIABLE rc OUTPUT_VARIABLE out)
if(NOT rc EQUAL 0 OR NOT out MATCHES "0 finished, 160 missing, 0 stale, 0 failed"
   OR NOT out MATCHES "humanoid/walk/d1000/s4/self_model_iterative")
  message(FATAL_ERROR "selfmodel-sweep status with the embedded ci_v2.yaml: ${rc} ${out}")
endif()
file(WRITE ${WORK_DIR}/bad.yaml "seeds: 2\nrobots: [hopper, octopus]\n")
execute_process(COMMAND ${SWEEP} run --config ${WORK_DIR}/bad.yaml --out ${WORK_DIR}/bad
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 2 OR NOT err MATCHES "octopus" OR EXISTS ${WORK_DIR}/bad/sweep.yaml)
  message(FATAL_ERROR "a bad config should exit 2 naming the robot and write nothing: ${rc} ${err}")
endif()
execute_process(COMMAND ${SWEEP} run --config ${CONFIG} --out ${WORK_DIR}/bad --cells 3/2
                RESULT_VARIABLE rc ERROR_VARIABLE err)
if(NOT rc EQUAL 2)
  message(FATAL_ERROR "--cells 3/2 should exit 2: ${rc} ${err}")
endif()
if(SWEEP_MPI)
  execute_process(COMMAND ${MPIEXEC} --allow-run-as-root --oversubscribe -np 2 ${SWEEP_MPI}
                          --config ${CONFIG} --out ${WORK_DIR}/mpi --quiet
                  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "mpirun selfmodel-sweep-mpi failed (${rc}): ${out} ${err}")
  endif()
  foreach(f results.csv summary.json)
    file(READ ${WORK_DIR}/app/${f} a)
    file(READ ${WORK_DIR}/mpi/${f} b)
    if(NOT a STREQUAL b)
      message(FATAL_ERROR "${f} differs between selfmodel-sweep --jobs 2 and mpirun -np 2")
    endif()
  endforeach()
  message(STATUS "MPI run identical to the app's")
endif()
