#include "screwmesh/mesh/sphere_mesh.h"

#include <cmath>
#include <stdexcept>

#include "screwmesh/mesh/lathe_mesh.h"

namespace screwmesh::mesh {

geom::TriangleMesh sphere_mesh(const geom::Vec3& center, double radius, int segments) {
  if (!(radius > 0.0) || segments < 4 || segments % 2 != 0)
    throw std::invalid_argument("sphere_mesh: needs radius > 0 and an even segments >= 4");
  // A meridian from the south pole to the north pole, segments / 2 bands of equal latitude step.
  const int bands = segments / 2;
  std::vector<std::array<double, 2>> meridian;
  for (int k = 0; k <= bands; ++k) {
    const double theta = -M_PI / 2 + M_PI * k / bands;
    meridian.push_back({k == 0 || k == bands ? 0.0 : radius * std::cos(theta), radius * std::sin(theta)});
  }
  return lathe_mesh(center, geom::Vec3::UnitZ(), meridian, segments);
}

}  // namespace screwmesh::mesh
