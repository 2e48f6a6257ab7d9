// Dual vectors: DUALMAG, pitch, AXISCREW, ISLINE, DUVEMULT, SCREWDOT, SCREWCROSS.
#include <gtest/gtest.h>

#include "random_geometry.h"
#include "screwmesh/geom/dual_vector.h"

namespace screwmesh::geom {
namespace {

TEST(DualVector, PitchMagnitudeAxisRoundTrip) {
  test::RandomGeometry rnd(50);
  for (int i = 0; i < 10000; ++i) {
    const Line axis = rnd.line(5);
    const double pitch = rnd.uniform(-10, 10), k = rnd.uniform(0.01, 10) * (i % 2 ? 1 : -1);
    const DualVector s = DualVector::from_axis_pitch(axis, pitch, k);
    ASSERT_NEAR(s.pitch(), pitch, 1e-13 * (1 + std::abs(pitch)));
    const DualNumber mag = s.magnitude();  // DUALMAG: (|k|, |k| p)
    ASSERT_NEAR(mag.re, std::abs(k), 1e-14 * std::abs(k));
    ASSERT_NEAR(mag.du, std::abs(k) * pitch, 1e-13 * std::abs(k) * (1 + std::abs(pitch)));
    const Line back = s.axis();  // AXISCREW: the direction of s, so reversed when k < 0
    const double sign = k > 0 ? 1.0 : -1.0;
    ASSERT_LE((back.direction - sign * axis.direction).norm(), 1e-15 * 4);
    ASSERT_LE((back.moment - sign * axis.moment).norm(), 1e-13 * (1 + std::abs(pitch)));
    ASSERT_NEAR(back.direction.dot(back.moment), 0.0, 1e-13);
    // and it is k̂ times its axis: (|k| + ε|k|p) times the unit line
    const DualVector rebuilt = mag * DualVector::from_line(back);
    ASSERT_LE((rebuilt.re - s.re).norm() + (rebuilt.du - s.du).norm(), 1e-12 * (1 + std::abs(k * pitch)));
  }
}

TEST(DualVector, IsLine) {
  test::RandomGeometry rnd(51);
  for (int i = 0; i < 1000; ++i) {
    const Line l = rnd.line(100);
    ASSERT_TRUE(DualVector::from_line(l).is_line());
    ASSERT_TRUE((rnd.uniform(0.1, 10) * DualVector::from_line(l)).is_line());  // any magnitude
    ASSERT_FALSE(DualVector::from_axis_pitch(l, 1e-6).is_line());
    ASSERT_FALSE(DualVector::from_axis_pitch(l, -0.5, 3.0).is_line());
  }
  // the cross product of two lines is a screw, not a line, unless they meet or are perpendicular
  const DualVector a = DualVector::from_line(Line::from_point_direction({0, 0, 0}, {1, 0, 0}));
  const DualVector b = DualVector::from_line(Line::from_point_direction({0, 0, 1}, {1, 1, 0}));
  const DualVector c = DualVector::from_line(Line::from_point_direction({0, 0, 0}, {1, 1, 0}));
  EXPECT_FALSE(a.cross(b).is_line());
  EXPECT_TRUE(a.cross(c).is_line());
}

TEST(DualVector, DualScalarsActLinearly) {
  test::RandomGeometry rnd(52);
  for (int i = 0; i < 1000; ++i) {
    const DualVector s = DualVector::from_axis_pitch(rnd.line(3), rnd.uniform(-2, 2), rnd.uniform(0.5, 2));
    const DualVector t = DualVector::from_axis_pitch(rnd.line(3), rnd.uniform(-2, 2), rnd.uniform(0.5, 2));
    const DualNumber k(rnd.uniform(-2, 2), rnd.uniform(-2, 2)), m(rnd.uniform(-2, 2), rnd.uniform(-2, 2));
    // DUVEMULT with SCREWDOT and SCREWCROSS: (k ŝ)·t̂ = k (ŝ·t̂), (k ŝ)×t̂ = k (ŝ×t̂), (km) ŝ = k (m ŝ)
    const DualNumber lhs = (k * s).dot(t), rhs = k * s.dot(t);
    ASSERT_NEAR(lhs.re, rhs.re, 1e-12);
    ASSERT_NEAR(lhs.du, rhs.du, 1e-12);
    const DualVector c1 = (k * s).cross(t), c2 = k * s.cross(t);
    ASSERT_LE((c1.re - c2.re).norm() + (c1.du - c2.du).norm(), 1e-12);
    const DualVector p1 = (k * m) * s, p2 = k * (m * s);
    ASSERT_LE((p1.re - p2.re).norm() + (p1.du - p2.du).norm(), 1e-12);
    // ŝ×t̂ is orthogonal to both as dual vectors, and anticommutes
    const DualNumber o = s.cross(t).dot(s);
    ASSERT_NEAR(o.re, 0.0, 1e-12);
    ASSERT_NEAR(o.du, 0.0, 1e-12);
    const DualVector anti = s.cross(t) + t.cross(s);
    ASSERT_LE(anti.re.norm() + anti.du.norm(), 1e-13);
  }
}

TEST(DualVector, KnownProducts) {
  // x axis and the line through (0, 0, 2) along y: cos θ̂ = cos(π/2) − ε 2 sin(π/2)
  const DualVector a = DualVector::from_line(Line::from_point_direction({0, 0, 0}, {1, 0, 0}));
  const DualVector b = DualVector::from_line(Line::from_point_direction({0, 0, 2}, {0, 1, 0}));
  const DualNumber d = a.dot(b);
  EXPECT_NEAR(d.re, 0.0, 1e-16);
  EXPECT_NEAR(d.du, -2.0, 1e-15);
  const DualVector c = a.cross(b);  // sin θ̂ (z axis) with sin θ̂ = 1 + ε 0
  EXPECT_LE((c.re - Vec3(0, 0, 1)).norm(), 1e-16);
  EXPECT_LE(c.du.norm(), 1e-15);
}

}  // namespace
}  // namespace screwmesh::geom
