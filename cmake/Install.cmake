# Install rules and an exported package so that other projects can find_package(screwmesh).
include(CMakePackageConfigHelpers)
install(TARGETS screwmesh_core screwmesh_geom screwmesh_warnings EXPORT screwmeshTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(TARGETS screwmesh RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY ${PROJECT_SOURCE_DIR}/core/include/ ${PROJECT_SOURCE_DIR}/geom/include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(EXPORT screwmeshTargets NAMESPACE screwmesh::
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/screwmesh)
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/screwmeshConfig.cmake.in
  ${CMAKE_BINARY_DIR}/screwmeshConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/screwmesh)
write_basic_package_version_file(${CMAKE_BINARY_DIR}/screwmeshConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_BINARY_DIR}/screwmeshConfig.cmake ${CMAKE_BINARY_DIR}/screwmeshConfigVersion.cmake
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/screwmesh)
