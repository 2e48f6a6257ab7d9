// Common normal, feet and dual angle of two lines (LINENORM, NORMALINE, ANGDIST).
#include <gtest/gtest.h>

#include "random_geometry.h"
#include "screwmesh/geom/common_normal.h"
#include "screwmesh/geom/dual_vector.h"

namespace screwmesh::geom {
namespace {

// â·b̂ = cos θ̂ and â×b̂ = sin θ̂ n̂ (Perez Gracia appendix 1), the identities that define θ̂.
void expect_dual_identities(const Line& a, const Line& b, const CommonNormal& cn, double tol) {
  const DualVector ha = DualVector::from_line(a), hb = DualVector::from_line(b);
  const DualNumber dot = ha.dot(hb), c = cos(cn.angle);
  EXPECT_NEAR(dot.re, c.re, tol);
  EXPECT_NEAR(dot.du, c.du, tol);
  const DualVector cross = ha.cross(hb);
  const DualVector expect = sin(cn.angle) * DualVector::from_line(cn.normal);
  EXPECT_LE((cross.re - expect.re).norm(), tol);
  EXPECT_LE((cross.du - expect.du).norm(), tol);
}

void expect_feet_consistent(const Line& a, const Line& b, const CommonNormal& cn, double tol) {
  EXPECT_LE(a.distance_to(cn.foot_a), tol);
  EXPECT_LE(b.distance_to(cn.foot_b), tol);
  EXPECT_LE(cn.normal.distance_to(cn.foot_a), tol);
  EXPECT_NEAR(cn.normal.direction.norm(), 1.0, 1e-15);
  EXPECT_NEAR(cn.normal.direction.dot(a.direction), 0.0, 1e-12);
  EXPECT_NEAR(cn.normal.direction.dot(b.direction), 0.0, 1e-10);
  EXPECT_LE((cn.foot_b - cn.foot_a - cn.angle.du * cn.normal.direction).norm(), tol);
}

// Brute force: the parameter s on a minimizing the squared distance from a(s) to b, by bisection on
// the sign of its derivative (exact to rounding, unlike searching the flat minimum itself).
double closest_parameter_on_a(const Line& a, const Line& b) {
  const auto slope = [&](double s) {
    const Vec3 x = a.point_at(s);
    const Vec3 off = x - b.project(x);
    return off.dot(a.direction - a.direction.dot(b.direction) * b.direction);
  };
  double lo = -1e4, hi = 1e4;
  for (int i = 0; i < 200 && hi - lo > 0; ++i) {
    const double mid = 0.5 * (lo + hi);
    (slope(mid) > 0 ? hi : lo) = mid;
  }
  return 0.5 * (lo + hi);
}

TEST(CommonNormal, RandomLinesAgainstBruteForce) {
  test::RandomGeometry rnd(424242);
  int checked = 0;
  for (int i = 0; i < 2000; ++i) {
    const Line a = rnd.line(5), b = rnd.line(5);
    const CommonNormal cn = common_normal(a, b);
    ASSERT_FALSE(cn.parallel);
    const double sin_angle = a.direction.cross(b.direction).norm();
    if (sin_angle < 0.05) continue;  // keep the brute force bracket [−1e4, 1e4] ample
    ++checked;
    const Vec3 fa = a.point_at(closest_parameter_on_a(a, b));
    const Vec3 fb = b.project(fa);
    const double tol = 1e-11 / sin_angle;
    ASSERT_LE((cn.foot_a - fa).norm(), tol);
    ASSERT_LE((cn.foot_b - fb).norm(), tol);
    ASSERT_NEAR(std::abs(cn.angle.du), (fb - fa).norm(), 1e-11);
    ASSERT_NEAR(cn.angle.re, std::acos(a.direction.dot(b.direction)), 1e-9);
    // the angle is right-handed about n from a to b
    const Vec3 rotated = Eigen::AngleAxisd(cn.angle.re, cn.normal.direction) * a.direction;
    ASSERT_LE((rotated - b.direction).norm(), 1e-13);
    expect_dual_identities(a, b, cn, 1e-12 * 50);
    expect_feet_consistent(a, b, cn, 1e-12 * 50 / sin_angle);
  }
  EXPECT_GT(checked, 1900);
}

TEST(CommonNormal, KnownSkewLines) {
  // a: the z axis; b: through (2, 0, 1) along (0, sin t, cos t). n = z × b ∥ −x, so d = −2.
  const double t = 0.7;
  const Line a = Line::from_point_direction({0, 0, 0}, {0, 0, 1});
  const Line b = Line::from_point_direction({2, 3 * std::sin(t), 1 + 3 * std::cos(t)}, {0, std::sin(t), std::cos(t)});
  const CommonNormal cn = common_normal(a, b);
  EXPECT_FALSE(cn.parallel);
  EXPECT_NEAR(cn.angle.re, t, 1e-15);
  EXPECT_NEAR(cn.angle.du, -2.0, 1e-15);
  EXPECT_LE((cn.foot_a - Vec3(0, 0, 1)).norm(), 1e-15);
  EXPECT_LE((cn.foot_b - Vec3(2, 0, 1)).norm(), 1e-15);
  EXPECT_LE((cn.normal.direction - Vec3(-1, 0, 0)).norm(), 1e-15);
}

TEST(CommonNormal, SwappingTheLinesReversesTheNormalOnly) {
  test::RandomGeometry rnd(5);
  for (int i = 0; i < 200; ++i) {
    const Line a = rnd.line(3), b = rnd.line(3);
    const CommonNormal ab = common_normal(a, b), ba = common_normal(b, a);
    ASSERT_NEAR(ab.angle.re, ba.angle.re, 1e-15);
    ASSERT_NEAR(ab.angle.du, ba.angle.du, 1e-11);
    ASSERT_LE((ab.normal.direction + ba.normal.direction).norm(), 1e-15);
    ASSERT_LE((ab.foot_a - ba.foot_b).norm(), 1e-10);
  }
}

TEST(CommonNormal, IntersectingLines) {
  const Vec3 x(1, -2, 0.5);
  const Line a = Line::from_point_direction(x, {1, 1, 0});
  const Line b = Line::from_point_direction(x, {0, -1, 1});
  const CommonNormal cn = common_normal(a, b);
  EXPECT_FALSE(cn.parallel);
  EXPECT_NEAR(cn.angle.du, 0.0, 1e-15);
  EXPECT_NEAR(cn.angle.re, std::acos(-0.5), 1e-15);
  EXPECT_LE((cn.foot_a - x).norm(), 1e-15);
  EXPECT_LE((cn.foot_b - x).norm(), 1e-15);
  EXPECT_LE((cn.normal.direction - Vec3(1, -1, -1).normalized()).norm(), 1e-15);
  expect_dual_identities(a, b, cn, 1e-15);
}

TEST(CommonNormal, PerpendicularIntersectingLines) {
  const Line a = Line::from_point_direction({0, 0, 4}, {1, 0, 0});
  const Line b = Line::from_point_direction({0, 0, 4}, {0, 1, 0});
  const CommonNormal cn = common_normal(a, b);
  EXPECT_NEAR(cn.angle.re, M_PI / 2, 1e-15);
  EXPECT_NEAR(cn.angle.du, 0.0, 1e-15);
  EXPECT_LE((cn.foot_a - Vec3(0, 0, 4)).norm(), 1e-15);
  EXPECT_LE((cn.normal.direction - Vec3(0, 0, 1)).norm(), 1e-15);
}

TEST(CommonNormal, ParallelLinesUseThePerpendicularFromTheFootOfA) {
  const Line a = Line::from_point_direction({5, 0, 7}, {0, 0, 1});  // foot (5, 0, 0)
  const Line b = Line::from_point_direction({5, 3, -2}, {0, 0, 2});
  const CommonNormal cn = common_normal(a, b);
  EXPECT_TRUE(cn.parallel);
  EXPECT_EQ(cn.angle.re, 0.0);
  EXPECT_NEAR(cn.angle.du, 3.0, 1e-15);
  EXPECT_LE((cn.foot_a - Vec3(5, 0, 0)).norm(), 1e-15);
  EXPECT_LE((cn.foot_b - Vec3(5, 3, 0)).norm(), 1e-15);
  EXPECT_LE((cn.normal.direction - Vec3(0, 1, 0)).norm(), 1e-15);
  expect_dual_identities(a, b, cn, 1e-15);
  expect_feet_consistent(a, b, cn, 1e-15);
}

TEST(CommonNormal, AntiparallelLines) {
  const Line a = Line::from_point_direction({0, 0, 0}, {1, 1, 1});
  const Line b = Line::from_point_direction({1, -1, 0}, {-1, -1, -1});
  const CommonNormal cn = common_normal(a, b);
  EXPECT_TRUE(cn.parallel);
  EXPECT_EQ(cn.angle.re, M_PI);
  EXPECT_NEAR(cn.angle.du, std::sqrt(2.0), 1e-15);
  EXPECT_LE((cn.normal.direction - Vec3(1, -1, 0).normalized()).norm(), 1e-15);
  expect_dual_identities(a, b, cn, 1e-15);
  expect_feet_consistent(a, b, cn, 1e-15);
}

TEST(CommonNormal, CoincidentLines) {
  const Line a = Line::from_point_direction({1, 2, 3}, {0, 0.6, 0.8});
  for (const Line& b : {Line::from_point_direction({1, 2.6, 3.8}, {0, 1.2, 1.6}), a.reversed()}) {
    const CommonNormal cn = common_normal(a, b);
    EXPECT_TRUE(cn.parallel);
    EXPECT_EQ(cn.angle.du, 0.0);
    EXPECT_EQ(cn.angle.re, b.direction.dot(a.direction) > 0 ? 0.0 : M_PI);
    EXPECT_LE((cn.foot_a - a.point()).norm(), 1e-15);
    EXPECT_LE((cn.foot_b - a.point()).norm(), 1e-15);
    EXPECT_NEAR(cn.normal.direction.dot(a.direction), 0.0, 1e-15);
    EXPECT_LE(cn.normal.distance_to(a.point()), 1e-15);
    expect_dual_identities(a, b, cn, 1e-15);
  }
}

TEST(CommonNormal, NearlyParallelLinesKeepTheirFeet) {
  // Known common normal along x from (0,0,z0) to (d,0,z0); b is a's direction turned by t about x.
  const double z0 = 1.5, d = 0.25;
  for (double t : {1e-3, 1e-6, 1e-9}) {
    const Line a = Line::from_point_direction({0, 0, 0}, {0, 0, 1});
    const Line b = Line::from_point_direction({d, 0, z0}, {0, -std::sin(t), std::cos(t)});
    const CommonNormal cn = common_normal(a, b);
    ASSERT_FALSE(cn.parallel) << t;
    EXPECT_NEAR(cn.angle.re, t, 1e-15 * t) << t;
    EXPECT_NEAR(cn.angle.du, d, 1e-13) << t;
    const double tol = 1e-15 * (1.0 + z0) / t;  // digits lost to the small sine, no more
    EXPECT_LE((cn.foot_a - Vec3(0, 0, z0)).norm(), tol) << t;
    EXPECT_LE((cn.foot_b - Vec3(d, 0, z0)).norm(), tol) << t;
  }
  // below the tolerance the lines are parallel: the normal starts at a's foot point
  const Line a = Line::from_point_direction({0, 0, 0}, {0, 0, 1});
  const Line b = Line::from_point_direction({d, 0, z0}, {0, -1e-12, 1});
  const CommonNormal cn = common_normal(a, b);
  EXPECT_TRUE(cn.parallel);
  EXPECT_LE((cn.foot_a - Vec3::Zero()).norm(), 1e-15);
  EXPECT_NEAR(cn.angle.du, d, 1e-12);
  EXPECT_NEAR(cn.normal.direction.dot(a.direction), 0.0, 1e-15);
}

}  // namespace
}  // namespace screwmesh::geom
