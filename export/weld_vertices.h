#pragma once
// Private to screwmesh_export: a mesh read from a file, its exactly coincident vertices made one.
#include "screwmesh/core/triangle_mesh.h"

namespace screwmesh::export_ {

// mesh with vertices at exactly the same position merged (−0 and +0 alike) and the vertices no
// triangle uses dropped, in first-use order; triangles keep their order. Indices must be in range.
core::TriangleMesh weld_vertices(const core::TriangleMesh& mesh);

}  // namespace screwmesh::export_
