cmake_minimum_required(VERSION 3.22)
project(selfmodel VERSION 0.1.0 LANGUAGES CXX
        DESCRIPTION "Self-modelling robots: learned dynamics models, PPO and Dyna on Bullet")

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(SELFMODEL_WERROR "Treat compiler warnings as errors" OFF)
option(SELFMODEL_BUILD_TESTS "Build the GoogleTest suite" ON)
option(SELFMODEL_BUILD_BENCH "Build the Google Benchmark programs" ON)
option(SELFMODEL_BUILD_APPS "Build the command-line apps" ON)
option(SELFMODEL_BUILD_PYTHON "Build the Python module (pybind11) when pybind11, Python 3 and numpy are found" ON)
option(SELFMODEL_NATIVE "Compile for the build machine's CPU (-march=native) instead of SELFMODEL_ARCH; the binaries then run only on CPUs like it" OFF)
# The portable default: x86-64-v3 (AVX2, FMA, BMI1/2, F16C, LZCNT, MOVBE: Intel Haswell 2013+,
# AMD Zen 2015+). The library checks at load time that the CPU has it (src/core/cpu_check.cpp).
set(SELFMODEL_ARCH "x86-64-v3" CACHE STRING "Instruction-set level passed as -march= when SELFMODEL_NATIVE is OFF (x86-64, x86-64-v2, x86-64-v3, x86-64-v4; empty: the compiler's default)")
option(BUILD_SHARED_LIBS "Build libselfmodel as a shared library" ON)

include(GNUInstallDirs)
# Installed programs find the installed libselfmodel relative to themselves (bin/../lib), so a
# prefix can be moved or copied without LD_LIBRARY_PATH.
set(CMAKE_INSTALL_RPATH "$ORIGIN/../${CMAKE_INSTALL_LIBDIR}")
include(cmake/dependencies.cmake)

# SELFMODEL_WARNINGS holds the warning and architecture flags of every target we build
# (library, apps, tests, benchmarks); consumers only see the public definitions below.
set(SELFMODEL_WARNINGS -Wall -Wextra -Wpedantic)
if(SELFMODEL_WERROR)
  list(APPEND SELFMODEL_WARNINGS -Werror)
endif()
if(SELFMODEL_NATIVE)
  set(SELFMODEL_MARCH native)
else()
  set(SELFMODEL_MARCH "${SELFMODEL_ARCH}")
endif()
if(NOT SELFMODEL_MARCH STREQUAL "")
  list(APPEND SELFMODEL_WARNINGS -march=${SELFMODEL_MARCH})
endif()
message(STATUS "selfmodel: instruction set -march=${SELFMODEL_MARCH}")
if(SELFMODEL_NATIVE OR SELFMODEL_MARCH MATCHES "^x86-64-v4$")
  # GCC 12's avx512fintrin.h raises false -Wmaybe-uninitialized warnings inside Eigen's AVX-512
  # reductions (GCC bug 105593, fixed in GCC 13).
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
    list(APPEND SELFMODEL_WARNINGS -Wno-maybe-uninitialized)
  endif()
endif()

# Fuzzing build (scripts/fuzz.sh): clang's libFuzzer with AddressSanitizer and UBSan on every
# target; the apps, tests and benchmarks are not built, only the fuzz/ harnesses.
option(SELFMODEL_FUZZ "Build the libFuzzer harnesses in fuzz/ (clang; instruments everything with ASan and UBSan)" OFF)
if(SELFMODEL_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "SELFMODEL_FUZZ=ON needs clang (found ${CMAKE_CXX_COMPILER_ID}): -DCMAKE_CXX_COMPILER=clang++-14")
  endif()
  list(APPEND SELFMODEL_WARNINGS -fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined
       -fno-omit-frame-pointer -g)
  add_link_options(-fsanitize=address,undefined)
  set(SELFMODEL_BUILD_APPS OFF)
  set(SELFMODEL_BUILD_TESTS OFF)
  set(SELFMODEL_BUILD_BENCH OFF)
endif()

configure_file(cmake/build_info.hpp.in ${CMAKE_CURRENT_BINARY_DIR}/generated/selfmodel/build_info.hpp @ONLY)

