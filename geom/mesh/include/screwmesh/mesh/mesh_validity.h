#pragma once
// mesh_validity: what a slicer and a renderer need of a printable solid, measured on a TriangleMesh.
#include <cstddef>

#include "screwmesh/core/triangle_mesh.h"

namespace screwmesh::mesh {

// The validity report of one triangle mesh. Counts are over the triangles and the vertices that
// triangles reference (unreferenced vertices are ignored).
struct MeshValidity {
  std::size_t triangles = 0;
  std::size_t vertices = 0;          // referenced vertices
  std::size_t bad_indices = 0;       // triangles with an index out of range (nothing else is checked then)
  std::size_t non_finite_vertices = 0;  // NaN or infinite coordinates (nothing else is checked then)
  std::size_t degenerate_faces = 0;  // a repeated vertex, or three collinear points (exact predicate)
  std::size_t boundary_edges = 0;    // edges with one incident triangle
  std::size_t non_manifold_edges = 0;     // edges with three or more incident triangles
  std::size_t non_manifold_vertices = 0;  // vertices whose triangles form more than one fan
  std::size_t misoriented_edges = 0;      // two triangles traversing a shared edge the same way
  bool closed = false;               // no boundary edge
  bool manifold = false;             // 2-manifold at every edge and every vertex
  bool oriented = false;             // neighbouring triangles agree on orientation
  bool outward = false;              // closed, oriented, and normals point out of the bounded volume
  bool self_intersecting = false;    // two distinct triangles meet other than at shared vertices/edges
  double volume = 0.0;               // signed enclosed volume (mm³): Σ p0·(p1×p2)/6
  std::size_t components = 0;        // connected components (triangles sharing a vertex)
  int genus = -1;                    // Σ over components of (2 − χ)/2; −1 unless closed and manifold
  // closed && manifold && outward && !self_intersecting && volume > 0 && no degenerate face.
  bool valid = false;
};

// Checks mesh (vertices in mm). Self-intersections use CGAL's exact predicates
// (Polygon_mesh_processing::does_self_intersect); the orientation of nested shells uses
// Polygon_mesh_processing::does_bound_a_volume. Cost: O(n log n); ~0.3 s for 200k triangles.
MeshValidity check_mesh(const core::TriangleMesh& mesh);

}  // namespace screwmesh::mesh
