#pragma once
// convex_hull: the convex hull of a mesh's vertices, as a closed outward triangle mesh.
#include "screwmesh/core/triangle_mesh.h"

namespace screwmesh::mesh {

// The convex hull of the vertices of mesh (mm), triangulated, counter-clockwise seen from
// outside (CGAL convex_hull_3, exact predicates). Coplanar hull facets come as several
// triangles; merge them by plane when a facet is wanted whole. Empty when the points span less
// than a volume (fewer than four points off one plane).
core::TriangleMesh convex_hull(const core::TriangleMesh& mesh);

}  // namespace screwmesh::mesh
