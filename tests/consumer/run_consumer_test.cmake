# Installs the build tree into a temporary prefix, then configures, builds and runs
# tests/consumer against it, and runs installed apps from the prefix (and from a copy of it
# elsewhere) with no LD_LIBRARY_PATH: they must find libselfmodel through their $ORIGIN run path.
# Invoked by ctest (see tests/CMakeLists.txt).
file(REMOVE_RECURSE ${WORK_DIR})
file(MAKE_DIRECTORY ${WORK_DIR})
function(run)
  execute_process(COMMAND ${ARGV} RESULT_VARIABLE rc)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "consumer test: command failed (${rc}): ${ARGV}")
  endif()
endfunction()
run(${CMAKE_COMMAND} --install ${BINARY_DIR} --prefix ${WORK_DIR}/prefix)
run(${CMAKE_COMMAND} -S ${CONSUMER_DIR} -B ${WORK_DIR}/build
    -DCMAKE_PREFIX_PATH=${WORK_DIR}/prefix -DCMAKE_BUILD_TYPE=Release)
run(${CMAKE_COMMAND} --build ${WORK_DIR}/build)
run(${CMAKE_COMMAND} -E env LD_LIBRARY_PATH=${WORK_DIR}/prefix/lib:${WORK_DIR}/prefix/lib/x86_64-linux-gnu
    ${WORK_DIR}/build/consumer)

# The documentation's first program (docs/examples), built exactly as its CMakeLists.txt says.
if(EXAMPLE_DIR)
  run(${CMAKE_COMMAND} -S ${EXAMPLE_DIR} -B ${WORK_DIR}/example
      -DCMAKE_PREFIX_PATH=${WORK_DIR}/prefix -DCMAKE_BUILD_TYPE=Release)
  run(${CMAKE_COMMAND} --build ${WORK_DIR}/example)
  run(${CMAKE_COMMAND} -E env LD_LIBRARY_PATH=${WORK_DIR}/prefix/lib:${WORK_DIR}/prefix/lib/x86_64-linux-gnu
      SELFMODEL_DATA_DIR=${WORK_DIR}/prefix/share/selfmodel ${WORK_DIR}/example/first_program)
endif()

# Installed programs run as installed: no LD_LIBRARY_PATH, and from a moved copy of the prefix.
if(APPS)
  function(run_app_from prefix)
    set(app ${prefix}/bin/selfmodel-sweep)
    if(NOT EXISTS ${app})
      message(FATAL_ERROR "consumer test: expected an installed ${app}, found no file")
    endif()
    execute_process(COMMAND ${CMAKE_COMMAND} -E env --unset=LD_LIBRARY_PATH ${app} --help
                    RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
    if(NOT rc EQUAL 0 OR NOT out MATCHES "selfmodel-sweep")
      message(FATAL_ERROR "consumer test: '${app} --help' failed (exit ${rc}): ${err}${out}")
    endif()
    execute_process(COMMAND ${CMAKE_COMMAND} -E env --unset=LD_LIBRARY_PATH ${prefix}/bin/selfmodel-info
                    RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
    if(NOT rc EQUAL 0 OR NOT out MATCHES "selfmodel 0")
      message(FATAL_ERROR "consumer test: '${prefix}/bin/selfmodel-info' failed (exit ${rc}): ${err}${out}")
    endif()
    message(STATUS "consumer test: ${app} --help runs from its prefix")
  endfunction()
  run_app_from(${WORK_DIR}/prefix)
  file(COPY ${WORK_DIR}/prefix/ DESTINATION ${WORK_DIR}/moved_prefix)
  run_app_from(${WORK_DIR}/moved_prefix)
endif()
