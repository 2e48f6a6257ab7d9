#include "crease_vertices.h"

#include <cmath>
#include <numbers>
#include <utility>

#include "float_precision.h"
#include "screwmesh/geom/vec.h"

namespace screwmesh::export_ {
namespace {

using geom::Vec3;

std::array<float, 3> to_float(const Vec3& v) { return {float(v.x()), float(v.y()), float(v.z())}; }

// Per face its unit normal and its corner angles, from the corners as stored.
struct FaceGeometry {
  std::vector<Vec3> normal;
  std::vector<std::array<double, 3>> angle;
};

FaceGeometry face_geometry(const core::TriangleMesh& m, double scale) {
  FaceGeometry g{std::vector<Vec3>(m.triangles.size()), std::vector<std::array<double, 3>>(m.triangles.size())};
  for (std::size_t t = 0; t < m.triangles.size(); ++t) {
    Vec3 p[3];
    for (int k = 0; k < 3; ++k) p[k] = stored_as_float(m.vertices[m.triangles[t][k]], scale);
    g.normal[t] = (p[1] - p[0]).cross(p[2] - p[0]).normalized();
    for (int k = 0; k < 3; ++k) {
      const Vec3 e1 = p[(k + 1) % 3] - p[k], e2 = p[(k + 2) % 3] - p[k];
      g.angle[t][k] = std::atan2(e1.cross(e2).norm(), e1.dot(e2));
    }
  }
  return g;
}

// The corners around each vertex (3 t + k), in compressed rows: corners[start[v] .. start[v + 1]).
struct VertexCorners {
  std::vector<std::uint32_t> start, corners;
};

VertexCorners vertex_corners(const core::TriangleMesh& m) {
  VertexCorners vc{std::vector<std::uint32_t>(m.vertices.size() + 1, 0), std::vector<std::uint32_t>(3 * m.triangles.size())};
  for (const auto& t : m.triangles)
    for (std::uint32_t v : t) ++vc.start[v + 1];
  for (std::size_t v = 0; v < m.vertices.size(); ++v) vc.start[v + 1] += vc.start[v];
  std::vector<std::uint32_t> fill(vc.start.begin(), vc.start.end() - 1);
  for (std::size_t t = 0; t < m.triangles.size(); ++t)
    for (int k = 0; k < 3; ++k) vc.corners[fill[m.triangles[t][k]]++] = std::uint32_t(3 * t + k);
  return vc;
}

}  // namespace

CreaseVertices crease_vertices(const core::TriangleMesh& m, double scale) {
  const double cos_crease = std::cos(kCreaseAngleDeg * std::numbers::pi / 180.0);
  const FaceGeometry g = face_geometry(m, scale);
  const VertexCorners vc = vertex_corners(m);
  CreaseVertices out;
  out.triangles.resize(m.triangles.size());
  std::vector<std::vector<std::pair<std::array<float, 3>, std::uint32_t>>> made(m.vertices.size());
  for (std::size_t t = 0; t < m.triangles.size(); ++t) {
    for (int k = 0; k < 3; ++k) {
      const std::uint32_t v = m.triangles[t][k];
      Vec3 sum = Vec3::Zero();
      for (std::uint32_t c = vc.start[v]; c < vc.start[v + 1]; ++c) {
        const std::uint32_t s = vc.corners[c] / 3;
        if (g.normal[s].dot(g.normal[t]) >= cos_crease) sum += g.angle[s][vc.corners[c] % 3] * g.normal[s];
      }
      const std::array<float, 3> n = to_float(sum.normalized());
      std::uint32_t found = ~0u;
      for (const auto& [normal, i] : made[v])
        if (normal == n) found = i;
      if (found == ~0u) {
        found = std::uint32_t(out.positions.size());
        out.positions.push_back(to_float(stored_as_float(m.vertices[v], scale)));
        out.normals.push_back(n);
        made[v].emplace_back(n, found);
      }
      out.triangles[t][k] = found;
    }
  }
  return out;
}

}  // namespace screwmesh::export_
