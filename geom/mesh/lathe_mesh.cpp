#include "screwmesh/mesh/lathe_mesh.h"

#include <cmath>
#include <string>

#include "screwmesh/core/error.h"
#include "screwmesh/geom/vec.h"

namespace screwmesh::mesh {

core::TriangleMesh lathe_mesh(const geom::Vec3& origin, const geom::Vec3& axis,
                              const std::vector<std::array<double, 2>>& profile, int segments, double phase) {
  const std::size_t np = profile.size();
  if (std::abs(axis.norm() - 1) > 1e-9) throw core::InputError("axis", "must be a unit vector");
  if (np < 3) throw core::InputError("profile", "needs at least 3 points");
  if (segments < 3) throw core::InputError("segments", "must be at least 3");
  const bool capped = profile.front()[0] == 0.0;
  if (capped != (profile.back()[0] == 0.0))
    throw core::InputError("profile", "must touch the axis (r = 0) at both ends or at neither");
  for (std::size_t k = 0; k < np; ++k) {
    const bool end = k == 0 || k + 1 == np;
    if (!(profile[k][0] > 0.0) && !(capped && end))
      throw core::InputError(core::element("profile", k), "radius must be > 0 away from the poles");
  }
  const geom::Vec3 u = geom::any_perpendicular(axis), v = axis.cross(u);
  const auto n = static_cast<std::uint32_t>(segments);
  core::TriangleMesh m;
  std::vector<std::uint32_t> first(np);  // first vertex of each profile point's ring (or its pole)
  for (std::size_t k = 0; k < np; ++k) {
    first[k] = static_cast<std::uint32_t>(m.vertices.size());
    const geom::Vec3 c = origin + profile[k][1] * axis;
    if (profile[k][0] == 0.0) {
      m.vertices.push_back(c);
      continue;
    }
    for (std::uint32_t i = 0; i < n; ++i) {
      const double phi = phase + 2.0 * M_PI * i / n;
      m.vertices.push_back(c + profile[k][0] * (std::cos(phi) * u + std::sin(phi) * v));
    }
  }
  auto at = [&](std::size_t k, std::uint32_t i) { return profile[k][0] == 0.0 ? first[k] : first[k] + i % n; };
  const std::size_t spans = capped ? np - 1 : np;
  for (std::size_t k = 0; k < spans; ++k) {
    const std::size_t l = (k + 1) % np;
    for (std::uint32_t i = 0; i < n; ++i) {
      // (u, v, axis) is right-handed: a counter-clockwise profile sweeps an outward surface.
      const std::uint32_t a = at(k, i), b = at(k, i + 1), c = at(l, i + 1), d = at(l, i);
      if (profile[k][0] == 0.0) {
        m.triangles.push_back({a, c, d});
      } else if (profile[l][0] == 0.0) {
        m.triangles.push_back({a, b, c});
      } else {
        m.triangles.push_back({a, b, c});
        m.triangles.push_back({a, c, d});
      }
    }
  }
  return m;
}

}  // namespace screwmesh::mesh
