#include "screwmesh/mesh/sphere_mesh.h"

#include <cmath>
#include <stdexcept>

namespace screwmesh::mesh {

geom::TriangleMesh sphere_mesh(const geom::Vec3& center, double radius, int segments) {
  if (!(radius > 0.0) || segments < 4 || segments % 2 != 0)
    throw std::invalid_argument("sphere_mesh: needs radius > 0 and an even segments >= 4");
  const auto n = static_cast<std::uint32_t>(segments), bands = n / 2;
  geom::TriangleMesh m;
  // Vertex layout: south pole 0, rings 1 … bands − 1 of n vertices each, north pole last.
  m.vertices.push_back(center - radius * geom::Vec3::UnitZ());
  for (std::uint32_t k = 1; k < bands; ++k) {
    const double theta = -M_PI / 2 + M_PI * k / bands;  // latitude
    for (std::uint32_t i = 0; i < n; ++i) {
      const double phi = 2.0 * M_PI * i / n;
      m.vertices.push_back(center + radius * geom::Vec3(std::cos(theta) * std::cos(phi),
                                                        std::cos(theta) * std::sin(phi),
                                                        std::sin(theta)));
    }
  }
  const auto north = static_cast<std::uint32_t>(m.vertices.size());
  m.vertices.push_back(center + radius * geom::Vec3::UnitZ());
  auto ring = [n](std::uint32_t k, std::uint32_t i) { return 1 + (k - 1) * n + i % n; };
  for (std::uint32_t i = 0; i < n; ++i) {
    m.triangles.push_back({0, ring(1, i + 1), ring(1, i)});
    for (std::uint32_t k = 1; k + 1 < bands; ++k) {
      m.triangles.push_back({ring(k, i), ring(k, i + 1), ring(k + 1, i + 1)});
      m.triangles.push_back({ring(k, i), ring(k + 1, i + 1), ring(k + 1, i)});
    }
    m.triangles.push_back({north, ring(bands - 1, i), ring(bands - 1, i + 1)});
  }
  return m;
}

}  // namespace screwmesh::mesh
