#pragma once
// Closed, outward-oriented test solids (cube, icosphere, torus) placed anywhere, and the mesh
// measures the export tests compare: bounding box, closedness (every directed edge once, its
// reverse once), signed volume.
#include <algorithm>
#include <cmath>
#include <map>
#include <numbers>
#include <utility>

#include "simple_meshes.h"  // box_mesh (tests/support, header-only)
#include "screwmesh/core/triangle_mesh.h"
#include "screwmesh/geom/vec.h"

namespace screwmesh::test {

using core::TriangleMesh;
using geom::Vec3;

// An axis-aligned cube of edge `size` centred at c, 12 triangles.
inline TriangleMesh cube(double size, const Vec3& c) {
  return box_mesh(c - Vec3::Constant(size / 2), c + Vec3::Constant(size / 2));
}

// a and b as one mesh, without merging vertices.
inline TriangleMesh appended(TriangleMesh a, const TriangleMesh& b) {
  const auto base = std::uint32_t(a.vertices.size());
  a.vertices.insert(a.vertices.end(), b.vertices.begin(), b.vertices.end());
  for (auto t : b.triangles) a.triangles.push_back({t[0] + base, t[1] + base, t[2] + base});
  return a;
}

// An icosahedron subdivided `levels` times and projected onto the sphere (20·4^levels triangles).
inline TriangleMesh icosphere(double radius, const Vec3& c, int levels) {
  const double t = (1.0 + std::sqrt(5.0)) / 2.0;
  std::vector<Vec3> v = {{-1, t, 0}, {1, t, 0}, {-1, -t, 0}, {1, -t, 0}, {0, -1, t}, {0, 1, t},
                         {0, -1, -t}, {0, 1, -t}, {t, 0, -1}, {t, 0, 1}, {-t, 0, -1}, {-t, 0, 1}};
  for (auto& p : v) p.normalize();
  std::vector<std::array<std::uint32_t, 3>> f = {
      {0, 11, 5}, {0, 5, 1}, {0, 1, 7}, {0, 7, 10}, {0, 10, 11}, {1, 5, 9}, {5, 11, 4},
      {11, 10, 2}, {10, 7, 6}, {7, 1, 8}, {3, 9, 4}, {3, 4, 2}, {3, 2, 6}, {3, 6, 8},
      {3, 8, 9}, {4, 9, 5}, {2, 4, 11}, {6, 2, 10}, {8, 6, 7}, {9, 8, 1}};
  for (int l = 0; l < levels; ++l) {
    std::map<std::pair<std::uint32_t, std::uint32_t>, std::uint32_t> mid;
    auto midpoint = [&](std::uint32_t a, std::uint32_t b) {
      const auto key = std::minmax(a, b);
      auto [it, fresh] = mid.try_emplace(key, std::uint32_t(v.size()));
      if (fresh) v.push_back((v[a] + v[b]).normalized());
      return it->second;
    };
    std::vector<std::array<std::uint32_t, 3>> g;
    for (const auto& [a, b, c2] : f) {
      const auto ab = midpoint(a, b), bc = midpoint(b, c2), ca = midpoint(c2, a);
      g.insert(g.end(), {{a, ab, ca}, {b, bc, ab}, {c2, ca, bc}, {ab, bc, ca}});
    }
    f = std::move(g);
  }
  TriangleMesh m;
  for (const auto& p : v) m.vertices.push_back(c + radius * p);
  m.triangles = std::move(f);
  return m;
}

// A torus about the z axis through c: tube radius r around a circle of radius R, nu × nv quads.
inline TriangleMesh torus(double R, double r, const Vec3& c, int nu, int nv) {
  TriangleMesh m;
  for (int i = 0; i < nu; ++i)
    for (int j = 0; j < nv; ++j) {
      const double u = 2 * std::numbers::pi * i / nu, w = 2 * std::numbers::pi * j / nv;
      m.vertices.push_back(c + Vec3((R + r * std::cos(w)) * std::cos(u), (R + r * std::cos(w)) * std::sin(u),
                                    r * std::sin(w)));
    }
  auto id = [&](int i, int j) { return std::uint32_t((i % nu) * nv + j % nv); };
  for (int i = 0; i < nu; ++i)
    for (int j = 0; j < nv; ++j) {
      m.triangles.push_back({id(i, j), id(i + 1, j), id(i + 1, j + 1)});
      m.triangles.push_back({id(i, j), id(i + 1, j + 1), id(i, j + 1)});
    }
  return m;
}

struct Box {
  Vec3 lo = Vec3::Constant(INFINITY), hi = Vec3::Constant(-INFINITY);
};

inline Box bounding_box(const TriangleMesh& m) {
  Box b;
  for (const auto& t : m.triangles)
    for (auto i : t) {
      b.lo = b.lo.cwiseMin(m.vertices[i]);
      b.hi = b.hi.cwiseMax(m.vertices[i]);
    }
  return b;
}

// Largest coordinate difference between two boxes, relative to the larger box's extent.
inline double box_distance(const Box& a, const Box& b) {
  const double size = std::max((a.hi - a.lo).maxCoeff(), (b.hi - b.lo).maxCoeff());
  return std::max((a.lo - b.lo).cwiseAbs().maxCoeff(), (a.hi - b.hi).cwiseAbs().maxCoeff()) / size;
}

// Closed and consistently oriented: every directed edge appears once and its reverse once.
inline bool closed_and_oriented(const TriangleMesh& m) {
  std::map<std::pair<std::uint32_t, std::uint32_t>, int> directed;
  for (const auto& t : m.triangles)
    for (int k = 0; k < 3; ++k)
      if (++directed[{t[k], t[(k + 1) % 3]}] > 1) return false;
  for (const auto& [e, n] : directed)
    if (!directed.contains({e.second, e.first})) return false;
  return !m.triangles.empty();
}

// Signed volume (divergence theorem); positive for an outward-oriented closed mesh.
inline double signed_volume(const TriangleMesh& m) {
  double v = 0;
  for (const auto& t : m.triangles)
    v += m.vertices[t[0]].dot(m.vertices[t[1]].cross(m.vertices[t[2]])) / 6.0;
  return v;
}

}  // namespace screwmesh::test
