# screwmesh_raytrace: the report-figure renderer (Embree 3 + oneTBB, PNG through libpng).
# Public headers speak geom types only; Embree stays inside raytrace/*.cpp and the internal
# headers beside them (which the benchmark includes to replay the renderer's rays).
find_package(embree 3.13 REQUIRED)
find_package(TBB REQUIRED)
find_package(PNG REQUIRED)

file(GLOB SCREWMESH_RAYTRACE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(screwmesh_raytrace ${SCREWMESH_RAYTRACE_SOURCES})
add_library(screwmesh::raytrace ALIAS screwmesh_raytrace)
target_include_directories(screwmesh_raytrace PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(screwmesh_raytrace PUBLIC screwmesh_geom
  PRIVATE embree TBB::tbb PNG::PNG screwmesh_warnings)
# sqrt never sees a negative argument in the shading: without errno, GCC emits a bare sqrtss
# instead of a compare and a call around every one.
set_source_files_properties(integrator.cpp edges.cpp render.cpp PROPERTIES COMPILE_OPTIONS -fno-math-errno)
