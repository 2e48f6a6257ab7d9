# screwmesh_mesh: tessellation and mesh validity, the only library that includes CGAL. Its public
# headers (include/screwmesh/mesh/) speak core::TriangleMesh only; CGAL stays inside the .cpp files.
find_package(CGAL 5.5 REQUIRED)
find_package(TBB REQUIRED)  # the collision sweep's samples run in parallel
set(CGAL_DO_NOT_WARN_ABOUT_CMAKE_BUILD_TYPE TRUE)
screwmesh_module(mesh)
target_link_libraries(screwmesh_mesh PUBLIC screwmesh_geom PRIVATE CGAL::CGAL TBB::tbb)
