// Chasles: transform <-> finite screw, screw matrix, pitches, singular angles.
#include <gtest/gtest.h>

#include "random_geometry.h"
#include "transform_distance.h"
#include "screwmesh/geom/dual_quaternion.h"
#include "screwmesh/geom/finite_screw.h"

namespace screwmesh::geom {
namespace {

using test::transform_distance;

TEST(FiniteScrew, RoundTripRandomTransforms) {
  test::RandomGeometry rnd(20261213);
  for (int i = 0; i < 10000; ++i) {
    const double scale = std::pow(10.0, rnd.uniform(-2, 3));
    const RigidTransform t = rnd.transform(scale);
    const FiniteScrew s = FiniteScrew::from_transform(t);
    ASSERT_EQ(s.kind, ScrewKind::screw);
    ASSERT_GE(s.angle, 0.0);
    ASSERT_LE(s.angle, M_PI);
    ASSERT_NEAR(s.axis.norm(), 1.0, 1e-15);
    ASSERT_NEAR(s.point.dot(s.axis), 0.0, 1e-12 * scale);  // ζ⊥ is the foot from the origin
    const RigidTransform back = s.to_transform();
    ASSERT_LE((back.rotation - t.rotation).cwiseAbs().maxCoeff(), 1e-12);
    ASSERT_LE((back.translation - t.translation).cwiseAbs().maxCoeff(), 1e-12 * scale);
  }
}

TEST(FiniteScrew, ScrewMatrixProductEqualsDualQuaternionProduct) {
  test::RandomGeometry rnd(7);
  for (int i = 0; i < 10000; ++i) {
    const RigidTransform a = rnd.transform(10), b = rnd.transform(10);
    const RigidTransform by_matrix =
        FiniteScrew::from_transform(a).to_transform() * FiniteScrew::from_transform(b).to_transform();
    const DualQuaternion qa = DualQuaternion::from_finite_screw(FiniteScrew::from_transform(a));
    const DualQuaternion qb = DualQuaternion::from_finite_screw(FiniteScrew::from_transform(b));
    ASSERT_LE(transform_distance((qa * qb).to_transform(), by_matrix), 1e-12 * 10);
  }
}

TEST(FiniteScrew, AxisIsFixedAndSlidesByLambda) {
  test::RandomGeometry rnd(11);
  for (int i = 0; i < 1000; ++i) {
    const RigidTransform t = rnd.transform(5);
    const FiniteScrew s = FiniteScrew::from_transform(t);
    // a point on the axis moves by λ n; the axis line is carried onto itself
    const Vec3 p = s.point + rnd.uniform(-3, 3) * s.axis;
    ASSERT_LE((t.apply_point(p) - (p + s.translation * s.axis)).norm(), 1e-11);
  }
}

TEST(FiniteScrew, RodriguesForm) {
  // X − x = tan(θ/2) n × (X + x − 2ζ⊥) + λ n for every point x and its image X.
  test::RandomGeometry rnd(13);
  for (int i = 0; i < 1000; ++i) {
    const RigidTransform t = rnd.transform(5);
    const FiniteScrew s = FiniteScrew::from_transform(t);
    if (s.angle > 3.1) continue;  // tan(θ/2) blows up at the half turn
    const Vec3 x = rnd.vec(5), X = t.apply_point(x);
    const Vec3 rhs = std::tan(0.5 * s.angle) * s.axis.cross(X + x - 2.0 * s.point) + s.translation * s.axis;
    ASSERT_LE((X - x - rhs).norm(), 1e-10 * (1.0 + std::tan(0.5 * s.angle)));
  }
}

TEST(FiniteScrew, PitchesOfKnownScrew) {
  const Line axis = Line::from_point_direction({1, 2, 0}, {0, 0, 1});
  const FiniteScrew s = FiniteScrew::from_transform(
      RigidTransform::translation_along({0, 0, 1}, 3.0) * RigidTransform::rotation_about(axis, M_PI / 2));
  EXPECT_NEAR(s.angle, M_PI / 2, 1e-15);
  EXPECT_NEAR(s.translation, 3.0, 1e-15);
  EXPECT_NEAR(s.pitch(), 3.0 / (M_PI / 2), 1e-15);
  EXPECT_NEAR(s.parkin_pitch(), 3.0 / (2.0 * std::tan(M_PI / 4)), 1e-15);
  EXPECT_NEAR((s.point - Vec3(1, 2, 0)).norm(), 0.0, 1e-15);
}

TEST(FiniteScrew, IdentityHasNoAxis) {
  const FiniteScrew s = FiniteScrew::from_transform(RigidTransform::identity());
  EXPECT_EQ(s.kind, ScrewKind::identity);
  EXPECT_TRUE(std::isnan(s.pitch()));
}

TEST(FiniteScrew, PureTranslationHasInfinitePitch) {
  const FiniteScrew s = FiniteScrew::from_transform(RigidTransform::translation_along({0, 0.6, 0.8}, 2.5));
  EXPECT_EQ(s.kind, ScrewKind::translation);
  EXPECT_TRUE(std::isinf(s.pitch()));
  EXPECT_NEAR((s.axis - Vec3(0, 0.6, 0.8)).norm(), 0.0, 1e-15);
  EXPECT_NEAR(s.translation, 2.5, 1e-15);
  EXPECT_LE(transform_distance(s.to_transform(), RigidTransform::translation_along({0, 0.6, 0.8}, 2.5)), 1e-15);
}

TEST(FiniteScrew, TinyRotationStillRoundTrips) {
  for (double angle : {1e-11, 1e-9, 1e-6, 1e-3}) {
    const Line axis = Line::from_point_direction({0.3, -2, 1}, Vec3(1, 2, 2).normalized());
    const RigidTransform t = RigidTransform::translation_along(axis.direction, 0.7) *
                             RigidTransform::rotation_about(axis, angle);
    const FiniteScrew s = FiniteScrew::from_transform(t);
    ASSERT_EQ(s.kind, ScrewKind::screw) << angle;
    EXPECT_NEAR(s.angle, angle, 1e-15);
    EXPECT_LE(transform_distance(s.to_transform(), t), 1e-13) << angle;
  }
}

TEST(FiniteScrew, HalfTurnAxisIsDeterministic) {
  for (const Vec3& n : {Vec3(0, 0, 1), Vec3(0, 0, -1), Vec3(-1, 2, -2).normalized(), Vec3(1, -2, 2).normalized()}) {
    const Line axis = Line::from_point_direction({1, 1, 0}, n);
    const RigidTransform t = RigidTransform::rotation_about(axis, M_PI);
    const FiniteScrew s = FiniteScrew::from_transform(t);
    EXPECT_NEAR(s.angle, M_PI, 1e-12);
    Eigen::Index i = 0;
    s.axis.cwiseAbs().maxCoeff(&i);
    EXPECT_GT(s.axis[i], 0.0);
    EXPECT_NEAR(s.parkin_pitch(), 0.0, 1e-12);
    EXPECT_LE(transform_distance(s.to_transform(), t), 1e-14);
  }
}

TEST(FiniteScrew, InverseUndoesTheDisplacement) {
  test::RandomGeometry rnd(3);
  for (int i = 0; i < 100; ++i) {
    const FiniteScrew s = FiniteScrew::from_transform(rnd.transform(4));
    EXPECT_LE(transform_distance(s.inverse().to_transform() * s.to_transform(), RigidTransform::identity()), 1e-13);
  }
}

}  // namespace
}  // namespace screwmesh::geom
