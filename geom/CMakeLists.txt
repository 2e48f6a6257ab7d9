# screwmesh_geom: the kinematics (screw algebra, cylindroids, Bennett linkage, synthesis). Eigen only.
# One concept a file: every .cpp beside this file belongs to the library.
file(GLOB SCREWMESH_GEOM_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(screwmesh_geom ${SCREWMESH_GEOM_SOURCES})
add_library(screwmesh::geom ALIAS screwmesh_geom)
target_include_directories(screwmesh_geom PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(screwmesh_geom PUBLIC Eigen3::Eigen PRIVATE screwmesh_warnings)
target_compile_features(screwmesh_geom PUBLIC cxx_std_20)

# screwmesh_mesh: tessellation and mesh validity, the only library that includes CGAL. Its public
# headers (include/screwmesh/mesh/) speak TriangleMesh only; CGAL stays inside geom/mesh/*.cpp.
file(GLOB SCREWMESH_MESH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/mesh/*.cpp)
if(SCREWMESH_MESH_SOURCES)
  find_package(CGAL 5.5 REQUIRED)
  find_package(TBB REQUIRED)  # the collision sweep's samples run in parallel
  set(CGAL_DO_NOT_WARN_ABOUT_CMAKE_BUILD_TYPE TRUE)
  add_library(screwmesh_mesh ${SCREWMESH_MESH_SOURCES})
  add_library(screwmesh::mesh ALIAS screwmesh_mesh)
  target_include_directories(screwmesh_mesh PUBLIC
    $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
    $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
  target_link_libraries(screwmesh_mesh PUBLIC screwmesh_geom PRIVATE CGAL::CGAL TBB::tbb screwmesh_warnings)
endif()
