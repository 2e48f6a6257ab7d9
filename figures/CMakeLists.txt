# screwmesh_figures: the papers' lost figures as presets over the renderer — raytrace::Figure
# values (the lines the papers draw, view and colours around the caller's meshes) — the palette
# the presets and the run's exported parts share, and the papers' example data. Meshes come in
# as core::TriangleMesh: figures links neither CGAL (the mesh module) nor Embree.
file(GLOB SCREWMESH_FIGURES_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(screwmesh_figures ${SCREWMESH_FIGURES_SOURCES})
add_library(screwmesh::figures ALIAS screwmesh_figures)
target_include_directories(screwmesh_figures PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(screwmesh_figures PUBLIC screwmesh_raytrace screwmesh_geom
  PRIVATE screwmesh_warnings)
