# screwmesh_pipeline: one job as typed values — task and options in; model, mesh files and figures
# out. The command line (cli/) only maps JSON to and from these structs.
find_package(TBB REQUIRED)  # the checks of a job's solids run in parallel, export beside figures
file(GLOB SCREWMESH_PIPELINE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(screwmesh_pipeline ${SCREWMESH_PIPELINE_SOURCES})
add_library(screwmesh::pipeline ALIAS screwmesh_pipeline)
target_include_directories(screwmesh_pipeline PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(screwmesh_pipeline PUBLIC screwmesh_geom screwmesh_mesh screwmesh_export screwmesh_raytrace
  PRIVATE TBB::tbb screwmesh_warnings)
if(TARGET screwmesh_figures)
  target_link_libraries(screwmesh_pipeline PUBLIC screwmesh_figures)
endif()
