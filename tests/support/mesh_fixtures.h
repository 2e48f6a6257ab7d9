#pragma once
// Small meshes built in the mesh tests and benches, with known volume, orientation and topology.
#include <cmath>
#include <map>

#include "screwmesh/mesh/transform_mesh.h"
#include "screwmesh/geom/vec.h"
#include "simple_meshes.h"

namespace screwmesh::test {

using core::TriangleMesh;
using geom::Vec3;

// The axis-aligned box [lo, lo + size] (size > 0 componentwise).
inline TriangleMesh box_at(const Vec3& lo, const Vec3& size) { return box_mesh(lo, lo + size); }

inline TriangleMesh unit_tetrahedron() {
  TriangleMesh m;
  m.vertices = {Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0, 1, 0), Vec3(0, 0, 1)};
  m.triangles = {{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}};
  return m;
}

inline TriangleMesh inverted(TriangleMesh m) {
  for (auto& t : m.triangles) std::swap(t[1], t[2]);
  return m;
}

// a and b as one mesh, without merging vertices.
inline TriangleMesh appended(const TriangleMesh& a, const TriangleMesh& b) { return mesh::append_mesh(a, b); }

// Merges vertices at identical positions.
inline TriangleMesh welded(const TriangleMesh& m) {
  TriangleMesh out;
  std::map<std::array<double, 3>, std::uint32_t> index;
  std::vector<std::uint32_t> remap(m.vertices.size());
  for (std::size_t i = 0; i < m.vertices.size(); ++i) {
    const std::array<double, 3> key{m.vertices[i].x(), m.vertices[i].y(), m.vertices[i].z()};
    auto [it, inserted] = index.emplace(key, static_cast<std::uint32_t>(out.vertices.size()));
    if (inserted) out.vertices.push_back(m.vertices[i]);
    remap[i] = it->second;
  }
  for (auto t : m.triangles) out.triangles.push_back({remap[t[0]], remap[t[1]], remap[t[2]]});
  return out;
}

// A torus of tube radius r about a circle of radius R (z axis), nu × nv quads split in two.
inline TriangleMesh torus_mesh(double R, double r, int nu, int nv) {
  TriangleMesh m;
  for (int i = 0; i < nu; ++i)
    for (int j = 0; j < nv; ++j) {
      const double u = 2 * M_PI * i / nu, v = 2 * M_PI * j / nv;
      m.vertices.emplace_back((R + r * std::cos(v)) * std::cos(u), (R + r * std::cos(v)) * std::sin(u),
                              r * std::sin(v));
    }
  auto id = [&](int i, int j) { return static_cast<std::uint32_t>((i % nu) * nv + j % nv); };
  for (int i = 0; i < nu; ++i)
    for (int j = 0; j < nv; ++j) {
      m.triangles.push_back({id(i, j), id(i + 1, j), id(i + 1, j + 1)});
      m.triangles.push_back({id(i, j), id(i + 1, j + 1), id(i, j + 1)});
    }
  return m;
}

}  // namespace screwmesh::test
