#include "screwmesh/mesh/sphere_mesh.h"

#include <cmath>
#include <stdexcept>

#include "screwmesh/mesh/lathe_mesh.h"
#include "screwmesh/geom/vec.h"

namespace screwmesh::mesh {

core::TriangleMesh sphere_mesh(const geom::Vec3& center, double radius, int segments, const geom::Vec3& pole,
                               double phase) {
  if (!(radius > 0.0) || segments < 4 || segments % 2 != 0)
    throw std::invalid_argument("sphere_mesh: needs radius > 0 and an even segments >= 4");
  if (!(std::abs(pole.norm() - 1.0) < 1e-9)) throw std::invalid_argument("sphere_mesh: pole must be a unit vector");
  // A meridian from the south pole to the north pole, segments / 2 bands of equal latitude step.
  const int bands = segments / 2;
  std::vector<std::array<double, 2>> meridian;
  for (int k = 0; k <= bands; ++k) {
    const double theta = -M_PI / 2 + M_PI * k / bands;
    meridian.push_back({k == 0 || k == bands ? 0.0 : radius * std::cos(theta), radius * std::sin(theta)});
  }
  return lathe_mesh(center, pole, meridian, segments, phase);
}

}  // namespace screwmesh::mesh
