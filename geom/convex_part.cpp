#include "screwmesh/geom/convex_part.h"

namespace screwmesh::geom {

Vec3 ConvexPart::support(const Vec3& d) const {
  const Vec3 axis = b - a;
  const Vec3 end = d.dot(axis) >= 0 ? b : a;
  if (rounded) return end;
  const double len = axis.norm();
  const Vec3 u = len > 0 ? Vec3(axis / len) : any_perpendicular(d.normalized());
  const Vec3 across = d - d.dot(u) * u;
  const double n = across.norm();
  // Along the axis (to rounding), every point of the end disc is equally far: its centre will
  // do. Below that, `across` is rounding noise, whose direction would pick a wrong rim point.
  return n > 1e-9 * d.norm() ? Vec3(end + (radius / n) * across) : end;
}

}  // namespace screwmesh::geom
