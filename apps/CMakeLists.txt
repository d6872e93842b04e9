# Each apps/selfmodel-*.cpp is one command-line program. They stay tiny: parse flags, load the
# config, call one library entry point, write results. Shared flag handling is in app_common.
file(GLOB SELFMODEL_APP_SRCS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/selfmodel-*.cpp)
foreach(src ${SELFMODEL_APP_SRCS})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  # spdlog: app_common.hpp installs it as the library's log sink (the library keeps it private).
  target_link_libraries(${name} PRIVATE selfmodel::selfmodel CLI11::CLI11 spdlog::spdlog)
  target_compile_options(${name} PRIVATE ${SELFMODEL_WARNINGS})
  install(TARGETS ${name} RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
endforeach()
