// The overhanging edges of a printed solid (overhanging_edges.h).
#include "screwmesh/mesh/overhanging_edges.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <vector>

#include "screwmesh/core/angle_units.h"
#include "screwmesh/geom/vec.h"
#include "screwmesh/mesh/print_analysis.h"

namespace screwmesh::mesh {
namespace {

using geom::Vec3;
using Vec2 = Eigen::Vector2d;

struct HalfEdge {
  std::uint32_t from, to, face;
};

// The distance from v to the wedge at the origin bounded by the traces of two facets whose
// horizontal outward normals are m1, m2 (unit): their half-planes' intersection (convex) or union.
double distance_to_wedge(const Vec2& v, const Vec2& m1, const Vec2& m2, bool convex) {
  const double s1 = v.dot(m1), s2 = v.dot(m2);
  if (!convex) return std::max(0.0, std::min(s1, s2));
  if (s1 <= 0 && s2 <= 0) return 0.0;
  // Outside: the nearest point lies on a boundary ray, each along its facet's trace and pointing
  // into the other's half-plane.
  double best = v.norm();
  const std::array<std::array<Vec2, 2>, 2> traces{{{m1, m2}, {m2, m1}}};
  for (const auto& [m, other] : traces) {
    Vec2 d(-m.y(), m.x());
    if (d.dot(other) > 0) d = -d;
    const double along = v.dot(d);
    if (along > 0) best = std::min(best, (v - along * d).norm());
  }
  return best;
}

}  // namespace

double overhanging_edge_length(const core::TriangleMesh& part, double bed_z, double overhang_deg) {
  const auto& V = part.vertices;
  std::vector<Vec3> normal(part.triangles.size(), Vec3::Zero());
  std::vector<HalfEdge> edges;
  edges.reserve(3 * part.triangles.size());
  for (std::uint32_t f = 0; f < part.triangles.size(); ++f) {
    const auto& t = part.triangles[f];
    const Vec3 n = (V[t[1]] - V[t[0]]).cross(V[t[2]] - V[t[0]]);
    if (n.norm() > 0) normal[f] = n.normalized();
    for (int k = 0; k < 3; ++k) edges.push_back({t[k], t[(k + 1) % 3], f});
  }
  // Each undirected edge's two half-edges side by side.
  const auto key = [](const HalfEdge& e) { return std::minmax(e.from, e.to); };
  std::sort(edges.begin(), edges.end(), [&](const HalfEdge& a, const HalfEdge& b) { return key(a) < key(b); });
  const double limit = std::tan(overhang_deg * core::kRadiansPerDegree) * (1 + 1e-6);
  double length = 0.0;
  for (std::size_t i = 0; i + 1 < edges.size(); ++i) {
    const HalfEdge &e = edges[i], &g = edges[i + 1];
    if (key(e) != key(g) || (i + 2 < edges.size() && key(edges[i + 2]) == key(e)) ||
        (i > 0 && key(edges[i - 1]) == key(e)))
      continue;  // not shared by exactly two triangles
    const Vec3 &a = V[e.from], &b = V[e.to], &n1 = normal[e.face], &n2 = normal[g.face];
    if (a.z() - bed_z <= kBedTolerance && b.z() - bed_z <= kBedTolerance) continue;
    const Vec2 h1 = n1.head<2>(), h2 = n2.head<2>();
    if (h1.norm() < 1e-9 || h2.norm() < 1e-9) continue;
    const Vec3 along = b - a;  // as it runs in e's facet, counter-clockwise
    const double turn = n1.cross(n2).dot(along);
    if (std::abs(turn) < 1e-12 * along.norm()) continue;  // flat: no edge
    const bool convex = turn > 0;
    const Vec3 up = along.z() >= 0 ? along : Vec3(-along);
    if (!(up.z() > 1e-9 * up.norm())) continue;  // level: a bridge, or an island (layer_islands)
    if (distance_to_wedge(up.head<2>() / up.z(), h1.normalized(), h2.normalized(), convex) > limit)
      length += along.norm();
  }
  return length;
}

}  // namespace screwmesh::mesh
