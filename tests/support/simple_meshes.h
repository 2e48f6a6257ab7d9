#pragma once
// Small meshes for the tests and benchmarks: an axis-aligned box (the one box of every suite) and
// a UV sphere, both closed and counter-clockwise seen from outside, and an open grid over a
// parametrised surface.
#include <cmath>

#include "screwmesh/core/triangle_mesh.h"
#include "screwmesh/geom/vec.h"

namespace screwmesh::test {

// The box [lo, hi] (lo < hi componentwise): 8 vertices, 12 triangles.
inline core::TriangleMesh box_mesh(const geom::Vec3& lo, const geom::Vec3& hi) {
  core::TriangleMesh m;
  for (int i = 0; i < 8; ++i)
    m.vertices.emplace_back(i & 1 ? hi.x() : lo.x(), i & 2 ? hi.y() : lo.y(), i & 4 ? hi.z() : lo.z());
  // Two triangles a face, outward.
  const int faces[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4},
                           {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
  for (const auto& f : faces) {
    m.triangles.push_back({std::uint32_t(f[0]), std::uint32_t(f[1]), std::uint32_t(f[2])});
    m.triangles.push_back({std::uint32_t(f[0]), std::uint32_t(f[2]), std::uint32_t(f[3])});
  }
  return m;
}

inline core::TriangleMesh sphere_mesh(const geom::Vec3& c, double r, int rings = 24, int sectors = 48) {
  core::TriangleMesh m;
  m.vertices.push_back(c + r * geom::Vec3::UnitZ());
  for (int i = 1; i < rings; ++i) {
    const double th = M_PI * i / rings;
    for (int j = 0; j < sectors; ++j) {
      const double ph = 2 * M_PI * j / sectors;
      m.vertices.push_back(c + r * geom::Vec3(std::sin(th) * std::cos(ph), std::sin(th) * std::sin(ph), std::cos(th)));
    }
  }
  m.vertices.push_back(c - r * geom::Vec3::UnitZ());
  const auto ring = [&](int i, int j) { return std::uint32_t(1 + (i - 1) * sectors + (j % sectors)); };
  const std::uint32_t south = std::uint32_t(m.vertices.size() - 1);
  for (int j = 0; j < sectors; ++j) {
    m.triangles.push_back({0, ring(1, j), ring(1, j + 1)});
    for (int i = 1; i + 1 < rings; ++i) {
      m.triangles.push_back({ring(i, j), ring(i + 1, j), ring(i + 1, j + 1)});
      m.triangles.push_back({ring(i, j), ring(i + 1, j + 1), ring(i, j + 1)});
    }
    m.triangles.push_back({ring(rings - 1, j), south, ring(rings - 1, j + 1)});
  }
  return m;
}

// The (nu + 1) × (nv + 1) grid of point(i, j), i ∈ [0, nu], j ∈ [0, nv], two triangles a cell:
// a plain open mesh of a parametrised surface (what the mesh module would hand over, unchecked).
template <class Point>
core::TriangleMesh grid_mesh(int nu, int nv, Point point) {
  core::TriangleMesh m;
  for (int i = 0; i <= nu; ++i)
    for (int j = 0; j <= nv; ++j) m.vertices.push_back(point(i, j));
  const auto id = [&](int i, int j) { return std::uint32_t(i * (nv + 1) + j); };
  for (int i = 0; i < nu; ++i)
    for (int j = 0; j < nv; ++j) {
      m.triangles.push_back({id(i, j), id(i + 1, j), id(i + 1, j + 1)});
      m.triangles.push_back({id(i, j), id(i + 1, j + 1), id(i, j + 1)});
    }
  return m;
}

}  // namespace screwmesh::test
