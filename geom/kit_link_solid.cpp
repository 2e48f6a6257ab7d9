// The bolted kit's links as exact solids (kit_link_solid.h).
#include "screwmesh/geom/kit_link_solid.h"

#include <cmath>

#include "screwmesh/geom/keel.h"

namespace screwmesh::geom {

std::vector<Vec3> keel_points(const ConvexPart& p) {
  if (!p.keeled()) return {};
  std::vector<Vec3> pts{p.a + p.keel[0], p.b + p.keel[0]};
  if (p.keel_tip) {  // keel[1] the tip under the midpoint, not a line
    pts.push_back(p.centre() + p.keel[1]);
  } else {
    pts.push_back(p.a + p.keel[1]);
    pts.push_back(p.b + p.keel[1]);
  }
  return pts;
}

ConvexHullSolid teardrop_hole(const ConvexPart& p, double radius, const Vec3& up) {
  const Vec3 u = (p.b - p.a).normalized();
  ConvexHullSolid h{p.a - u, p.b + u, radius, {}};
  if (!up.isZero())
    for (const Vec3& c : {h.from, h.to}) h.points.push_back(c + (radius / std::sin(kKeelSteepness)) * up);
  return h;
}

ExactSolid kit_link_solid(const LinkLayout& l, int i) {
  ExactSolid s;
  for (const LinkPiece& p : l.links[i]) {
    if (p.kind == LinkPieceKind::hardware) continue;
    s.hulls.push_back({p.part.a, p.part.b, p.part.radius, keel_points(p.part)});
    if (p.kind != LinkPieceKind::bar) s.holes.push_back(teardrop_hole(p.part, l.sizes.hole_radius, -l.design.down[i]));
  }
  return s;
}

}  // namespace screwmesh::geom
