# screwmesh_geom: the kinematics (screw algebra, cylindroids, Bennett linkage, synthesis). Eigen only.
# One concept a file: every .cpp beside this file belongs to the library.
screwmesh_module(geom)
target_link_libraries(screwmesh_geom PUBLIC screwmesh_core Eigen3::Eigen)

# The tessellation is its own module (folder geom/mesh, target screwmesh_mesh, namespace mesh,
# include screwmesh/mesh/): it stays beside the geometry it tessellates, as the design card asks.
add_subdirectory(mesh)
