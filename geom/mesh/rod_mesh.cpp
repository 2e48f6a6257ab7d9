#include "screwmesh/mesh/rod_mesh.h"

#include <stdexcept>

#include "screwmesh/mesh/lathe_mesh.h"

namespace screwmesh::mesh {

geom::TriangleMesh rod_mesh(const geom::Vec3& a, const geom::Vec3& b, double radius, int segments,
                            double phase) {
  const geom::Vec3 axis = b - a;
  if (!(axis.norm() > 0.0) || !(radius > 0.0) || segments < 3 || !axis.allFinite())
    throw std::invalid_argument("rod_mesh: needs a != b, radius > 0 and at least 3 segments");
  const double l = axis.norm();
  return lathe_mesh(a, axis / l, {{0, 0}, {radius, 0}, {radius, l}, {0, l}}, segments, phase);
}

}  // namespace screwmesh::mesh
