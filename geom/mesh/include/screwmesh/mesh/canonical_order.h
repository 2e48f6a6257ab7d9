#pragma once
// canonical_order: a mesh's vertices and triangles in an order that depends on its geometry alone.
#include "screwmesh/core/triangle_mesh.h"

namespace screwmesh::mesh {

// The same surface with its vertices sorted by position (x, then y, then z; equal positions keep
// their order) and its triangles, each turned to start at its smallest new index (orientation
// kept), sorted by their indices. CGAL's corefinement hands back the triangles of a union in an
// order that follows the addresses of its internal boxes and meshes (heap and stack layout: it
// differed between two runs of one spec in one batch); this order makes the same solid the
// same bytes in every file.
core::TriangleMesh canonical_order(const core::TriangleMesh& mesh);

}  // namespace screwmesh::mesh
