#pragma once
// ConvexPart: a convex solid a link is made of — a flat-ended cylinder or a capsule (a segment
// swept by a ball) — given by its axis segment a → b and radius. A point (a = b) capsule is a ball.
// These are the shapes the certified collision check measures: every tessellated piece of a link
// lies inside one of its parts (the polygons are inscribed in their circles).
#include "screwmesh/geom/rigid_transform.h"

namespace screwmesh::geom {

struct ConvexPart {
  Vec3 a = Vec3::Zero(), b = Vec3::Zero();  // ends of the axis segment (length unit)
  double radius = 0.0;                      // > 0
  bool rounded = false;                     // capsule (true) or flat-ended cylinder

  static ConvexPart cylinder(const Vec3& a, const Vec3& b, double r) { return {a, b, r, false}; }
  static ConvexPart capsule(const Vec3& a, const Vec3& b, double r) { return {a, b, r, true}; }

  // The point of the core shape farthest along d (any non-zero d): the cylinder itself, or the
  // capsule's segment, whose ball is added as a margin by convex_distance.
  Vec3 support(const Vec3& d) const;
  // The ball's radius that convex_distance adds to the core: radius for a capsule, 0 for a cylinder.
  double margin() const { return rounded ? radius : 0.0; }
  // A ball that holds the part: centre and radius.
  Vec3 centre() const { return 0.5 * (a + b); }
  double bounding_radius() const { return 0.5 * (b - a).norm() + radius; }
};

// The part moved by a rigid motion.
inline ConvexPart operator*(const RigidTransform& m, const ConvexPart& p) {
  return {m.apply_point(p.a), m.apply_point(p.b), p.radius, p.rounded};
}

}  // namespace screwmesh::geom
