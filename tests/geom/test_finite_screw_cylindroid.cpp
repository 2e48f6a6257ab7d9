// Finite screw cylindroid (Ramahi-Tokad): Example 1, the printed forms of eqs. (17)-(23), and the
// closed forms (eq. 19) against the general route (eqs. 13-16).
#include <gtest/gtest.h>

#include <algorithm>
#include <vector>

#include "random_geometry.h"
#include "screwmesh/geom/finite_screw_cylindroid.h"
#include "screwmesh/core/error.h"

namespace screwmesh::geom {
using screwmesh::core::InputError;
namespace {

const double kSin60 = std::sqrt(3.0) / 2.0;

// Example 1, already in Sticher's frame (q = 2): d = 8, h = 2, β = π/3.
FiniteScrewCylindroid example1() {
  return FiniteScrewCylindroid({0, kSin60, 0.5}, {8, 2 * kSin60, 1}, {0, -kSin60, 0.5},
                               {-8, -4 * kSin60, 2});
}

TEST(FiniteScrewCylindroidExample1, ConstantsOfEq35) {
  const auto f = example1();
  EXPECT_NEAR(f.d(), 8.0, 1e-14);
  EXPECT_NEAR(f.h(), 2.0, 1e-14);
  EXPECT_NEAR(f.beta(), M_PI / 3, 1e-15);
  // docs/conventions.md, misprint 4: 2β = atan2(|g1 × g2|, g1·g2), not atan of the absolute value (which gives π/6).
  EXPECT_NEAR(2 * f.beta(), std::atan2(f.g1().cross(f.g2()).norm(), f.g1().dot(f.g2())), 1e-15);
  // The example is given in Sticher's frame: the frame is the identity.
  const RigidTransform s = f.sticher_to_world();
  EXPECT_LE((s.rotation - Mat3::Identity()).cwiseAbs().maxCoeff(), 1e-15);
  EXPECT_LE(s.translation.norm(), 1e-14);
}

TEST(FiniteScrewCylindroidExample1, PrintedInputDigits) {
  // The paper prints five digits; the constants come out to those digits.
  const FiniteScrewCylindroid f({0, 0.86602, 0.5}, {8, 1.73205, 1}, {0, -0.86602, 0.5},
                                {-8, -3.4641, 2});
  EXPECT_NEAR(f.d(), 8.0, 1e-4);
  EXPECT_NEAR(f.h(), 2.0, 1e-4);
  EXPECT_NEAR(f.beta(), M_PI / 3, 1e-5);
}

TEST(FiniteScrewCylindroidExample1, VerifiedNumbers) {
  const auto f = example1();
  EXPECT_NEAR(f.y1(), -3.324270200567649, 1e-13);
  EXPECT_NEAR(f.y2(), 1.303544258403959, 1e-13);
  EXPECT_NEAR(f.y_mid(), -1.010363, 5e-7);
  EXPECT_NEAR(f.y_mid(), -2.0 * (0.75 + 1) / (4 * kSin60), 1e-14);
  const auto e = f.central_slopes();
  EXPECT_NEAR(e[0], 32.031220, 5e-7);
  EXPECT_NEAR(e[1], -0.031220, 5e-7);
  EXPECT_NEAR(e[0] * e[1], -1.0, 1e-12);
  EXPECT_NEAR(f.nodal_y(0.0), -1.154701, 5e-7);
  EXPECT_NEAR(f.nodal_y(M_PI), -0.866025, 5e-7);
  EXPECT_NEAR(f.parkin_pitch(0.0), -4.618802, 5e-7);
  EXPECT_NEAR(f.parkin_pitch(M_PI), 0.0, 1e-15);
}

TEST(FiniteScrewCylindroidExample1, EndsAreTheExtremesOfY) {
  const auto f = example1();
  // eq. (22) as printed; docs/conventions.md, misprint 6: the '+' root gives Y1 (the minimum), the '−' root Y2.
  const double d = 8, h = 2, sb = kSin60, cb = 0.5, r = std::sqrt(h * h * cb * cb + 4 * d * d);
  const double tan_minus = (-h * sb * cb - sb * r) / (2 * d), tan_plus = (-h * sb * cb + sb * r) / (2 * d);
  EXPECT_NEAR(f.nodal_y(2 * std::atan(tan_plus)), f.y1(), 1e-13);
  EXPECT_NEAR(f.nodal_y(2 * std::atan(tan_minus)), f.y2(), 1e-13);
  EXPECT_NEAR(std::tan(f.alpha_y1() / 2), tan_plus, 1e-13);
  EXPECT_NEAR(std::tan(f.alpha_y2() / 2), tan_minus, 1e-13);
  // The printed closed forms of Y1, Y2 (eq. 22).
  EXPECT_NEAR(f.y1(), -h * sb / 2 - d * d * cb / (sb * (r - h * cb)), 1e-13);
  EXPECT_NEAR(f.y2(), -h * sb / 2 + d * d * cb / (sb * (r + h * cb)), 1e-13);
  // Brute force: no generator leaves [Y1, Y2], and both ends are reached.
  double lo = 1e300, hi = -1e300;
  for (int i = 0; i <= 200000; ++i) {
    const double y = f.nodal_y(-M_PI + 2 * M_PI * i / 200000.0);
    lo = std::min(lo, y);
    hi = std::max(hi, y);
  }
  EXPECT_NEAR(lo, f.y1(), 1e-8);
  EXPECT_NEAR(hi, f.y2(), 1e-8);
  EXPECT_NEAR(f.end_point(0).y(), f.y1(), 1e-14);
  EXPECT_NEAR(f.end_point(1).y(), f.y2(), 1e-14);
  EXPECT_NEAR(f.half_length(), (f.y2() - f.y1()) / 2, 1e-14);
}

TEST(FiniteScrewCylindroidExample1, TwoGeneratorsThroughEachY) {
  const auto f = example1();
  const double d = 8, h = 2, sb = kSin60, cb = 0.5;
  for (double y : {-3.3, -2.0, -1.010363, 0.0, 1.3}) {
    // eq. (23) as printed.
    const double a = h * sb + 2 * y;
    const double disc = 4 * d * d * cb * cb - 4 * a * (h * sb + 2 * y * sb * sb);
    ASSERT_GE(disc, 0.0) << y;
    std::array<double, 2> printed{2 * std::atan((-2 * d * cb - std::sqrt(disc)) / (2 * a)),
                                  2 * std::atan((-2 * d * cb + std::sqrt(disc)) / (2 * a))};
    auto mine = f.alphas_at(y);
    std::sort(printed.begin(), printed.end());
    std::sort(mine.begin(), mine.end());
    for (int k = 0; k < 2; ++k) {
      EXPECT_NEAR(mine[k], printed[k], 1e-12) << y;
      EXPECT_NEAR(f.nodal_y(mine[k]), y, 1e-12) << y;
    }
  }
  EXPECT_THROW(f.alphas_at(1.4), InputError);
  EXPECT_THROW(f.alphas_at(-3.4), InputError);
}

TEST(FiniteScrewCylindroidExample1, CentralGeneratorsArePerpendicularAndMeetAtYmid) {
  const auto f = example1();
  const auto a = f.central_alphas();
  EXPECT_NEAR(f.direction(a[0]).dot(f.direction(a[1])), 0.0, 1e-15);
  for (int k = 0; k < 2; ++k) {
    EXPECT_NEAR(f.nodal_y(a[k]), f.y_mid(), 1e-13);
    EXPECT_NEAR(f.slope(a[k]), f.central_slopes()[k], 1e-10 * std::abs(f.central_slopes()[k]));
    EXPECT_NEAR((f.nodal_point(a[k]) - f.centre()).norm(), 0.0, 1e-13);
  }
  // The printed central slopes e_mid = (2d ± √(4d² + h² cos²β)) / (h cos β).
  EXPECT_NEAR(f.central_slopes()[0], (16 + std::sqrt(256 + 1.0)) / 1.0, 1e-12);
  EXPECT_NEAR(f.central_slopes()[1], (16 - std::sqrt(256 + 1.0)) / 1.0, 1e-12);
  EXPECT_GT(f.parkin_pitch(a[0]), f.parkin_pitch(a[1]));
  EXPECT_NEAR(f.parkin_pitch(a[0]), f.pitch_max(), 1e-13);
  EXPECT_NEAR(f.parkin_pitch(a[1]), f.pitch_min(), 1e-13);
}

TEST(FiniteScrewCylindroidExample1, MatricesOfEqs17And18) {
  const auto f = example1();
  const double b = M_PI / 3;
  Mat3 t12;
  t12 << 1, 0, 0, 0, std::cos(2 * b), -std::sin(2 * b), 0, std::sin(2 * b), std::cos(2 * b);
  EXPECT_LE((f.t12() - t12).cwiseAbs().maxCoeff(), 1e-15);
  EXPECT_LE((f.xi12() - Vec3(-16, -2 * std::sin(b), 2 * std::cos(b))).norm(), 1e-14);
  EXPECT_LE((f.t12() * f.g1() - f.g2()).norm(), 1e-15);
  for (double al : {-2.5, -0.3, 0.0, 1.1, 3.0}) {
    const double ca = std::cos(al), sa = std::sin(al), cb = std::cos(b), sb = std::sin(b);
    Mat3 t2;  // eq. (18), its [3,2] entry with the missing β restored (docs/conventions.md, misprint 9)
    t2 << ca, -sa * cb, -sa * sb, sa * cb, ca * cb * cb + sb * sb, (ca - 1) * cb * sb, sa * sb,
        (ca - 1) * cb * sb, ca * sb * sb + cb * cb;
    EXPECT_LE((f.t2(al) - t2).cwiseAbs().maxCoeff(), 1e-15) << al;
  }
}

TEST(FiniteScrewCylindroidExample1, PrintedClosedFormsOfEq19) {
  const auto f = example1();
  const double d = 8, h = 2, b = M_PI / 3, sb = std::sin(b), cb = std::cos(b);
  for (double al = -3.1; al <= 3.1; al += 0.05) {
    const double t = std::tan(al / 2), q = std::sqrt(sb * sb + t * t);
    const FiniteScrew s = f.screw(al);
    // cos θ with docs/conventions.md, misprint 2's sign, and the tan(θ/2) form.
    EXPECT_NEAR(std::cos(s.angle), cb * cb * std::cos(al) - sb * sb, 1e-14) << al;
    EXPECT_NEAR(std::tan(s.angle / 2), q / cb, 1e-12 * (1 + q / cb)) << al;
    EXPECT_LE((s.axis - (sb / q) * Vec3(1, 0, t / sb)).norm(), 1e-14) << al;
    EXPECT_NEAR(s.translation, cb / std::sin(s.angle) * (h * cb * std::sin(al) - 2 * d * sb * (1 + std::cos(al))),
                1e-11) << al;
    EXPECT_NEAR(s.translation, (h * cb * t - 2 * d * sb) / q, 1e-12) << al;
    const double y_sin = -(d * cb * std::sin(al) + h * sb) / ((1 + sb * sb) - std::cos(al) * cb * cb);
    const double y_tan = -(2 * d * cb * t + h * sb * (1 + t * t)) / (2 * (sb * sb + t * t));
    EXPECT_NEAR(f.nodal_y(al), y_sin, 1e-13) << al;
    EXPECT_NEAR(f.nodal_y(al), y_tan, 1e-13) << al;
    // In Sticher's frame ζ⊥ = (0, Yα, 0) (eq. 19), and e = tan(α/2)/sin β (eq. 20).
    EXPECT_LE((s.point - Vec3(0, y_tan, 0)).norm(), 1e-13) << al;
    EXPECT_NEAR(f.slope(al), t / sb, 1e-12 * (1 + std::abs(t)));
  }
}

double line_gap(const Line& a, const Line& b) {  // 0 iff the same oriented line
  return std::max((a.direction - b.direction).norm(), (a.moment - b.moment).norm());
}

TEST(FiniteScrewCylindroid, ClosedFormsAgreeWithGeneralRouteInRandomFrames) {
  test::RandomGeometry rnd(31);
  for (int i = 0; i < 300; ++i) {
    const double scale = std::pow(10.0, rnd.uniform(-1, 2));
    const Vec3 g1 = rnd.unit(), g2 = rnd.unit(), v1 = rnd.vec(scale), v2 = rnd.vec(scale);
    const FiniteScrewCylindroid f(g1, v1, g2, v2);
    for (double al : {-3.1, -2.0, -0.7, 0.0, 0.4, 1.5, 2.9}) {
      const FiniteScrew gen = f.screw_general(al), cf = f.screw(al);
      const double tol = 1e-12 * scale / f.sin_beta();
      ASSERT_NEAR(gen.angle, cf.angle, 1e-12 / f.sin_beta()) << i << " " << al;
      ASSERT_LE(line_gap(gen.axis_line(), cf.axis_line()), tol) << i << " " << al;
      ASSERT_NEAR(gen.translation, cf.translation, tol) << i << " " << al;
      ASSERT_NEAR(gen.parkin_pitch(), f.parkin_pitch(al), tol) << i << " " << al;
      // T1α = T2α T12 carries g1 onto g2; ξ1α = v2 − T1α v1.
      ASSERT_LE((f.t1(al) * g1 - g2).norm(), 1e-14);
      ASSERT_LE((f.displacement(al).translation - f.xi1(al)).norm(), 1e-13 * scale);
    }
  }
}

TEST(FiniteScrewCylindroid, SticherFrameOfACanonicalTaskMovedAnywhere) {
  test::RandomGeometry rnd(47);
  for (int i = 0; i < 500; ++i) {
    const double b = rnd.uniform(0.05, M_PI / 2 - 0.05), d = rnd.uniform(-5, 5), h = rnd.uniform(-5, 5),
                 q = rnd.uniform(-5, 5);
    const double sb = std::sin(b), cb = std::cos(b);
    const RigidTransform w = rnd.transform(20);
    const FiniteScrewCylindroid f(w.apply_vector({0, sb, cb}), w.apply_point({d, q * sb, q * cb}),
                                  w.apply_vector({0, -sb, cb}),
                                  w.apply_point({-d, -(q + h) * sb, (q + h) * cb}));
    ASSERT_NEAR(f.beta(), b, 1e-14);
    ASSERT_NEAR(f.d(), d, 1e-12);
    ASSERT_NEAR(f.h(), h, 1e-11);
    const RigidTransform s = f.sticher_to_world();
    ASSERT_LE((s.rotation - w.rotation).cwiseAbs().maxCoeff(), 1e-14);
    ASSERT_LE((s.translation - w.translation).norm(), 1e-11);
    const Vec3 o = f.world_to_sticher().apply_point(f.nodal_point(0.8));
    ASSERT_LE(std::abs(o.x()) + std::abs(o.z()), 1e-11);
    ASSERT_NEAR(o.y(), f.nodal_y(0.8), 1e-11);
  }
}

TEST(FiniteScrewCylindroid, SampledGeneratorsEqualTheEvaluator) {
  test::RandomGeometry rnd(61);
  for (int i = 0; i < 20; ++i) {
    const FiniteScrewCylindroid f(rnd.unit(), rnd.vec(10), rnd.unit(), rnd.vec(10));
    const int n = 1001;
    std::vector<Line> lines(n);
    f.sample_generators(-M_PI, 2 * M_PI / (n - 1), lines);
    for (int k = 0; k < n; ++k) {
      const Line g = f.generator(-M_PI + 2 * M_PI * k / (n - 1));
      ASSERT_LE((lines[k].direction - g.direction).norm(), 1e-14) << k;
      ASSERT_LE((lines[k].moment - g.moment).norm(), 1e-13 * 10 / f.sin_beta()) << k;
    }
  }
}

}  // namespace
}  // namespace screwmesh::geom
