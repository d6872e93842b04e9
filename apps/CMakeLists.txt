# Each apps/selfmodel-*.cpp is one command-line program. They stay tiny: parse flags, load the
# config, call one library entry point, write results. Shared flag handling is in app_common.
file(GLOB SELFMODEL_APP_SRCS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/selfmodel-*.cpp)
# The MPI sweep is built only when MPI is found (below).
list(FILTER SELFMODEL_APP_SRCS EXCLUDE REGEX "selfmodel-sweep-mpi\\.cpp$")
foreach(src ${SELFMODEL_APP_SRCS})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  # spdlog: app_common.hpp installs it as the library's log sink (the library keeps it private).
  target_link_libraries(${name} PRIVATE selfmodel::selfmodel CLI11::CLI11 spdlog::spdlog)
  target_compile_options(${name} PRIVATE ${SELFMODEL_WARNINGS})
  install(TARGETS ${name} RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
endforeach()

# selfmodel-sweep without arguments (the main job) runs an embedded copy of configs/ci_v2.yaml,
# protocol v2 at CI scale (README's first paragraph).
set(_sweep_cfgs ${CMAKE_SOURCE_DIR}/configs/ci_v2.yaml ${CMAKE_SOURCE_DIR}/configs/reference_returns.yaml)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${_sweep_cfgs})
file(READ ${CMAKE_SOURCE_DIR}/configs/ci_v2.yaml SELFMODEL_MAIN_JOB_YAML)
file(READ ${CMAKE_SOURCE_DIR}/configs/reference_returns.yaml SELFMODEL_REFERENCE_YAML)
configure_file(sweep_embedded_configs.hpp.in
               ${CMAKE_CURRENT_BINARY_DIR}/generated/selfmodel/sweep_embedded_configs.hpp @ONLY)
target_include_directories(selfmodel-sweep PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)

# Optional MPI mode (OpenMPI from Debian: libopenmpi-dev, scripts/install-deps.sh).
find_package(MPI COMPONENTS CXX QUIET)
if(MPI_CXX_FOUND)
  add_executable(selfmodel-sweep-mpi selfmodel-sweep-mpi.cpp)
  target_link_libraries(selfmodel-sweep-mpi PRIVATE selfmodel::selfmodel CLI11::CLI11 spdlog::spdlog MPI::MPI_CXX)
  target_compile_options(selfmodel-sweep-mpi PRIVATE ${SELFMODEL_WARNINGS})
  target_include_directories(selfmodel-sweep-mpi PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)
  install(TARGETS selfmodel-sweep-mpi RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
  message(STATUS "selfmodel: MPI found, building selfmodel-sweep-mpi")
else()
  message(STATUS "selfmodel: MPI not found, selfmodel-sweep-mpi is not built")
endif()
