#include "screwmesh/mesh/sphere_mesh.h"

#include <cmath>

#include "length_checks.h"
#include "screwmesh/core/error.h"
#include "screwmesh/mesh/lathe_mesh.h"
#include "screwmesh/geom/vec.h"

namespace screwmesh::mesh {

core::TriangleMesh sphere_mesh(const geom::Vec3& center, double radius, int segments, const geom::Vec3& pole,
                               double phase) {
  detail::require_positive_length(radius, "radius");
  if (segments < 4 || segments % 2 != 0) throw core::InputError("segments", "must be even and at least 4");
  if (!(std::abs(pole.norm() - 1.0) < 1e-9)) throw core::InputError("pole", "must be a unit vector");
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
