#include "screwmesh/mesh/rod_mesh.h"

#include <algorithm>
#include <cmath>

#include "length_checks.h"
#include "screwmesh/core/error.h"
#include "screwmesh/mesh/lathe_mesh.h"
#include "screwmesh/geom/vec.h"

namespace screwmesh::mesh {

core::TriangleMesh rod_mesh(const geom::Vec3& a, const geom::Vec3& b, double radius, int segments,
                            double phase) {
  const geom::Vec3 axis = b - a;
  if (!axis.allFinite()) throw core::InputError("b", "must be a finite point at a finite distance from a");
  if (!(axis.norm() > 0.0)) throw core::InputError("b", "must differ from a");
  detail::require_positive_length(radius, "radius");
  if (segments < 3) throw core::InputError("segments", "must be at least 3");
  const double l = axis.norm(), side = 2.0 * M_PI * radius / segments;
  // A ring every side width keeps the side faces near-square. Where a rod crosses another solid
  // at a small angle, the corefinement cuts its faces along long, nearly parallel curves; faces as
  // long as the rod (30-40 mm) then left needles that long and under 1 µm high, whose normals
  // float arithmetic cannot recover (admesh "fixed" them). Short faces bound every cut piece.
  const int spans = std::max(1, int(std::ceil(l / side)));
  std::vector<std::array<double, 2>> profile = {{0, 0}};
  for (int k = 0; k <= spans; ++k) profile.push_back({radius, l * k / spans});
  profile.push_back({0, l});
  return lathe_mesh(a, axis / l, profile, segments, phase);
}

}  // namespace screwmesh::mesh
