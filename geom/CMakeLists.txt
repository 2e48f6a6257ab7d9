# screwmesh_geom: the kinematics (screw algebra, cylindroids, Bennett linkage, synthesis). Eigen only.
# One concept a file: every .cpp beside this file belongs to the library.
file(GLOB SCREWMESH_GEOM_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(screwmesh_geom ${SCREWMESH_GEOM_SOURCES})
add_library(screwmesh::geom ALIAS screwmesh_geom)
target_include_directories(screwmesh_geom PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(screwmesh_geom PUBLIC screwmesh_core Eigen3::Eigen PRIVATE screwmesh_warnings)
target_compile_features(screwmesh_geom PUBLIC cxx_std_20)

# The tessellation is its own module (folder geom/mesh, target screwmesh_mesh, namespace mesh,
# include screwmesh/mesh/): it stays beside the geometry it tessellates, as the design card asks.
add_subdirectory(mesh)
