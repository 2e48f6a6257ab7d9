// Composition and relative screws: screw matrices against SCREWAXIS2's dual Rodrigues formula.
#include <gtest/gtest.h>

#include "random_geometry.h"
#include "transform_distance.h"
#include "screwmesh/geom/dual_quaternion.h"
#include "screwmesh/geom/screw_composition.h"

namespace screwmesh::geom {
namespace {

using test::transform_distance;

TEST(ScrewComposition, KnownTranslationThenQuarterTurn) {
  // first 2 along x, then a quarter turn about z: a quarter turn about z through (−1, 1, 0)
  const FiniteScrew a = FiniteScrew::from_transform(RigidTransform::translation_along({1, 0, 0}, 2.0));
  const FiniteScrew b = FiniteScrew::from_axis(Line::from_point_direction({0, 0, 0}, {0, 0, 1}), M_PI / 2, 0.0);
  for (const FiniteScrew& c : {compose(a, b), finite_screw_from_half_tangent(compose_half_tangent(
                                                  half_tangent_screw(a), half_tangent_screw(b)))}) {
    EXPECT_EQ(c.kind, ScrewKind::screw);
    EXPECT_NEAR(c.angle, M_PI / 2, 1e-15);
    EXPECT_NEAR(c.translation, 0.0, 1e-15);
    EXPECT_LE((c.axis - Vec3(0, 0, 1)).norm(), 1e-15);
    EXPECT_LE((c.point - Vec3(-1, 1, 0)).norm(), 1e-15);
  }
}

TEST(ScrewComposition, BothRoutesAgreeOnRandomDisplacements) {
  test::RandomGeometry rnd(31337);
  double worst = 0.0;
  for (int i = 0; i < 10000; ++i) {
    const FiniteScrew a = FiniteScrew::from_transform(rnd.transform(5));
    const FiniteScrew b = FiniteScrew::from_transform(rnd.transform(5));
    const FiniteScrew by_matrix = compose(a, b);
    const FiniteScrew by_screw =
        finite_screw_from_half_tangent(compose_half_tangent(half_tangent_screw(a), half_tangent_screw(b)));
    ASSERT_EQ(by_screw.kind, ScrewKind::screw);
    // tan(θ/2) of each factor and of the result magnifies rounding: scale the tolerance by it
    const auto grow = [](double angle) { return 1.0 + std::pow(std::tan(0.5 * angle), 2); };
    const double tol = 1e-13 * grow(a.angle) * grow(b.angle) * grow(by_matrix.angle);
    const double err = transform_distance(by_screw.to_transform(), by_matrix.to_transform()) / 5.0;
    ASSERT_LE(err, tol) << i;
    ASSERT_NEAR(by_screw.angle, by_matrix.angle, tol);
    ASSERT_NEAR(by_screw.translation, by_matrix.translation, 5.0 * tol);
    worst = std::max(worst, err / tol);
  }
  EXPECT_LT(worst, 1.0);
  // and the product of screw matrices is that of dual quaternions (Perez Gracia ch. 2)
  for (int i = 0; i < 1000; ++i) {
    const FiniteScrew a = FiniteScrew::from_transform(rnd.transform(5));
    const FiniteScrew b = FiniteScrew::from_transform(rnd.transform(5));
    const DualQuaternion q = DualQuaternion::from_finite_screw(b) * DualQuaternion::from_finite_screw(a);
    ASSERT_LE(transform_distance(q.to_transform(), compose(a, b).to_transform()), 1e-13 * 5);
  }
}

TEST(ScrewComposition, RelativeScrewCarriesAToB) {
  test::RandomGeometry rnd(8);
  for (int i = 0; i < 1000; ++i) {
    const RigidTransform p1 = rnd.transform(4), pi = rnd.transform(4);
    const FiniteScrew d = relative_screw(p1, pi);
    ASSERT_LE(transform_distance(d.to_transform() * p1, pi), 1e-12 * 4);
    // the same by SCREWAXIS2 with the inverse of the first: tan(θ̂/2) ŝ of a⁻¹ is −tan(θ̂/2) ŝ
    const DualVector s1 = half_tangent_screw(FiniteScrew::from_transform(p1));
    const DualVector si = half_tangent_screw(FiniteScrew::from_transform(pi));
    const FiniteScrew by_screw = finite_screw_from_half_tangent(compose_half_tangent(-s1, si));
    const double t = std::tan(0.5 * d.angle);
    if (t > 1e3) continue;  // the composite is within 2e-3 rad of a half turn, where S_c is infinite
    ASSERT_LE(transform_distance(by_screw.to_transform(), d.to_transform()),
              1e-11 * (1 + t * t) * (1 + s1.re.squaredNorm()) * (1 + si.re.squaredNorm())) << i;
  }
}

TEST(ScrewComposition, HalfTangentScrewRoundTripAndPitch) {
  test::RandomGeometry rnd(12);
  for (int i = 0; i < 1000; ++i) {
    const FiniteScrew s = FiniteScrew::from_transform(rnd.transform(5));
    const DualVector k = half_tangent_screw(s);
    const double t = std::tan(0.5 * s.angle);
    ASSERT_NEAR(k.magnitude().re, t, 1e-15 * (1 + t * t));
    ASSERT_NEAR(k.pitch(), s.translation / std::sin(s.angle), 1e-12 * (1 + t * t) * (1 + 1 / t));
    const FiniteScrew back = finite_screw_from_half_tangent(k);
    ASSERT_NEAR(back.angle, s.angle, 1e-14);
    ASSERT_NEAR(back.translation, s.translation, 1e-13 * (1 + t * t) * (1 + 1 / t));
    ASSERT_LE((back.point - s.point).norm(), 1e-13 * (1 + t * t) * (1 + 1 / t));
    ASSERT_LE((back.axis - s.axis).norm(), 1e-15);
  }
}

TEST(ScrewComposition, TranslationsAndIdentityHaveHalfTangentScrews) {
  const FiniteScrew slide = FiniteScrew::from_transform(RigidTransform::translation_along({0, 0.6, 0.8}, 3.0));
  const DualVector k = half_tangent_screw(slide);
  EXPECT_EQ(k.re.norm(), 0.0);
  EXPECT_LE((k.du - Vec3(0, 0.9, 1.2)).norm(), 1e-15);
  const FiniteScrew back = finite_screw_from_half_tangent(k);
  EXPECT_EQ(back.kind, ScrewKind::translation);
  EXPECT_NEAR(back.translation, 3.0, 1e-15);
  EXPECT_EQ(finite_screw_from_half_tangent(half_tangent_screw(FiniteScrew{})).kind, ScrewKind::identity);
  // two translations compose by adding: S_b × S_a and S_b·S_a vanish
  const FiniteScrew other = FiniteScrew::from_transform(RigidTransform::translation_along({1, 0, 0}, 4.0));
  const FiniteScrew sum = finite_screw_from_half_tangent(compose_half_tangent(k, half_tangent_screw(other)));
  EXPECT_NEAR(sum.translation, 5.0, 1e-15);
  EXPECT_LE(transform_distance(sum.to_transform(), compose(slide, other).to_transform()), 1e-15);
}

TEST(ScrewComposition, ComposingWithTheInverseGivesTheIdentity) {
  test::RandomGeometry rnd(21);
  for (int i = 0; i < 200; ++i) {
    const FiniteScrew s = FiniteScrew::from_transform(rnd.transform(3));
    const FiniteScrew c = compose(s, s.inverse());
    ASSERT_TRUE(c.kind == ScrewKind::identity || c.kind == ScrewKind::translation);
    ASSERT_LE(c.translation, 1e-13);
    const DualVector k = half_tangent_screw(s);
    const DualVector z = compose_half_tangent(k, -k);
    ASSERT_LE(z.re.norm() + z.du.norm(), 1e-14 * (1 + k.re.squaredNorm()) * (1 + k.du.norm()));
  }
}

}  // namespace
}  // namespace screwmesh::geom
