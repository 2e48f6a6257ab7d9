#include "screwmesh/mesh/rod_mesh.h"

#include <cmath>
#include <stdexcept>

namespace screwmesh::mesh {

geom::TriangleMesh rod_mesh(const geom::Vec3& a, const geom::Vec3& b, double radius, int segments,
                            double phase) {
  const geom::Vec3 axis = b - a;
  if (!(axis.norm() > 0.0) || !(radius > 0.0) || segments < 3 || !axis.allFinite())
    throw std::invalid_argument("rod_mesh: needs a != b, radius > 0 and at least 3 segments");
  const geom::Vec3 w = axis.normalized();
  const geom::Vec3 u = geom::any_perpendicular(w), v = w.cross(u);
  const auto n = static_cast<std::uint32_t>(segments);
  geom::TriangleMesh m;
  m.vertices.reserve(2 * n + 2);
  for (std::uint32_t i = 0; i < n; ++i) {
    const double phi = phase + 2.0 * M_PI * i / n;
    const geom::Vec3 r = radius * (std::cos(phi) * u + std::sin(phi) * v);
    m.vertices.push_back(a + r);  // ring at a: index i
    m.vertices.push_back(b + r);  // ring at b: index i + 1 ... interleaved as 2i, 2i + 1
  }
  const std::uint32_t ca = 2 * n, cb = 2 * n + 1;
  m.vertices.push_back(a);
  m.vertices.push_back(b);
  m.triangles.reserve(4 * n);
  for (std::uint32_t i = 0; i < n; ++i) {
    const std::uint32_t j = (i + 1) % n;
    const std::uint32_t ai = 2 * i, bi = 2 * i + 1, aj = 2 * j, bj = 2 * j + 1;
    // (u, v, w) is right-handed, so the ring runs counter-clockwise seen from b's side.
    m.triangles.push_back({ai, aj, bj});
    m.triangles.push_back({ai, bj, bi});
    m.triangles.push_back({cb, bi, bj});
    m.triangles.push_back({ca, aj, ai});
  }
  return m;
}

}  // namespace screwmesh::mesh
