# Each tests/<module>/*_test.cpp is one GoogleTest executable labelled `unit`;
# *_itest.cpp files are labelled `integration`; *_repro.cpp files `repro`; *_science.cpp files
# `science` (seeded claims too slow for the CI command, which leaves them out: -LE science).
# Tests link selfmodel::selfmodel exactly as users do.
set(SELFMODEL_TEST_DATA_DIR ${CMAKE_CURRENT_SOURCE_DIR}/data)

function(selfmodel_add_test_file src label)
  get_filename_component(name ${src} NAME_WE)
  get_filename_component(dir ${src} DIRECTORY)
  get_filename_component(module ${dir} NAME)
  set(target test_${module}_${name})
  add_executable(${target} ${src})
  target_link_libraries(${target} PRIVATE selfmodel::selfmodel GTest::gtest GTest::gtest_main
                                          nlohmann_json::nlohmann_json yaml-cpp)
  target_include_directories(${target} PRIVATE ${CMAKE_SOURCE_DIR}/src ${CMAKE_CURRENT_SOURCE_DIR})
  # Tests that include Bullet headers (sim internals) emit Bullet's inline functions; without
  # this the executable exports its copies, which then replace the library's and Bullet's own
  # copies for the whole process (ELF interposition), and a copy compiled with FMA contraction
  # (btMatrix3x3::setRotation, seen in tests/sim/hull_plane_test) changed Laikago's trajectory.
  target_compile_options(${target} PRIVATE ${SELFMODEL_WARNINGS} -fvisibility-inlines-hidden)
  target_compile_definitions(${target} PRIVATE
    SELFMODEL_TEST_DATA_DIR="${SELFMODEL_TEST_DATA_DIR}"
    SELFMODEL_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
    SELFMODEL_BINARY_DIR="${CMAKE_BINARY_DIR}")
  if(label STREQUAL "repro")
    # Registered from the source at configure time (not discovered at build time), so that the
    # cases of one sweep can be tied together below (fixtures) by name.
    gtest_add_tests(TARGET ${target} SOURCES ${src} TEST_LIST repro_tests)
    set_tests_properties(${repro_tests} PROPERTIES LABELS ${label}
                         ENVIRONMENT "SELFMODEL_BINARY_DIR=${CMAKE_BINARY_DIR}"
                         SKIP_REGULAR_EXPRESSION "\\[  SKIPPED \\]")
  else()
    gtest_discover_tests(${target} DISCOVERY_TIMEOUT 60
                         PROPERTIES LABELS ${label} ENVIRONMENT "SELFMODEL_BINARY_DIR=${CMAKE_BINARY_DIR}")
  endif()
endfunction()

