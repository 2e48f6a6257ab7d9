// The bolted kit's links: each piece the convex hull of points inside it, fused, then the two
// teardrop holes cut.
#include "screwmesh/mesh/kit_link_parts.h"

#include <cmath>
#include <vector>

#include "screwmesh/geom/keel.h"
#include "screwmesh/geom/kit_link_solid.h"
#include "screwmesh/mesh/chordal_segments.h"
#include "screwmesh/mesh/convex_hull.h"
#include "screwmesh/mesh/mesh_difference.h"
#include "screwmesh/mesh/mesh_union.h"

namespace screwmesh::mesh {
namespace {

using geom::Vec3;

constexpr double kPhase = 0.3137;  // polygons off the axes' reference directions

// n points on the circle of radius r about c square to the unit u, from `phase`.
void circle_points(std::vector<Vec3>& pts, const Vec3& c, const Vec3& u, double r, int n, double phase) {
  const Vec3 e1 = geom::any_perpendicular(u), e2 = u.cross(e1);
  for (int k = 0; k < n; ++k) {
    const double t = phase + 2 * M_PI * k / n;
    pts.push_back(c + r * (std::cos(t) * e1 + std::sin(t) * e2));
  }
}

// Points inside a piece whose hull tessellates it: its end polygons (inscribed), or rings of
// latitude for a ball, and its keel's points (geom::keel_points, as the exact solid's).
std::vector<Vec3> piece_points(const geom::ConvexPart& p, int n, double phase) {
  std::vector<Vec3> pts;
  if (p.a == p.b) {
    const int rings = std::max(3, n / 2);
    for (int lat = 1; lat < rings; ++lat) {
      const double polar = M_PI * lat / rings;
      circle_points(pts, p.a + p.radius * std::cos(polar) * Vec3::UnitZ(), Vec3::UnitZ(), p.radius * std::sin(polar), n,
                    phase + M_PI * (lat % 2) / n);
    }
    pts.push_back(p.a + p.radius * Vec3::UnitZ());
    pts.push_back(p.a - p.radius * Vec3::UnitZ());
  } else {
    const Vec3 u = (p.b - p.a).normalized();
    for (const Vec3& c : {p.a, p.b}) circle_points(pts, c, u, p.radius, n, phase);
  }
  for (const Vec3& k : geom::keel_points(p)) pts.push_back(k);
  return pts;
}

core::TriangleMesh hull_of(std::vector<Vec3> pts) {
  core::TriangleMesh m;
  m.vertices = std::move(pts);
  return convex_hull(m);
}

// The hole through the boss or ring `p` (geom::teardrop_hole): the clearance circle
// circumscribed, so the crown's too.
core::TriangleMesh hole(const geom::ConvexPart& p, double radius, const Vec3& up, int n) {
  const geom::ConvexHullSolid h = geom::teardrop_hole(p, radius / std::cos(M_PI / n), up);
  const Vec3 u = (p.b - p.a).normalized();
  std::vector<Vec3> pts;
  for (int end = 0; end < 2; ++end) {
    circle_points(pts, end == 0 ? h.from : h.to, u, h.radius, n, kPhase + 0.5);
    if (!h.points.empty()) pts.push_back(h.points[std::size_t(end)]);
  }
  return hull_of(std::move(pts));
}

core::TriangleMesh kit_link(const geom::LinkLayout& l, int i, double chordal_error) {
  const geom::LinkSizes& z = l.sizes;
  const int nb = circle_segments(z.boss_radius, chordal_error, 12);
  const int nr = circle_segments(z.bar_radius, chordal_error, 8);
  const int nh = circle_segments(z.hole_radius, chordal_error, 12);
  core::TriangleMesh link;
  std::vector<core::TriangleMesh> holes;
  double phase = kPhase;  // each piece turned its own way: two rods may be parallel
  const std::vector<geom::LinkPiece>& pieces = l.links[i];
  for (std::size_t k = 0; k < pieces.size(); ++k) {
    const geom::LinkPiece& p = pieces[k];
    if (p.kind == geom::LinkPieceKind::hardware) continue;
    const bool bar = p.kind == geom::LinkPieceKind::bar;
    const core::TriangleMesh m = hull_of(piece_points(p.part, bar ? nr : nb, phase));
    link = link.empty() ? m : mesh_union(link, m);
    if (!bar) holes.push_back(hole(p.part, z.hole_radius, -l.design.down[i], nh));
    phase += 0.4142;
  }
  return mesh_difference(link, holes);
}

}  // namespace

std::array<core::TriangleMesh, 4> kit_link_parts(const geom::LinkLayout& kit, double chordal_error) {
  std::array<core::TriangleMesh, 4> out;
  const double e = chordal_error > 0 ? chordal_error : 0.05;
  for (int i = 0; i < 4; ++i) out[i] = kit_link(kit, i, e);
  return out;
}

}  // namespace screwmesh::mesh
