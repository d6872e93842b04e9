# libFuzzer harnesses, one per reader of untrusted files (docs/fuzzing.md).
# - SELFMODEL_FUZZ=ON (clang only; scripts/fuzz.sh): fuzz_<name> programs, the whole build
#   instrumented with -fsanitize=fuzzer-no-link,address,undefined (top-level CMakeLists.txt).
# - otherwise (the normal build, with tests): fuzz_replay_<name> programs, the same harness
#   linked with replay_main.cpp, and a ctest test per harness that replays its regression corpus
#   (fuzz/regression/<name>/: every input a fuzzer ever crashed on) plus the committed seeds.
set(SELFMODEL_FUZZ_HARNESSES urdf robot_yaml config npz self_model policy actions_csv)
foreach(h ${SELFMODEL_FUZZ_HARNESSES})
  if(SELFMODEL_FUZZ)
    set(target fuzz_${h})
    add_executable(${target} fuzz_${h}.cpp)
    target_link_options(${target} PRIVATE -fsanitize=fuzzer)
  else()
    set(target fuzz_replay_${h})
    add_executable(${target} fuzz_${h}.cpp replay_main.cpp)
    set(_corpus ${CMAKE_CURRENT_SOURCE_DIR}/regression/${h})
    if(IS_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/seeds/${h})
      list(APPEND _corpus ${CMAKE_CURRENT_SOURCE_DIR}/seeds/${h})
    endif()
    if(h STREQUAL "urdf" OR h STREQUAL "robot_yaml")
      list(APPEND _corpus ${CMAKE_SOURCE_DIR}/tests/data/robots_bad ${CMAKE_SOURCE_DIR}/tests/data/robots)
    endif()
    add_test(NAME fuzz_regression_${h} COMMAND ${target} ${_corpus})
    set_tests_properties(fuzz_regression_${h} PROPERTIES LABELS unit TIMEOUT 120)
  endif()
  target_link_libraries(${target} PRIVATE selfmodel::selfmodel)
  target_compile_options(${target} PRIVATE ${SELFMODEL_WARNINGS})
endforeach()
