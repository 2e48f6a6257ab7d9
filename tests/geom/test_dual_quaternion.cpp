// Unit dual quaternions: action on points and lines against RigidTransform, products, conjugate.
#include <gtest/gtest.h>

#include "random_geometry.h"
#include "screwmesh/geom/dual_quaternion.h"

namespace screwmesh::geom {
namespace {

TEST(DualQuaternion, ActionOnPointsAndLinesAgreesWithTransform) {
  test::RandomGeometry rnd(40);
  for (int i = 0; i < 10000; ++i) {
    const double scale = std::pow(10.0, rnd.uniform(-1, 2));
    const RigidTransform t = rnd.transform(scale);
    const Vec3 x = rnd.vec(scale);
    const Line l = rnd.line(scale);
    const double tol = 1e-14 * scale * 8;
    for (const DualQuaternion& q :
         {DualQuaternion::from_transform(t), DualQuaternion::from_finite_screw(FiniteScrew::from_transform(t))}) {
      ASSERT_LE((q.apply_point(x) - t.apply_point(x)).norm(), tol);
      const Line ql = q.apply(l), tl = t.apply(l);
      ASSERT_LE((ql.direction - tl.direction).norm(), 1e-14);
      ASSERT_LE((ql.moment - tl.moment).norm(), tol * scale);
      const DualNumber n = q.squared_norm();
      ASSERT_NEAR(n.re, 1.0, 1e-14);
      ASSERT_NEAR(n.du, 0.0, 1e-14 * scale);
      const RigidTransform back = q.to_transform();
      ASSERT_LE((back.rotation - t.rotation).cwiseAbs().maxCoeff(), 1e-14);
      ASSERT_LE((back.translation - t.translation).cwiseAbs().maxCoeff(), tol);
    }
  }
}

TEST(DualQuaternion, ProductComposesAndConjugateInverts) {
  test::RandomGeometry rnd(41);
  for (int i = 0; i < 10000; ++i) {
    const RigidTransform a = rnd.transform(5), b = rnd.transform(5);
    const DualQuaternion qa = DualQuaternion::from_transform(a), qb = DualQuaternion::from_transform(b);
    const Vec3 x = rnd.vec(5);
    ASSERT_LE(((qa * qb).apply_point(x) - a.apply_point(b.apply_point(x))).norm(), 1e-12);
    const RigidTransform id = (qa * qa.conjugate()).to_transform();
    ASSERT_LE((id.rotation - Mat3::Identity()).cwiseAbs().maxCoeff(), 1e-14);
    ASSERT_LE(id.translation.norm(), 1e-13);
  }
}

TEST(DualQuaternion, ScrewFormIsCosAndSinOfTheHalfDualAngle) {
  // Q̂ = cos(θ̂/2) + sin(θ̂/2) Ŝ: a quarter turn about z through (1, 0, 0) with slide 2
  const FiniteScrew s = FiniteScrew::from_axis(Line::from_point_direction({1, 0, 0}, {0, 0, 1}), M_PI / 2, 2.0);
  const DualQuaternion q = DualQuaternion::from_finite_screw(s);
  EXPECT_NEAR(q.real.w, std::cos(M_PI / 4), 1e-15);
  EXPECT_NEAR(q.dual.w, -1.0 * std::sin(M_PI / 4), 1e-15);  // −(d/2) sin(θ/2)
  EXPECT_LE((q.apply_point({1, 0, 5}) - Vec3(1, 0, 7)).norm(), 1e-15);  // on the axis: slides by 2
  EXPECT_LE((q.apply_point({2, 0, 0}) - Vec3(1, 1, 2)).norm(), 1e-15);
}

}  // namespace
}  // namespace screwmesh::geom