file(GLOB SELFMODEL_TEST_DIRS LIST_DIRECTORIES true CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*)
foreach(d ${SELFMODEL_TEST_DIRS})
  if(NOT IS_DIRECTORY ${d} OR d MATCHES "/(consumer|data)$")
    continue()
  endif()
  file(GLOB unit_srcs CONFIGURE_DEPENDS ${d}/*_test.cpp)
  file(GLOB integ_srcs CONFIGURE_DEPENDS ${d}/*_itest.cpp)
  file(GLOB repro_srcs CONFIGURE_DEPENDS ${d}/*_repro.cpp)
  file(GLOB science_srcs CONFIGURE_DEPENDS ${d}/*_science.cpp)
  foreach(s ${unit_srcs})
    selfmodel_add_test_file(${s} unit)
  endforeach()
  foreach(s ${integ_srcs})
    selfmodel_add_test_file(${s} integration)
  endforeach()
  foreach(s ${repro_srcs})
    selfmodel_add_test_file(${s} repro)
  endforeach()
  foreach(s ${science_srcs})
    selfmodel_add_test_file(${s} science)
  endforeach()
endforeach()

# Each CI sweep runs once: its sanity case (a fresh run) sets up the fixture that its DoF-claim
# case requires, which resumes the finished cells and only merges (ctest -R of either runs both).
set_tests_properties(SweepRepro.CiV1SweepSelfModelArmAboveRandom PROPERTIES FIXTURES_SETUP sweep_ci_v1)
set_tests_properties(SweepRepro.CiV1BenefitGrowsWithDofClaim PROPERTIES FIXTURES_REQUIRED sweep_ci_v1)
set_tests_properties(SweepRepro.CiV2SweepSelfModelArmsAboveRandom PROPERTIES FIXTURES_SETUP sweep_ci_v2)
set_tests_properties(SweepRepro.CiV2IterativeGainGrowsWithDofClaim PROPERTIES FIXTURES_REQUIRED sweep_ci_v2)

# The modules include only the modules below them, the apps only core/ and experiment/, and the
# env interface, model/ and rl/ do not reach sim/world.hpp (cmake/check_layering.cmake).
add_test(NAME module_layering
         COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${CMAKE_SOURCE_DIR} -P ${CMAKE_SOURCE_DIR}/cmake/check_layering.cmake)
set_tests_properties(module_layering PROPERTIES LABELS unit TIMEOUT 60)

# The AVX-512 kernels' object exports nothing the linker could substitute for baseline code.
if(CMAKE_SYSTEM_PROCESSOR MATCHES "x86_64|AMD64" AND CMAKE_NM)
  add_test(NAME nn_kernel_symbols
           COMMAND ${CMAKE_COMMAND} -DNM=${CMAKE_NM}
                   -DOBJECT=${CMAKE_BINARY_DIR}/CMakeFiles/selfmodel.dir/src/nn/kernels_avx512.cpp.o
                   -P ${CMAKE_SOURCE_DIR}/cmake/check_kernel_symbols.cmake)
  set_tests_properties(nn_kernel_symbols PROPERTIES LABELS unit TIMEOUT 60)
endif()

# The results revision (cmake/source_hash.cmake) follows every input it is meant to cover.
add_test(NAME results_revision_hash
         COMMAND ${CMAKE_COMMAND} -DSCRIPT=${CMAKE_SOURCE_DIR}/cmake/source_hash.cmake
                 -DWORK=${CMAKE_BINARY_DIR}/source_hash_test -P ${CMAKE_SOURCE_DIR}/tests/cmake/source_hash_test.cmake)
set_tests_properties(results_revision_hash PROPERTIES LABELS unit TIMEOUT 60)

# The git revision (cmake/git_revision.cmake) is read at build time and follows commits.
add_test(NAME git_revision_follows_head
         COMMAND ${CMAKE_COMMAND} -DSCRIPT=${CMAKE_SOURCE_DIR}/cmake/git_revision.cmake
                 -DWORK=${CMAKE_BINARY_DIR}/git_revision_test -P ${CMAKE_SOURCE_DIR}/tests/cmake/git_revision_test.cmake)
set_tests_properties(git_revision_follows_head PROPERTIES LABELS unit TIMEOUT 60)

# Every public function and type has a doc comment (Doxygen over include/, cmake/check_api_docs.cmake).
add_test(NAME api_docs_complete
         COMMAND ${CMAKE_COMMAND} -DDOXYFILE=${CMAKE_BINARY_DIR}/Doxyfile.check -DOUT=${CMAKE_BINARY_DIR}/docs_check
                 -P ${CMAKE_SOURCE_DIR}/cmake/check_api_docs.cmake)
set_tests_properties(api_docs_complete PROPERTIES LABELS unit TIMEOUT 300)

# The consumer test: install into a temporary prefix, then configure, build and run a tiny
# external project that uses find_package(selfmodel CONFIG REQUIRED), and the first program of
# the documentation (docs/examples) the same way.
add_test(NAME consumer_find_package
         COMMAND ${CMAKE_COMMAND}
                 -DSOURCE_DIR=${CMAKE_SOURCE_DIR} -DBINARY_DIR=${CMAKE_BINARY_DIR}
                 -DCONSUMER_DIR=${CMAKE_CURRENT_SOURCE_DIR}/consumer -DAPPS=${SELFMODEL_BUILD_APPS}
                 -DEXAMPLE_DIR=${CMAKE_SOURCE_DIR}/docs/examples
                 -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/consumer_work
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/consumer/run_consumer_test.cmake)
set_tests_properties(consumer_find_package PROPERTIES LABELS integration TIMEOUT 900)

# selfmodel-sweep end to end on a tiny config, and its MPI mode under mpirun -np 2 (when built).
if(TARGET selfmodel-sweep)
  set(_sweep_mpi "")
  if(TARGET selfmodel-sweep-mpi)
    set(_sweep_mpi $<TARGET_FILE:selfmodel-sweep-mpi>)
  endif()
  add_test(NAME sweep_app_mpi
           COMMAND ${CMAKE_COMMAND} -DSWEEP=$<TARGET_FILE:selfmodel-sweep> -DSWEEP_MPI=${_sweep_mpi}
                   -DMPIEXEC=${MPIEXEC_EXECUTABLE} -DCONFIG=${CMAKE_CURRENT_SOURCE_DIR}/data/sweep_tiny.yaml
                   -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/sweep_app_work
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/experiment/sweep_app_test.cmake)
  set_tests_properties(sweep_app_mpi PROPERTIES LABELS integration TIMEOUT 600)
endif()

# The viewer's browser test decodes Chromium's screenshots with libpng.
if(TARGET test_experiment_viewer_browser_itest)
  find_package(PNG REQUIRED)
  target_link_libraries(test_experiment_viewer_browser_itest PRIVATE PNG::PNG)
endif()
