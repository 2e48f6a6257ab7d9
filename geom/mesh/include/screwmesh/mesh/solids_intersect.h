#pragma once
// solids_intersect: whether two solids share interior or surface points (exact predicates).
#include "screwmesh/core/triangle_mesh.h"

namespace screwmesh::mesh {

// True when the surfaces of a and b meet or one solid contains the other (CGAL
// Polygon_mesh_processing::do_intersect with volume tests). Both must be closed oriented
// 2-manifolds (check_mesh(·).valid); otherwise the answer is true, so that no collision is missed.
bool solids_intersect(const core::TriangleMesh& a, const core::TriangleMesh& b);

}  // namespace screwmesh::mesh
