# screwmesh_raytrace: the report-figure renderer (Embree 3 + oneTBB, PNG through libpng).
# Public headers speak geom types only; Embree stays inside raytrace/*.cpp and the internal
# headers beside them (which the benchmark includes to replay the renderer's rays).
find_package(embree 3.13 REQUIRED)
find_package(TBB REQUIRED)
find_package(PNG REQUIRED)

screwmesh_module(raytrace)
target_link_libraries(screwmesh_raytrace PUBLIC screwmesh_geom
  PRIVATE embree TBB::tbb PNG::PNG)
# sqrt never sees a negative argument in the shading: without errno, GCC emits a bare sqrtss
# instead of a compare and a call around every one.
set_source_files_properties(integrator.cpp edges.cpp render.cpp PROPERTIES COMPILE_OPTIONS -fno-math-errno)
