#pragma once
// Line: a directed line in Plücker coordinates (unit direction d, moment m = q × d for any point q
// on it), Ramahi-Tokad eqs. (2)-(4).
#include "screwmesh/geom/vec.h"

namespace screwmesh::geom {

struct Line {
  Vec3 direction = Vec3::UnitZ();  // unit
  Vec3 moment = Vec3::Zero();      // length unit; orthogonal to direction

  // The line through point (length unit) along direction (any non-zero length; normalized).
  static Line from_point_direction(const Vec3& point, const Vec3& direction) {
    const Vec3 d = direction.normalized();
    return {d, point.cross(d)};
  }
  // A line from Plücker coordinates (d, m), d non-zero; both are scaled by 1/|d| and the part of m
  // along d (which no line has) is removed.
  static Line from_plucker(const Vec3& d, const Vec3& m) {
    const double k = d.norm();
    const Vec3 u = d / k;
    return {u, m / k - u.dot(m / k) * u};
  }
  // ζ⊥ = d × m: the foot of the perpendicular from the origin (Ramahi-Tokad eq. (4)).
  Vec3 point() const { return direction.cross(moment); }
  // The point at signed distance t along the line from its foot point.
  Vec3 point_at(double t) const { return point() + t * direction; }
  // Orthogonal projection of x onto the line.
  Vec3 project(const Vec3& x) const { return point() + direction.dot(x - point()) * direction; }
  // Distance from x to the line.
  double distance_to(const Vec3& x) const { return (x.cross(direction) - moment).norm(); }
  // The same line with its direction reversed.
  Line reversed() const { return {-direction, -moment}; }
};

}  // namespace screwmesh::geom
