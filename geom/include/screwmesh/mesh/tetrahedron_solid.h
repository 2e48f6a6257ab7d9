#pragma once
// tetrahedron_solid: the Bennett tetrahedron (the four feet of the common normals of a Bennett
// linkage, Perez Gracia §4.6) as a solid and as an edge frame of fused rods.
#include <array>

#include "screwmesh/geom/triangle_mesh.h"

namespace screwmesh::mesh {

// The solid tetrahedron with the given vertices (mm), oriented outward whatever their order.
// Throws geom::InputError("tetrahedron", …) when the vertices are (nearly) coplanar:
// |volume| ≤ 1e-9 · (longest edge)³.
geom::TriangleMesh tetrahedron_solid(const std::array<geom::Vec3, 4>& vertices);

// The six edges as rods of rod_radius (mm), fused at the vertices with spheres of
// node_radius_ratio × rod_radius (≥ 1, so that rod ends lie inside them), tessellated within
// chordal_error (mm); one valid closed solid of genus 3 (CGAL corefinement union).
// Throws geom::InputError("tetrahedron", …) when an edge is not longer than two node radii.
geom::TriangleMesh tetrahedron_frame(const std::array<geom::Vec3, 4>& vertices, double rod_radius,
                                     double chordal_error, double node_radius_ratio = 1.35);

}  // namespace screwmesh::mesh
