#include "screwmesh/mesh/box_mesh.h"

#include <stdexcept>
#include "screwmesh/geom/vec.h"

namespace screwmesh::mesh {

core::TriangleMesh box_mesh(const geom::Vec3& lo, const geom::Vec3& hi) {
  if (!((hi - lo).array() > 0.0).all())
    throw std::invalid_argument("box_mesh: needs lo < hi in every coordinate");
  core::TriangleMesh m;
  // Vertex i has x = hi.x if bit 0 is set, y if bit 1, z if bit 2.
  for (int i = 0; i < 8; ++i)
    m.vertices.emplace_back(i & 1 ? hi.x() : lo.x(), i & 2 ? hi.y() : lo.y(), i & 4 ? hi.z() : lo.z());
  m.triangles = {{0, 2, 3}, {0, 3, 1}, {4, 5, 7}, {4, 7, 6}, {0, 1, 5}, {0, 5, 4},
                 {2, 6, 7}, {2, 7, 3}, {0, 4, 6}, {0, 6, 2}, {1, 3, 7}, {1, 7, 5}};
  return m;
}

core::TriangleMesh box_mesh(const geom::RigidTransform& frame, const geom::Vec3& half_extents) {
  core::TriangleMesh m = box_mesh(-half_extents, half_extents);
  for (auto& v : m.vertices) v = frame.apply_point(v);
  return m;
}

}  // namespace screwmesh::mesh