# ---------------------------------------------------------------------------------------------
# The library: one target, every module. Sources are globbed per module so that adding a file
# to src/<module>/ needs no edit here.
file(GLOB_RECURSE SELFMODEL_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
# The results revision (core/version.hpp): a hash of the sources, robots and build rules, made
# at build time whenever one of them changes; the sweep reruns cells of another revision.
file(GLOB_RECURSE SELFMODEL_HASHED_FILES CONFIGURE_DEPENDS
     ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/src/*.hpp
     ${CMAKE_CURRENT_SOURCE_DIR}/include/*.hpp ${CMAKE_CURRENT_SOURCE_DIR}/robots/*)
set(SELFMODEL_RESULTS_REVISION_CPP ${CMAKE_CURRENT_BINARY_DIR}/generated/results_revision.cpp)
add_custom_command(OUTPUT ${SELFMODEL_RESULTS_REVISION_CPP}
  COMMAND ${CMAKE_COMMAND} -DROOT=${CMAKE_CURRENT_SOURCE_DIR} -DOUT=${SELFMODEL_RESULTS_REVISION_CPP}
          -P ${CMAKE_CURRENT_SOURCE_DIR}/cmake/source_hash.cmake
  DEPENDS ${SELFMODEL_HASHED_FILES} ${CMAKE_CURRENT_SOURCE_DIR}/CMakeLists.txt
          ${CMAKE_CURRENT_SOURCE_DIR}/cmake/dependencies.cmake ${CMAKE_CURRENT_SOURCE_DIR}/cmake/source_hash.cmake
          ${CMAKE_CURRENT_SOURCE_DIR}/cmake/write_if_changed.cmake
  COMMENT "Hashing the library's sources (results revision)" VERBATIM)
# The git revision (core/version.hpp), read at every build by an always-run target so that a
# commit or checkout without a re-configure still names the right revision in run.json.
set(SELFMODEL_GIT_REVISION_CPP ${CMAKE_CURRENT_BINARY_DIR}/generated/git_revision.cpp)
add_custom_target(selfmodel_git_revision
  COMMAND ${CMAKE_COMMAND} -DROOT=${CMAKE_CURRENT_SOURCE_DIR} -DOUT=${SELFMODEL_GIT_REVISION_CPP}
          -P ${CMAKE_CURRENT_SOURCE_DIR}/cmake/git_revision.cmake
  BYPRODUCTS ${SELFMODEL_GIT_REVISION_CPP}
  COMMENT "Reading the git revision" VERBATIM)
add_library(selfmodel ${SELFMODEL_SOURCES} ${SELFMODEL_RESULTS_REVISION_CPP} ${SELFMODEL_GIT_REVISION_CPP})
add_dependencies(selfmodel selfmodel_git_revision)
# The Bullet world's set-up and constraint rows are inline Bullet math compiled here: without
# FMA contraction their rounding is the written IEEE sequence, independent of how the compiler
# happens to inline or fuse it (with contraction, unrelated edits shifted trajectories by 1 ulp).
# The world's build stages (src/sim/world_*.cpp) are compiled so too.
file(GLOB SELFMODEL_WORLD_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/sim/world*.cpp)
set_source_files_properties(${SELFMODEL_WORLD_SOURCES} ${CMAKE_CURRENT_SOURCE_DIR}/src/sim/shapes.cpp
                            PROPERTIES COMPILE_OPTIONS -ffp-contract=off)
# The contact rows' lane code (src/sim/world_contact_rows.cpp) must round as Bullet's scalar code:
# GCC 12's SLP vectorizer fuses alternating a*b-c / a*b+c into vfmsubadd even with
# -ffp-contract=off, so it is off there.
set_property(SOURCE ${CMAKE_CURRENT_SOURCE_DIR}/src/sim/world_contact_rows.cpp APPEND PROPERTY COMPILE_OPTIONS -fno-tree-slp-vectorize)
# The CPU check runs before anything else and must itself run on any x86-64 CPU.
if(CMAKE_SYSTEM_PROCESSOR MATCHES "x86_64|AMD64")
  set_source_files_properties(${CMAKE_CURRENT_SOURCE_DIR}/src/core/cpu_check.cpp PROPERTIES COMPILE_OPTIONS -march=x86-64)
endif()
# The AVX-512 variant of the nn kernels (src/nn/kernels.hpp), chosen at run time on CPUs that have
# it; the portable binary keeps the -march above everywhere else.
if(CMAKE_SYSTEM_PROCESSOR MATCHES "x86_64|AMD64")
  set_source_files_properties(${CMAKE_CURRENT_SOURCE_DIR}/src/nn/kernels_avx512.cpp PROPERTIES COMPILE_OPTIONS -march=x86-64-v4)
endif()
set_source_files_properties(${CMAKE_CURRENT_SOURCE_DIR}/src/core/cpu_check.cpp PROPERTIES
  COMPILE_DEFINITIONS SELFMODEL_COMPILED_ISA="${SELFMODEL_MARCH}")
add_library(selfmodel::selfmodel ALIAS selfmodel)
set_target_properties(selfmodel PROPERTIES
  VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR}.${PROJECT_VERSION_MINOR}
  EXPORT_NAME selfmodel)
target_include_directories(selfmodel
  PUBLIC  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
          $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src
          ${CMAKE_CURRENT_BINARY_DIR}/generated)
target_compile_options(selfmodel PRIVATE ${SELFMODEL_WARNINGS})
# Eigen's heap alignment must agree between the library (built for AVX-512) and code that
# links it (possibly built without): fix it for everyone. Public headers use only dynamic-size
# Eigen types, so no struct layout depends on the consumer's instruction set.
target_compile_definitions(selfmodel PUBLIC EIGEN_MAX_ALIGN_BYTES=64)
# Public dependencies (may appear in installed headers): Eigen, Bullet (double precision),
# urdfdom and nlohmann-json (summaries and metrics are returned as JSON objects).
# Private ones (yaml-cpp, spdlog, fmt, assimp, tinyxml) stay behind the library's ABI.
target_link_libraries(selfmodel
  PUBLIC  Eigen3::Eigen selfmodel_bullet selfmodel_urdfdom nlohmann_json::nlohmann_json
  PRIVATE yaml-cpp spdlog::spdlog fmt::fmt OpenMP::OpenMP_CXX assimp::assimp
          $<BUILD_INTERFACE:PkgConfig::SELFMODEL_TINYXML_PC>)
target_compile_definitions(selfmodel PRIVATE
  SELFMODEL_INSTALL_DATADIR="${CMAKE_INSTALL_FULL_DATADIR}/selfmodel"
  SELFMODEL_SOURCE_DIR="${CMAKE_CURRENT_SOURCE_DIR}")

# Helper library for the apps only (flag parsing, terminal output). Not installed as an API.
if(SELFMODEL_BUILD_APPS)
  add_subdirectory(apps)
endif()
if(SELFMODEL_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(SELFMODEL_BUILD_PYTHON AND NOT SELFMODEL_FUZZ)
  include(cmake/python.cmake)
endif()
if(SELFMODEL_BUILD_BENCH)
  add_subdirectory(bench)
endif()
if(SELFMODEL_FUZZ OR SELFMODEL_BUILD_TESTS)
  add_subdirectory(fuzz)
endif()

# API reference (Doxygen, from the public headers' doc comments): cmake --build build --target docs
# writes build/docs/html/index.html. The same configuration backs the test api_docs_complete.
set(DOXYGEN_OUTPUT_DIR ${CMAKE_BINARY_DIR}/docs)
configure_file(docs/Doxyfile.in ${CMAKE_BINARY_DIR}/Doxyfile @ONLY)
file(MAKE_DIRECTORY ${DOXYGEN_OUTPUT_DIR})  # Doxygen writes its warning log there
set(DOXYGEN_OUTPUT_DIR ${CMAKE_BINARY_DIR}/docs_check)
configure_file(docs/Doxyfile.in ${CMAKE_BINARY_DIR}/Doxyfile.check @ONLY)
find_program(SELFMODEL_DOXYGEN doxygen)
if(SELFMODEL_DOXYGEN)
  add_custom_target(docs COMMAND ${SELFMODEL_DOXYGEN} ${CMAKE_BINARY_DIR}/Doxyfile
                    COMMENT "API reference: ${CMAKE_BINARY_DIR}/docs/html/index.html" VERBATIM)
else()
  add_custom_target(docs COMMAND ${CMAKE_COMMAND} -E echo "doxygen not found: bash scripts/install-deps.sh"
                    COMMAND ${CMAKE_COMMAND} -E false VERBATIM)
endif()

include(cmake/install.cmake)
