// The cylindroid of two screws (Perez Gracia ch. 3): the printed examples of ch. 5, the closed forms
// against each other and against the eigenvalue route, the 2-system property, degenerate cases.
#include <gtest/gtest.h>

#include <Eigen/SVD>

#include "random_geometry.h"
#include "screwmesh/geom/finite_screw.h"
#include "screwmesh/core/error.h"
#include "screwmesh/geom/principal_screws.h"
#include "screwmesh/geom/two_screw_cylindroid.h"

namespace screwmesh::geom {
using screwmesh::core::InputError;
namespace {

constexpr double kDeg = M_PI / 180.0;

// A row of Perez Gracia's ch. 5 tables as a screw with Parkin's pitch t / (2 tan(θ/2)) (docs/conventions.md).
Screw table_screw(const Vec3& direction, const Vec3& location, double angle_deg, double t) {
  return Screw::from_point_direction(location, direction, t / (2.0 * std::tan(0.5 * angle_deg * kDeg)));
}

Screw tsai_roth_s12() { return table_screw({0, 0, 1}, {0, 0, 0}, 40, 0.8); }
Screw tsai_roth_s13() {
  return table_screw({std::sin(30 * kDeg), 0, std::cos(30 * kDeg)}, {0, 1, 0}, 70, 0.6);
}

Eigen::Matrix<double, 6, 1> six(const DualVector& s) {
  Eigen::Matrix<double, 6, 1> v;
  v << s.re, s.du;
  return v;
}

TEST(TwoScrewCylindroid, TsaiRothPrincipalAxes) {
  const auto c = TwoScrewCylindroid::from_screws(tsai_roth_s12(), tsai_roth_s13());
  EXPECT_NEAR(c.z0, 1.0807103604, 1e-10);     // docs/conventions.md; printed r_zx = 1.080710362
  EXPECT_NEAR(c.sigma, 1.1142826553, 1e-10);  // docs/conventions.md; printed r_σ = 1.114282655
  EXPECT_NEAR(c.pitch_min, 0.425736, 5e-7);
  EXPECT_NEAR(c.pitch_max, 2.833750, 5e-7);
  EXPECT_NEAR(c.delta, 30 * kDeg, 1e-15);
  EXPECT_NEAR(c.d, 1.0, 1e-15);
  EXPECT_EQ(c.kind, CylindroidKind::cylindroid);
  // rpS12, rpS13: the two axes in the principal frame (real part | moment), printed to 10 digits
  const RigidTransform to_principal = c.principal_frame.inverse();
  const Line s12 = to_principal.apply(c.screw_a.axis), s13 = to_principal.apply(c.screw_b.axis);
  const Vec3 d12(.8487701344, -.5287620059, 0), m12(-.5714385788, -.9172746792, 0);
  const Vec3 d13(.9994375015, -.0335362626, 0), m13(-.00270672389, -.0806649625, 0);
  EXPECT_LE((s12.direction - d12).norm(), 1e-9);
  EXPECT_LE((s13.direction - d13).norm(), 1e-9);
  // the printed moments carry Maple's z0 = 1.080710362, 1.6e-9 off the verified value
  EXPECT_LE((s12.moment - m12).norm(), 2e-9);
  EXPECT_LE((s13.moment - m13).norm(), 2e-9);
}

TEST(TwoScrewCylindroid, SecondExampleOnTheConsistentReading) {
  // docs/conventions.md, misprint 8: δ = 60°, d = 2.5 reproduces the printed rσ and rzs.
  const Screw s12 = table_screw({1, 0, 0}, {0, 0, 0}, 30, 0.5);
  const Screw s13 = table_screw({std::cos(60 * kDeg), std::sin(60 * kDeg), 0}, {0, 0, 2.5}, 90, 0.2);
  const auto c = TwoScrewCylindroid::from_screws(s12, s13);
  EXPECT_NEAR(c.sigma, 1.368832673, 1e-9);
  EXPECT_NEAR(c.z0, 1.490470054, 1e-9);
  EXPECT_NEAR(c.delta, 60 * kDeg, 1e-15);
  EXPECT_NEAR(c.d, 2.5, 1e-15);
}

TEST(TwoScrewCylindroid, PrincipalFrameConventions) {
  const auto c = TwoScrewCylindroid::from_screws(tsai_roth_s12(), tsai_roth_s13());
  const Mat3& r = c.principal_frame.rotation;
  EXPECT_LE((r.transpose() * r - Mat3::Identity()).norm(), 1e-15);
  EXPECT_NEAR(r.determinant(), 1.0, 1e-15);
  const Vec3 sa = c.screw_a.axis.direction, sb = c.screw_b.axis.direction;
  EXPECT_LE((c.nodal_direction() - sa.cross(sb).normalized()).norm(), 1e-15);
  // X is s_A turned by +σ/2 about Z, and it is the minimum-pitch axis
  EXPECT_NEAR(std::atan2(sa.cross(c.min_axis_direction()).dot(c.nodal_direction()),
                         sa.dot(c.min_axis_direction())), 0.5 * c.sigma, 1e-15);
  EXPECT_NEAR(c.min_pitch_axis().pitch, c.pitch_min, 1e-15);
  EXPECT_NEAR(c.max_pitch_axis().pitch, c.pitch_max, 1e-15);
  EXPECT_LE((c.centre() - (c.foot_a + c.z0 * c.nodal_direction())).norm(), 1e-15);
  // S_A passes through the world origin along z; its foot on the common normal is the origin
  EXPECT_LE(c.foot_a.norm(), 1e-15);
}

struct RandomPair {
  Screw a, b;
  double scale;
};

RandomPair random_pair(test::RandomGeometry& rnd) {
  const double scale = std::pow(10.0, rnd.uniform(-1, 2));
  return {Screw{rnd.line(scale), rnd.uniform(-scale, scale)}, Screw{rnd.line(scale), rnd.uniform(-scale, scale)},
          scale};
}

TEST(TwoScrewCylindroid, EveryGeneratorIsTheCombinationOfEq38) {
  test::RandomGeometry rnd(31);
  for (int i = 0; i < 2000; ++i) {
    const auto [a, b, scale] = random_pair(rnd);
    const auto c = TwoScrewCylindroid::from_screws(a, b);
    const double theta = rnd.uniform(-M_PI, M_PI);
    const auto [ka, kb] = c.combination(theta);
    const DualVector sum = ka * a.dual_vector() + kb * b.dual_vector();
    const DualVector g = c.generator(theta).dual_vector();
    const double tol = 1e-12 * scale * (1.0 + std::abs(ka) + std::abs(kb));
    ASSERT_LE((g.re - sum.re).norm(), tol) << i;
    ASSERT_LE((g.du - sum.du).norm(), tol) << i;
  }
}

TEST(TwoScrewCylindroid, GeneratorsSpanRankTwoAndMeetTheNodalLine) {
  test::RandomGeometry rnd(37);
  for (int i = 0; i < 300; ++i) {
    const auto [a, b, scale] = random_pair(rnd);
    const auto c = TwoScrewCylindroid::from_screws(a, b);
    Eigen::Matrix<double, 6, 42> m;
    m.col(0) = six(a.dual_vector());
    m.col(1) = six(b.dual_vector());
    const Line nodal = c.nodal_line();
    for (int k = 0; k < 40; ++k) {
      const Screw g = c.generator(M_PI * k / 40.0);
      m.col(2 + k) = six(g.dual_vector());
      // meets the nodal line at right angles: reciprocal product of the lines is 0, angle 90°
      ASSERT_NEAR(g.axis.direction.dot(nodal.direction), 0.0, 1e-14);
      ASSERT_NEAR(g.axis.direction.dot(nodal.moment) + g.axis.moment.dot(nodal.direction), 0.0,
                  1e-12 * scale);
    }
    m.bottomRows<3>() /= scale;  // make the moments commensurate with the directions
    const Eigen::JacobiSVD<decltype(m)> svd(m);
    ASSERT_LE(svd.singularValues()(2) / svd.singularValues()(0), 1e-12) << i;
    ASSERT_GE(svd.singularValues()(1) / svd.singularValues()(0), 1e-6) << i;
  }
}

TEST(TwoScrewCylindroid, ClosedFormsAgree) {
  test::RandomGeometry rnd(41);
  for (int i = 0; i < 1000; ++i) {
    const auto [a, b, scale] = random_pair(rnd);
    const auto c = TwoScrewCylindroid::from_screws(a, b);
    const double dp = b.pitch - a.pitch, cot = 1.0 / std::tan(c.delta), tol = 1e-11 * scale;
    // invariants, eq. (3.17), and the extremes of eq. (3.16)
    ASSERT_NEAR(c.pitch_max + c.pitch_min, a.pitch + b.pitch + c.d * cot, tol);
    ASSERT_NEAR(c.pitch_max - c.pitch_min, std::hypot(dp, c.d) / std::sin(c.delta), tol);
    ASSERT_NEAR(c.pitch_max, a.pitch + c.amplitude * (std::cos(c.sigma) + 1.0), tol);
    ASSERT_NEAR(c.pitch_min, a.pitch + c.amplitude * (std::cos(c.sigma) - 1.0), tol);
    // eq. (3.12): A sin σ and A cos σ
    ASSERT_NEAR(2.0 * c.amplitude * std::sin(c.sigma), c.d - dp * cot, tol);
    ASSERT_NEAR(2.0 * c.amplitude * std::cos(c.sigma), c.d * cot + dp, tol);
    // eq. (3.21): z0 is the middle of z_min, z_max
    const double zmax = c.amplitude * (std::sin(c.sigma) + 1.0), zmin = c.amplitude * (std::sin(c.sigma) - 1.0);
    ASSERT_NEAR(c.z0, 0.5 * (zmax + zmin), tol);
    for (int k = 0; k < 8; ++k) {
      const double t = rnd.uniform(-M_PI, M_PI), s = std::sin(t), co = std::cos(t);
      // eq. (3.11) with docs/conventions.md, misprint 1 corrected
      const double p311 = (b.pitch + c.d * cot) * s * s + (dp * cot - c.d) * co * s + a.pitch * co * co;
      const double z311 = (c.d - dp * cot) * s * s + (dp + c.d * cot) * co * s;
      const Screw g = c.generator(t);
      const double z_g = (g.axis.point() - c.foot_a).dot(c.nodal_direction());
      ASSERT_NEAR(c.pitch_at(t), p311, tol);
      ASSERT_NEAR(c.distance_at(t), z311, tol);
      ASSERT_NEAR(g.pitch, p311, tol);
      ASSERT_NEAR(z_g, z311, tol);
      ASSERT_NEAR(c.circle_residual(g.pitch, z_g), 0.0, 1e-10 * scale * scale);  // eq. (3.18)
      ASSERT_GE(z_g, zmin - tol);
      ASSERT_LE(z_g, zmax + tol);
      // eq. (3.24) on points of the generator, and eq. (3.22)
      const Vec3 p = g.axis.point_at(rnd.uniform(-2, 2) * scale);
      ASSERT_NEAR(c.canonical_residual(p), 0.0, 1e-10 * scale * scale * scale);
      const double phi = t - 0.5 * c.sigma;
      ASSERT_NEAR(z_g - c.z0, 0.5 * (c.pitch_max - c.pitch_min) * std::sin(2.0 * phi), tol);
    }
    // the generators at θ = 0 and θ = δ are S_A and S_B themselves
    ASSERT_LE((c.generator(0.0).axis.moment - a.axis.moment).norm(), 1e-12 * scale);
    ASSERT_LE((c.generator(c.delta).axis.moment - b.axis.moment).norm(), 1e-12 * scale);
    ASSERT_LE((c.generator(c.delta).axis.direction - b.axis.direction).norm(), 1e-13);
    ASSERT_NEAR(c.generator(c.delta).pitch, b.pitch, tol);
  }
}

TEST(TwoScrewCylindroid, PitchExtremesAtThePrincipalAxes) {
  test::RandomGeometry rnd(43);
  for (int i = 0; i < 200; ++i) {
    const auto [a, b, scale] = random_pair(rnd);
    const auto c = TwoScrewCylindroid::from_screws(a, b);
    double lo = INFINITY, hi = -INFINITY;
    for (int k = 0; k < 720; ++k) {
      const double p = c.generator(M_PI * k / 720.0).pitch;
      lo = std::min(lo, p);
      hi = std::max(hi, p);
    }
    ASSERT_GE(lo, c.pitch_min - 1e-12 * scale);
    ASSERT_LE(hi, c.pitch_max + 1e-12 * scale);
    ASSERT_NEAR(lo, c.pitch_min, 1e-4 * (c.pitch_max - c.pitch_min) + 1e-12 * scale);
    // stationary at the principal axes (P'(φ) = 2A sin 2φ vanishes at 0, π/2) and perpendicular
    const double h = 1e-4;
    for (double phi : {0.0, 0.5 * M_PI}) {
      const double slope = (c.principal_generator(phi + h).pitch - c.principal_generator(phi - h).pitch) / (2 * h);
      ASSERT_NEAR(slope, 0.0, 1e-6 * scale);
    }
    ASSERT_NEAR(c.min_pitch_axis().axis.direction.dot(c.max_pitch_axis().axis.direction), 0.0, 1e-15);
  }
}

TEST(TwoScrewCylindroid, EigenvalueRouteAgrees) {
  test::RandomGeometry rnd(47);
  for (int i = 0; i < 1000; ++i) {
    const auto [a, b, scale] = random_pair(rnd);
    const auto c = TwoScrewCylindroid::from_screws(a, b);
    // any magnitudes: the 2-system does not depend on them
    const auto e = principal_screws_by_eigen(a.dual_vector(rnd.uniform(0.1, 5)), b.dual_vector(rnd.uniform(-5, -0.1)));
    const double tol = 1e-10 * scale;
    ASSERT_NEAR(e.pitch[0], c.pitch_min, tol);
    ASSERT_NEAR(e.pitch[1], c.pitch_max, tol);
    const Line x = e.screw[0].axis(), y = e.screw[1].axis();
    const double sx = x.direction.dot(c.min_axis_direction()) > 0 ? 1.0 : -1.0;
    const double sy = y.direction.dot(c.max_axis_direction()) > 0 ? 1.0 : -1.0;
    ASSERT_LE((sx * x.direction - c.min_axis_direction()).norm(), 1e-9);
    ASSERT_LE((sy * y.direction - c.max_axis_direction()).norm(), 1e-9);
    ASSERT_LE((sx * x.moment - c.min_pitch_axis().axis.moment).norm(), tol);
    ASSERT_LE((sy * y.moment - c.max_pitch_axis().axis.moment).norm(), tol);
  }
}

TEST(TwoScrewCylindroid, IndependentOfTheWorldFrame) {
  test::RandomGeometry rnd(53);
  for (int i = 0; i < 500; ++i) {
    const auto [a, b, scale] = random_pair(rnd);
    const RigidTransform t = rnd.transform(scale);
    const auto c = TwoScrewCylindroid::from_screws(a, b);
    const auto m = TwoScrewCylindroid::from_screws({t.apply(a.axis), a.pitch}, {t.apply(b.axis), b.pitch});
    ASSERT_NEAR(m.sigma, c.sigma, 1e-10);
    ASSERT_NEAR(m.z0, c.z0, 1e-11 * scale);
    ASSERT_NEAR(m.pitch_max, c.pitch_max, 1e-11 * scale);
    const RigidTransform moved = t * c.principal_frame;
    ASSERT_LE((moved.rotation - m.principal_frame.rotation).norm(), 1e-10);
    ASSERT_LE((moved.translation - m.principal_frame.translation).norm(), 1e-10 * scale);
  }
}

// A screw on a given line through point p along u.
Screw screw(const Vec3& p, const Vec3& u, double pitch) { return Screw::from_point_direction(p, u, pitch); }

TEST(TwoScrewCylindroid, ParallelAxesAreRefused) {
  const Vec3 z(0, 0, 1);
  for (const Vec3& dir : {z, Vec3(-z)}) {
    try {
      TwoScrewCylindroid::from_screws(screw({0, 0, 0}, z, 0.5), screw({1, 0, 0}, dir, 0.2));
      FAIL() << "parallel axes accepted";
    } catch (const core::InputError& e) {
      EXPECT_EQ(e.field_path, "screws[1]");
      EXPECT_NE(std::string(e.what()).find("parallel"), std::string::npos) << e.what();
    }
  }
  // coaxial with another pitch: a 1-parameter family of screws on one line
  try {
    TwoScrewCylindroid::from_screws(screw({0, 0, 0}, z, 0.5), screw({0, 0, 3}, -z, 0.2));
    FAIL();
  } catch (const core::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("coaxial"), std::string::npos) << e.what();
  }
}

TEST(TwoScrewCylindroid, IdenticalScrewsAreRefused) {
  const Screw s = screw({1, 2, 3}, Vec3(1, 1, 0).normalized(), 0.7);
  for (const Screw& t : {s, Screw{s.axis.reversed(), s.pitch}}) {
    try {
      TwoScrewCylindroid::from_screws(s, t);
      FAIL();
    } catch (const core::InputError& e) {
      EXPECT_EQ(e.field_path, "screws[1]");
      EXPECT_NE(std::string(e.what()).find("same screw"), std::string::npos) << e.what();
    }
  }
  EXPECT_THROW(TwoScrewCylindroid::from_screws(s, Screw{s.axis, NAN}), InputError);
  EXPECT_THROW(TwoScrewCylindroid::from_screws(s, Screw{Line{Vec3::Zero(), Vec3::Zero()}, 0}), InputError);
}

TEST(TwoScrewCylindroid, NearlyParallelAxesStillAProperCylindroid) {
  // sin δ = 1e-6: a huge cylindroid, but its numbers stay consistent with eq. (3.17)
  const double e = 1e-6;
  const auto c = TwoScrewCylindroid::from_screws(screw({0, 0, 0}, {1, 0, 0}, 0.1),
                                                 screw({0, 0, 1}, {std::cos(e), std::sin(e), 0}, 0.3));
  EXPECT_NEAR(c.d, 1.0, 1e-15);
  EXPECT_NEAR(c.pitch_max - c.pitch_min, std::hypot(0.2, 1.0) / std::sin(e), 1e-6);
  EXPECT_NEAR(c.pitch_max + c.pitch_min, 0.4 + 1.0 / std::tan(e), 1e-6);
  const auto [ka, kb] = c.combination(0.3);
  const DualVector sum = ka * c.screw_a.dual_vector() + kb * c.screw_b.dual_vector();
  const DualVector g = c.generator(0.3).dual_vector();
  EXPECT_LE((g.du - sum.du).norm(), 1e-9 * (std::abs(ka) + std::abs(kb)));
}

TEST(TwoScrewCylindroid, EqualPitchesOnIntersectingAxesGiveAPencil) {
  const Vec3 o(1, -2, 0.5);
  const auto c = TwoScrewCylindroid::from_screws(screw(o, {1, 0, 0}, 0.4), screw(o, Vec3(1, 1, 1).normalized(), 0.4));
  EXPECT_EQ(c.kind, CylindroidKind::pencil);
  EXPECT_EQ(c.amplitude, 0.0);
  EXPECT_EQ(c.sigma, 0.0);
  EXPECT_NEAR(c.pitch_max, 0.4, 1e-15);
  EXPECT_NEAR(c.pitch_min, 0.4, 1e-15);
  EXPECT_LE((c.centre() - o).norm(), 1e-15);
  EXPECT_LE((c.ends()[0] - c.ends()[1]).norm(), 0.0);
  EXPECT_LE((c.min_axis_direction() - Vec3(1, 0, 0)).norm(), 1e-15);
  for (int k = 0; k < 12; ++k) {  // every generator: through o, in the plane, pitch 0.4
    const Screw g = c.generator(k * 0.3);
    EXPECT_LE(g.axis.distance_to(o), 1e-15);
    EXPECT_NEAR(g.axis.direction.dot(c.nodal_direction()), 0.0, 1e-15);
    EXPECT_NEAR(g.pitch, 0.4, 1e-15);
    const auto [ka, kb] = c.combination(k * 0.3);
    const DualVector sum = ka * c.screw_a.dual_vector() + kb * c.screw_b.dual_vector();
    EXPECT_LE((g.dual_vector().du - sum.du).norm(), 1e-14 * (1 + std::abs(ka) + std::abs(kb)));
  }
  // the limit is continuous: a pitch difference of 1e-9 gives a cylindroid of that size
  const auto near = TwoScrewCylindroid::from_screws(screw(o, {1, 0, 0}, 0.4), screw(o, {0, 1, 0}, 0.4 + 1e-9));
  EXPECT_EQ(near.kind, CylindroidKind::cylindroid);
  EXPECT_NEAR(near.pitch_max - near.pitch_min, 1e-9, 1e-15);
  EXPECT_NEAR(near.pitch_min, 0.4, 1e-15);
}

}  // namespace
}  // namespace screwmesh::geom
