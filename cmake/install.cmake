include(CMakePackageConfigHelpers)
set(SELFMODEL_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/selfmodel)

install(TARGETS selfmodel selfmodel_bullet selfmodel_urdfdom EXPORT selfmodelTargets
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR}
        INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(DIRECTORY include/selfmodel DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(DIRECTORY configs robots DESTINATION ${CMAKE_INSTALL_DATADIR}/selfmodel)
install(EXPORT selfmodelTargets NAMESPACE selfmodel:: DESTINATION ${SELFMODEL_CMAKE_DIR})

configure_package_config_file(cmake/selfmodelConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/selfmodelConfig.cmake INSTALL_DESTINATION ${SELFMODEL_CMAKE_DIR} PATH_VARS CMAKE_INSTALL_DATADIR)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/selfmodelConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/selfmodelConfig.cmake
              ${CMAKE_CURRENT_BINARY_DIR}/selfmodelConfigVersion.cmake
        DESTINATION ${SELFMODEL_CMAKE_DIR})
