// SCREWFRAME: the frame {V, N, S} of a line seen from a reference line.
#include <gtest/gtest.h>

#include "random_geometry.h"
#include "screwmesh/geom/dual_vector.h"
#include "screwmesh/geom/screw_frame.h"

namespace screwmesh::geom {
namespace {

// l̂ = cos θ̂ ŝ + sin θ̂ v̂, the decomposition SCREWFRAME is for.
double decomposition_residual(const Line& l, const ScrewFrame& f) {
  const DualVector rebuilt = cos(f.angle) * DualVector::from_line(f.s) + sin(f.angle) * DualVector::from_line(f.v);
  const DualVector hl = DualVector::from_line(l);
  return std::max((rebuilt.re - hl.re).norm(), (rebuilt.du - hl.du).norm());
}

TEST(ScrewFrame, KnownFrame) {
  // S: the z axis; L through (2, 0, 1) along (0, sin t, cos t): N = −x, V = N × S = +y, θ̂ = t − 2ε.
  const double t = 0.7;
  const Line s = Line::from_point_direction({0, 0, -3}, {0, 0, 1});
  const Line l = Line::from_point_direction({2, 0, 1}, {0, std::sin(t), std::cos(t)});
  const ScrewFrame f = screw_frame(s, l);
  EXPECT_NEAR(f.angle.re, t, 1e-15);
  EXPECT_NEAR(f.angle.du, -2.0, 1e-15);
  EXPECT_LE((f.origin - Vec3(0, 0, 1)).norm(), 1e-15);
  EXPECT_LE((f.v.direction - Vec3(0, 1, 0)).norm(), 1e-15);
  EXPECT_LE((f.n.direction - Vec3(-1, 0, 0)).norm(), 1e-15);
  EXPECT_LE((f.s.direction - Vec3(0, 0, 1)).norm(), 1e-15);
  EXPECT_LE(f.v.distance_to({0, 0, 1}), 1e-15);
  EXPECT_LE(decomposition_residual(l, f), 1e-15);
}

TEST(ScrewFrame, RandomLinesDecomposeInTheFrame) {
  test::RandomGeometry rnd(99);
  for (int i = 0; i < 2000; ++i) {
    const Line s = rnd.line(5), l = rnd.line(5);
    const ScrewFrame f = screw_frame(s, l);
    const double tol = 1e-13 / std::max(std::sin(f.angle.re), 1e-3);
    ASSERT_LE(decomposition_residual(l, f), tol);
    const RigidTransform w = f.to_world();
    ASSERT_LE((w.rotation.transpose() * w.rotation - Mat3::Identity()).cwiseAbs().maxCoeff(), 1e-15);
    ASSERT_GT(w.rotation.determinant(), 0.0);
    // all three lines pass through the origin, which is on S; N meets L
    ASSERT_LE(f.s.distance_to(f.origin) + f.v.distance_to(f.origin) + f.n.distance_to(f.origin), tol);
    ASSERT_LE(l.distance_to(f.origin + f.angle.du * f.n.direction), tol);
    // in frame coordinates L is the line through (0, d, 0) with direction (sin θ, 0, cos θ)
    const Line local = w.inverse().apply(l);
    ASSERT_LE((local.direction - Vec3(std::sin(f.angle.re), 0, std::cos(f.angle.re))).norm(), 1e-13);
    ASSERT_LE(local.distance_to(Vec3(0, f.angle.du, 0)), tol);
  }
}

TEST(ScrewFrame, ParallelAndCoincidentLinesStillDecompose) {
  const Line s = Line::from_point_direction({1, 0, 0}, {0, 0, 1});
  for (const Line& l : {Line::from_point_direction({1, 2, 5}, {0, 0, 1}), Line::from_point_direction({4, 0, 5}, {0, 0, -1}),
                        s, s.reversed()}) {
    const ScrewFrame f = screw_frame(s, l);
    EXPECT_LE(decomposition_residual(l, f), 1e-15);
    EXPECT_NEAR(f.v.direction.cross(f.n.direction).dot(f.s.direction), 1.0, 1e-15);
  }
}

}  // namespace
}  // namespace screwmesh::geom
