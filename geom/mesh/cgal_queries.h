#pragma once
// Private to screwmesh_mesh: the exact-predicate queries that need CGAL, behind a CGAL-free
// interface so that only cgal_queries.cpp pays CGAL's compile cost.
#include <array>
#include <cstddef>
#include <vector>

#include "screwmesh/core/triangle_mesh.h"

namespace screwmesh::mesh::detail {

// Triangles whose three points are collinear (exact predicate); indices must be in range.
std::size_t count_collinear_faces(const core::TriangleMesh& mesh);

// Whether two distinct triangles of mesh intersect other than along the vertices and edges they
// share. combinatorial_manifold: the caller checked that the triangles form an oriented 2-manifold
// (then the mesh is built directly; otherwise as a polygon soup with non-manifold vertices split,
// so that triangles meeting at a non-manifold vertex or edge count as intersecting).
// Faces with a repeated vertex index are ignored; collinear faces are not reported as intersections.
bool self_intersects(const core::TriangleMesh& mesh, bool combinatorial_manifold);

// Whether a closed, oriented, self-intersection-free manifold mesh bounds a volume with its
// normals pointing out (nested shells alternate orientation); CGAL PMP::does_bound_a_volume.
bool bounds_a_volume(const core::TriangleMesh& mesh);

// The pairs (i, j), i < j, of solids that intersect: their surfaces cross or one lies inside the
// other (CGAL PMP::do_intersect with volume tests); each mesh is built once. A mesh that is not a
// closed manifold intersects everything, so that no collision is missed.
std::vector<std::array<int, 2>> intersecting_pairs(const std::vector<core::TriangleMesh>& solids);

}  // namespace screwmesh::mesh::detail
