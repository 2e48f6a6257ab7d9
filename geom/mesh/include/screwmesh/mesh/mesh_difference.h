#pragma once
// mesh_difference: a solid with other solids cut out of it (CGAL corefinement; inputs copied).
#include <vector>

#include "screwmesh/core/triangle_mesh.h"

namespace screwmesh::mesh {

// solid minus the union of cutters; all valid closed solids (mm). Throws core::Error (internal) when
// corefinement cannot produce a manifold result.
core::TriangleMesh mesh_difference(const core::TriangleMesh& solid,
                                   const std::vector<core::TriangleMesh>& cutters);

}  // namespace screwmesh::mesh
