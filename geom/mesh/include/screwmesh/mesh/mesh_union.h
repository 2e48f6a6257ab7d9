#pragma once
// mesh_union: the boolean union of closed solids (CGAL corefinement; inputs are copied, not modified).
#include <vector>

#include "screwmesh/core/triangle_mesh.h"

namespace screwmesh::mesh {

// The union of solids: each a valid closed, outward, self-intersection-free triangle mesh (mm).
// Returns one closed mesh bounding the union (disjoint solids stay separate components).
// Throws core::Error (internal) when corefinement cannot produce a manifold result (e.g. an input
// that is not a solid, or inputs touching along a non-manifold edge).
core::TriangleMesh mesh_union(const std::vector<core::TriangleMesh>& solids);
core::TriangleMesh mesh_union(const core::TriangleMesh& a, const core::TriangleMesh& b);

}  // namespace screwmesh::mesh
