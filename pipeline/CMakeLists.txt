# screwmesh_pipeline: one job as typed values — task and options in; model, mesh files and figures
# out. The command line (cli/) only maps JSON to and from these structs.
find_package(TBB REQUIRED)  # the checks of a job's solids run in parallel, export beside figures
screwmesh_module(pipeline)
target_link_libraries(screwmesh_pipeline PUBLIC screwmesh_geom screwmesh_mesh screwmesh_export screwmesh_raytrace
  screwmesh_cad PRIVATE TBB::tbb)
if(TARGET screwmesh_figures)
  target_link_libraries(screwmesh_pipeline PUBLIC screwmesh_figures)
endif()
