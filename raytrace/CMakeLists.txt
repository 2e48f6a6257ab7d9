# screwmesh_raytrace: the report-figure renderer (Embree 3 + oneTBB, PNG through libpng, text
# and PDF / SVG pages through Cairo and Pango).
# Public headers speak geom types only; Embree stays inside raytrace/*.cpp and the internal
# headers beside them (which the benchmark includes to replay the renderer's rays).
find_package(embree 3.13 REQUIRED)
find_package(TBB REQUIRED)
find_package(PNG REQUIRED)
# Labels, legends and PDF / SVG pages: Cairo with Pango (pangocairo pulls cairo), Debian's.
find_package(PkgConfig REQUIRED)
pkg_check_modules(PANGOCAIRO REQUIRED IMPORTED_TARGET pangocairo cairo-pdf cairo-svg)

screwmesh_module(raytrace)
target_link_libraries(screwmesh_raytrace PUBLIC screwmesh_geom
  PRIVATE embree TBB::tbb PNG::PNG PkgConfig::PANGOCAIRO)
# sqrt never sees a negative argument in the shading: without errno, GCC emits a bare sqrtss
# instead of a compare and a call around every one. Nothing here reads the floating-point
# exception flags: without trapping math GCC may compute both sides of a select, which is what
# turns the integrator's loops over packet lanes into vector code. Neither changes a value.
set_source_files_properties(integrator.cpp edges.cpp render.cpp PROPERTIES COMPILE_OPTIONS
  "-fno-math-errno;-fno-trapping-math")
