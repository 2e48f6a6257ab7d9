#pragma once
// transform_mesh: a mesh moved by a rigid displacement (orientation is kept, det R = +1).
#include "screwmesh/geom/rigid_transform.h"
#include "screwmesh/core/triangle_mesh.h"

namespace screwmesh::mesh {

// Every vertex x of mesh mapped to R x + t; triangles unchanged.
inline core::TriangleMesh transform_mesh(core::TriangleMesh mesh, const geom::RigidTransform& d) {
  for (auto& v : mesh.vertices) v = d.apply_point(v);
  return mesh;
}

// b's triangles and vertices after a's, without merging vertices (disjoint solids as one mesh).
inline core::TriangleMesh append_mesh(core::TriangleMesh a, const core::TriangleMesh& b) {
  const auto base = static_cast<std::uint32_t>(a.vertices.size());
  a.vertices.insert(a.vertices.end(), b.vertices.begin(), b.vertices.end());
  for (auto t : b.triangles) a.triangles.push_back({t[0] + base, t[1] + base, t[2] + base});
  return a;
}

}  // namespace screwmesh::mesh
