#pragma once
// tetrahedron_solid: the Bennett tetrahedron (the four feet of the common normals of a Bennett
// linkage, Perez Gracia §4.6) as a solid and as an edge frame of fused rods.
#include <array>

#include "screwmesh/core/triangle_mesh.h"
#include "screwmesh/geom/vec.h"

namespace screwmesh::mesh {

// The solid tetrahedron with the given vertices (mm), oriented outward whatever their order.
// Throws core::InputError("vertices[i]", …) for a vertex that is not finite and ("vertices", …)
// when the vertices are (nearly) coplanar: |volume| ≤ 1e-9 · (longest edge)³.
core::TriangleMesh tetrahedron_solid(const std::array<geom::Vec3, 4>& vertices);

// The six edges as rods of rod_radius (mm), fused at the vertices with node spheres of
// tetrahedron_node_radius (mm), tessellated within chordal_error (mm); one valid closed solid of
// genus 3 (CGAL corefinement union). Throws core::InputError naming the argument: "vertices[i]"
// (not finite), "rod_radius" and "chordal_error" (not a finite length > 0), "node_radius_ratio"
// (< 1), and "rod_radius" when an edge is not longer than the radii of its two nodes.
core::TriangleMesh tetrahedron_frame(const std::array<geom::Vec3, 4>& vertices, double rod_radius,
                                     double chordal_error, double node_radius_ratio = 1.35);

// The radius (mm) of the node sphere at vertex i of the frame: node_radius_ratio (≥ 1) × rod
// radius, and at least 1.15 r / sin(φ/2) for the smallest angle φ between two edges at the
// vertex, so that two rods overlap only inside their node.
double tetrahedron_node_radius(const std::array<geom::Vec3, 4>& vertices, int i, double rod_radius,
                               double node_radius_ratio = 1.35);

}  // namespace screwmesh::mesh
