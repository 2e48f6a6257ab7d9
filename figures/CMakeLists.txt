# screwmesh_figures: the papers' lost figures as presets over the renderer — raytrace::Figure
# values (the lines the papers draw, view and colours around the caller's meshes) — the palette
# the presets and the run's exported parts share, and the papers' example data. Meshes come in
# as core::TriangleMesh: figures links neither CGAL (the mesh module) nor Embree.
screwmesh_module(figures)
target_link_libraries(screwmesh_figures PUBLIC screwmesh_raytrace screwmesh_geom)
