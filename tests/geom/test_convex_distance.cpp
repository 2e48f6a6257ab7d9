// GJK distance of convex parts: known distances, and bounds that hold against sampled points.
#include <gtest/gtest.h>

#include "random_geometry.h"
#include "screwmesh/geom/convex_distance.h"

namespace screwmesh::geom {
namespace {

TEST(ConvexDistance, ParallelCapsulesAndCoaxialCylinders) {
  // Two capsules along x, 5 apart in y: 5 − 1 − 0.5.
  const auto a = ConvexPart::capsule({0, 0, 0}, {10, 0, 0}, 1.0), b = ConvexPart::capsule({2, 5, 0}, {8, 5, 0}, 0.5);
  const ConvexDistance d = convex_distance(a, b);
  EXPECT_NEAR(d.lower, 3.5, 1e-6);
  EXPECT_NEAR(d.upper, 3.5, 1e-6);
  // Coaxial flat cylinders end to end: the gap between the faces, whatever the radii.
  const auto c = ConvexPart::cylinder({0, 0, 0}, {0, 0, 2}, 3.0), e = ConvexPart::cylinder({0, 0, 2.3}, {0, 0, 4}, 5.0);
  EXPECT_NEAR(convex_distance(c, e).lower, 0.3, 1e-6);
  // Side by side: the rims, |centres| − r1 − r2 across.
  const auto f = ConvexPart::cylinder({10, 0, 0}, {10, 0, 2}, 4.0);
  EXPECT_NEAR(convex_distance(c, f).lower, 3.0, 1e-6);
  // A cylinder's corner is farther than its capsule's ball: rim at (3, 0, 2), point above-out.
  const auto p = ConvexPart::capsule({3 + 0.6, 0, 2 + 0.8}, {3 + 0.6, 0, 2 + 0.8}, 0.5);
  EXPECT_NEAR(convex_distance(c, p).lower, 0.5, 1e-6);
  EXPECT_EQ(convex_distance(c, ConvexPart::cylinder({1, 0, 1}, {1, 1, 1}, 0.5)).upper, 0.0) << "overlapping";
}

// Points of a part, uniformly over its volume (rejection from a box).
Vec3 point_in(const ConvexPart& p, test::RandomGeometry& rnd) {
  const Vec3 axis = p.b - p.a;
  const double len = axis.norm();
  const Vec3 u = len > 0 ? Vec3(axis / len) : Vec3::UnitZ();
  const Vec3 x = any_perpendicular(u), y = u.cross(x);
  for (;;) {
    const double t = rnd.uniform(p.rounded ? -p.radius : 0, len + (p.rounded ? p.radius : 0));
    const double r1 = rnd.uniform(-p.radius, p.radius), r2 = rnd.uniform(-p.radius, p.radius);
    const Vec3 q = p.a + t * u + r1 * x + r2 * y;
    const double along = std::clamp(t, 0.0, len);
    const bool inside = p.rounded ? (q - (p.a + along * u)).norm() <= p.radius : r1 * r1 + r2 * r2 <= p.radius * p.radius;
    if (inside) return q;
  }
}

TEST(ConvexDistance, BoundsHoldOnRandomParts) {
  test::RandomGeometry rnd(7);
  for (int k = 0; k < 300; ++k) {
    auto part = [&] {
      const Vec3 a = rnd.vec(10);
      const Vec3 b = rnd.uniform(0, 1) < 0.2 ? a : Vec3(a + rnd.vec(6));
      return ConvexPart{a, b, rnd.uniform(0.2, 3), a == b || rnd.uniform(0, 1) < 0.5};
    };
    const ConvexPart p = part(), q = part();
    const ConvexDistance d = convex_distance(p, q, 1e-6);
    ASSERT_LE(d.lower, d.upper + 1e-12) << k;
    if (d.upper > 0) {
      ASSERT_LE(d.upper - d.lower, 1e-5) << k;
    }
    // No two points of the parts are nearer than the lower bound.
    double least = INFINITY;
    for (int s = 0; s < 400; ++s) least = std::min(least, (point_in(p, rnd) - point_in(q, rnd)).norm());
    ASSERT_LE(d.lower, least + 1e-9) << k;
  }
}

}  // namespace
}  // namespace screwmesh::geom
