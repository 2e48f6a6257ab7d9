# screwmesh_pipeline: one job as typed values — task and options in, the model (parts, scenes,
# motions, typed report) out; output/ writes its files, spec/ maps JSON to and from these structs.
find_package(TBB REQUIRED)  # the model's stages run side by side
screwmesh_module(pipeline)
target_link_libraries(screwmesh_pipeline PUBLIC screwmesh_geom screwmesh_mesh screwmesh_export screwmesh_raytrace
  screwmesh_cad screwmesh_figures PRIVATE TBB::tbb)
