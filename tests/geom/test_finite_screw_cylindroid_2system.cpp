// Finite screw cylindroid as a 2-system (Ramahi-Tokad sections 6-7, Example 2), and the property
// that every generator, as a finite twist, carries (g1, v1) onto (g2, v2).
#include <gtest/gtest.h>

#include <Eigen/SVD>
#include <vector>

#include "random_geometry.h"
#include "screwmesh/geom/finite_screw_cylindroid.h"
#include "screwmesh/geom/generator_combination.h"
#include "screwmesh/core/error.h"

namespace screwmesh::geom {
using screwmesh::core::InputError;
namespace {

const double kSin60 = std::sqrt(3.0) / 2.0;

FiniteScrewCylindroid example1() {
  return FiniteScrewCylindroid({0, kSin60, 0.5}, {8, 2 * kSin60, 1}, {0, -kSin60, 0.5},
                               {-8, -4 * kSin60, 2});
}

// A random task in a random world frame: random lines and points, moved by a random transform.
struct Task {
  Vec3 g1, v1, g2, v2;
  double scale;
};
Task random_task(test::RandomGeometry& rnd) {
  const double scale = std::pow(10.0, rnd.uniform(-2, 3));
  const RigidTransform w = rnd.transform(3 * scale);
  return {w.apply_vector(rnd.unit()), w.apply_point(rnd.vec(scale)), w.apply_vector(rnd.unit()),
          w.apply_point(rnd.vec(scale)), scale};
}

// The largest residual of the finite twist about generator α on (g1, v1) → (g2, v2).
double twist_residual(const FiniteScrewCylindroid& f, double alpha) {
  const RigidTransform t =
      FiniteScrew::from_axis(f.generator(alpha), f.angle(alpha), f.slide(alpha)).to_transform();
  return std::max((t.apply_point(f.v1()) - f.v2()).norm(),
                  (t.apply_vector(f.g1()) - f.g2()).norm() * std::max(f.v1().norm(), f.v2().norm()));
}

TEST(FiniteScrewCylindroidProperty, EveryGeneratorCarriesTheLineAndPoint) {
  test::RandomGeometry rnd(20261213);
  const double alphas[] = {-M_PI, -M_PI + 1e-9, -3.0, -1.0, 0.0, 0.5, 2.0, M_PI - 1e-3, M_PI - 1e-9, M_PI};
  for (int i = 0; i < 1000; ++i) {
    const Task k = random_task(rnd);
    const FiniteScrewCylindroid f(k.g1, k.v1, k.g2, k.v2);
    const double scale = std::max({k.v1.norm(), k.v2.norm(), (k.v1 - k.v2).norm()});
    for (double a : alphas) {
      ASSERT_LE(twist_residual(f, a), 1e-10 * scale) << i << " α=" << a << " β=" << f.beta();
      // Every generator is a perpendicular intersector of the nodal line.
      const Line nodal = f.nodal_line(), g = f.generator(a);
      ASSERT_NEAR(g.direction.dot(nodal.direction), 0.0, 1e-14);
      ASSERT_LE(nodal.distance_to(f.nodal_point(a)), 1e-12 * scale);
      ASSERT_LE(g.distance_to(f.nodal_point(a)), 1e-12 * scale);
    }
  }
}

TEST(FiniteScrewCylindroidProperty, NearTheHalfTurnGeneratorsConvergeToTheLimit) {
  const auto f = example1();
  const Line lim = f.generator_pi();
  EXPECT_LE((lim.direction - (f.g1() + f.g2()).normalized()).norm(), 1e-15);
  EXPECT_NEAR(f.nodal_y(M_PI), -2 * kSin60 / 2, 1e-15);
  EXPECT_NEAR(f.angle(M_PI), M_PI, 1e-15);
  // α = −π is the same line, reversed, with the same half turn.
  EXPECT_LE((f.generator(-M_PI).direction + lim.direction).norm(), 1e-15);
  EXPECT_LE((f.generator(-M_PI).moment + lim.moment).norm(), 1e-14);
  for (double eps : {1e-3, 1e-6, 1e-9, 1e-12, 1e-15}) {
    for (double sgn : {1.0, -1.0}) {
      const Line g = f.generator(sgn * (M_PI - eps));
      const double gap = std::max((g.direction - sgn * lim.direction).norm(),
                                  (g.moment - sgn * lim.moment).norm());
      // The generator turns at a finite rate in α: the gap is O(ε), not O(1/ε).
      EXPECT_LE(gap, 20.0 * eps + 1e-15) << eps;
      EXPECT_LE(twist_residual(f, sgn * (M_PI - eps)), 1e-13) << eps;
    }
  }
}

TEST(FiniteScrewCylindroid2System, ParkinPitchIsTheOnlyOneGivingRankTwo) {
  test::RandomGeometry rnd(5);
  for (int i = 0; i < 200; ++i) {
    const Task k = i == 0 ? Task{{0, kSin60, 0.5}, {8, 2 * kSin60, 1}, {0, -kSin60, 0.5}, {-8, -4 * kSin60, 2}, 10}
                          : random_task(rnd);
    const FiniteScrewCylindroid f(k.g1, k.v1, k.g2, k.v2);
    // Unit screws (n; m + p n) at 41 (12 for the random tasks) generators, three pitch measures.
    const int n = i == 0 ? 41 : 12;
    Eigen::Matrix<double, 6, Eigen::Dynamic> parkin(6, n), sine(6, n), cardinal(6, n);
    for (int j = 0; j < n; ++j) {
      const double a = -M_PI + 0.05 + (2 * M_PI - 0.1) * j / (n - 1);
      const FiniteScrew s = f.screw(a);
      const Line l = s.axis_line();
      auto col = [&](double p) {
        Eigen::Matrix<double, 6, 1> c;
        c << l.direction, l.moment + p * l.direction;
        return c;
      };
      parkin.col(j) = col(s.parkin_pitch());
      sine.col(j) = col(s.translation / std::sin(s.angle));
      cardinal.col(j) = col(s.pitch());
    }
    auto sv = [](const auto& m) { return Eigen::JacobiSVD<Eigen::MatrixXd>(m).singularValues(); };
    const auto sp = sv(parkin), ss = sv(sine), sc = sv(cardinal);
    ASSERT_LE(sp(2), 1e-12 * sp(0)) << i;
    if (i == 0) {  // docs/conventions.md: rank 2 with Parkin's pitch, 3 with t/sin θ, 4 with t/θ
      EXPECT_GT(ss(2), 1e-4 * ss(0));
      EXPECT_LE(ss(3), 1e-12 * ss(0));
      EXPECT_GT(sc(3), 1e-4 * sc(0));
    } else {
      ASSERT_GT(sc(2), 1e-9 * sc(0)) << i;
    }
  }
}

TEST(FiniteScrewCylindroid2System, BasisCombinationIsEveryUnitScrew) {
  test::RandomGeometry rnd(8);
  for (int i = 0; i < 500; ++i) {
    const Task k = random_task(rnd);
    const FiniteScrewCylindroid f(k.g1, k.v1, k.g2, k.v2);
    const double r4 = rnd.uniform(-3, 3);
    const DualVector a = f.basis_alpha_0(r4).dual_vector(), b = f.basis_alpha_pi(r4).dual_vector();
    for (double al : {-3.0, -1.2, 0.0, 0.3, 2.2, 3.1}) {
      const double e = f.slope(al);
      const DualVector mix = (1.0 / std::sqrt(1 + e * e)) * (a + e * b);  // eq. (34)
      const DualVector u = f.unit_screw(al, r4);
      const double tol = 1e-12 * (k.scale + std::abs(r4)) / f.sin_beta();
      ASSERT_LE((mix.re - u.re).norm(), 1e-13) << i;
      ASSERT_LE((mix.du - u.du).norm(), tol) << i;
      ASSERT_NEAR(u.pitch(), f.pitch_of_slope(e, r4), tol) << i;  // eq. (32) = eq. (33)
      ASSERT_NEAR(u.pitch(), f.screw_general(al).parkin_pitch() + r4, tol) << i;
    }
  }
}

TEST(FiniteScrewCylindroid2System, BasisScrewsStraightFromTheData) {
  // Section 7 with docs/conventions.md, misprint 5 and 7, evaluated from g1, g2, v1, v2 by the textbook closest points.
  test::RandomGeometry rnd(9);
  for (int i = 0; i < 300; ++i) {
    const Task k = random_task(rnd);
    const FiniteScrewCylindroid f(k.g1, k.v1, k.g2, k.v2);
    const Vec3 w = k.v1 - k.v2;
    const double b = k.g1.dot(k.g2), den = 1 - b * b;
    if (den < 1e-2) continue;  // the textbook formula itself loses digits there
    const double t1 = (b * k.g2.dot(w) - k.g1.dot(w)) / den, t2 = (k.g2.dot(w) - b * k.g1.dot(w)) / den;
    const Vec3 foot1 = k.v1 + t1 * k.g1, foot2 = k.v2 + t2 * k.g2, o = 0.5 * (foot1 + foot2);
    const Vec3 x = k.g1.cross(k.g2).normalized(), y = (k.g1 - k.g2).normalized();
    const double beta = 0.5 * std::atan2(k.g1.cross(k.g2).norm(), b);
    const double d = 0.5 * (foot1 - foot2).dot(x), h = -t2 + t1;  // (v2 − foot2)·g2 − (v1 − foot1)·g1
    const double tol = 1e-11 * k.scale;
    ASSERT_NEAR(f.d(), d, tol);
    ASSERT_NEAR(f.h(), h, tol);
    ASSERT_NEAR(f.beta(), beta, 1e-12);
    const Screw a = f.basis_alpha_0(), p = f.basis_alpha_pi();
    ASSERT_LE((a.axis.direction - x).norm(), 1e-12);                       // G1 g2 / |G1 g2|
    ASSERT_LE((p.axis.direction - (k.g1 + k.g2).normalized()).norm(), 1e-12);
    ASSERT_LE(a.axis.distance_to(o - h / (2 * std::sin(beta)) * y), tol);   // Y = −h / (2 sin β)
    ASSERT_LE(p.axis.distance_to(o - h * std::sin(beta) / 2 * y), tol);     // Y = −h sin β / 2
    ASSERT_NEAR(a.pitch, -d / std::tan(beta), tol);
    ASSERT_NEAR(p.pitch, 0.0, 1e-15);
    // The two are perpendicular and meet the nodal line symmetrically about Ymid.
    ASSERT_NEAR(a.axis.direction.dot(p.axis.direction), 0.0, 1e-15);
    const double sb = std::sin(beta), cb = std::cos(beta);
    ASSERT_NEAR(f.nodal_y(0.0) - f.y_mid(), -h * cb * cb / (4 * sb), tol);
    ASSERT_NEAR(f.nodal_y(M_PI) - f.y_mid(), h * cb * cb / (4 * sb), tol);
  }
}

TEST(FiniteScrewCylindroidExample2, CombinationOfTwoGenerators) {
  const auto f = example1();
  const double a1 = 2 * std::atan(kSin60 * 1.0), a2 = 2 * std::atan(kSin60 * 4.0);  // e = 1, 4
  EXPECT_NEAR(a1, 1.427449, 5e-7);
  EXPECT_NEAR(a2, 2.579523, 5e-7);
  EXPECT_NEAR(f.slope(a1), 1.0, 1e-15);
  EXPECT_NEAR(f.slope(a2), 4.0, 1e-14);
  for (double r4 : {0.0, -3.0, 1.5, 10.0}) {
    const GeneratorCombination c = combine_generators(f, a1, 5.0, a2, 6.5, r4);
    // eq. (37) as printed.
    const double e1 = 1, e2 = 4, m1 = 5, m2 = 6.5;
    const double e3 = (m1 * e1 * std::sqrt(1 + e2 * e2) + m2 * e2 * std::sqrt(1 + e1 * e1)) /
                      (m1 * std::sqrt(1 + e2 * e2) + m2 * std::sqrt(1 + e1 * e1));
    EXPECT_NEAR(c.slope, e3, 1e-14);
    EXPECT_NEAR(c.slope, 1.925162, 5e-7);
    EXPECT_NEAR(c.alpha, 2.061057, 5e-7);
    EXPECT_NEAR(c.normalising_factor, 0.460959, 5e-7);
    EXPECT_LE((c.direction - 0.460959 * Vec3(1, 0, 1.925162)).norm(), 1e-6);
    EXPECT_LE((c.point - Vec3(0, -2.816754, 0)).norm(), 5e-7);
    EXPECT_NEAR(c.translation, -6.487926, 5e-7);
    EXPECT_NEAR(c.pitch, -0.863332 + r4, 5e-7);
    EXPECT_NEAR(c.angle_from_pitch, 2.621381, 5e-7);
    EXPECT_NEAR(c.angle, 2.621381, 5e-7);
    // The printed ℘13 = f((1, 0, e3); (R4 − 6.28604, 0, 1.15470 + 1.92516 R4)) and
    // p13 = f² (4.70624 R4 − 4.06305).
    const DualVector unit = (1.0 / c.screw.re.norm()) * c.screw;
    EXPECT_LE((unit.du - 0.460959 * Vec3(r4 - 6.28604, 0, 1.15470 + 1.92516 * r4)).norm(), 2e-5 * (1 + r4 * r4));
    EXPECT_NEAR(c.pitch, 0.460959 * 0.460959 * (4.70624 * r4 - 4.06305), 2e-5 * (1 + std::abs(r4)));
    // The result is the generator α3 itself, with its properties (closed form, eq. 19).
    const FiniteScrew g = f.screw(c.alpha);
    EXPECT_LE((g.axis - c.direction).norm(), 1e-14);
    EXPECT_LE((g.point - c.point).norm(), 1e-13);
    EXPECT_NEAR(g.translation, c.translation, 1e-13);
    EXPECT_NEAR(g.parkin_pitch() + r4, c.pitch, 1e-13);
  }
}

TEST(FiniteScrewCylindroid2System, RandomCombinationsStayOnTheCylindroid) {
  test::RandomGeometry rnd(12);
  for (int i = 0; i < 500; ++i) {
    const Task k = random_task(rnd);
    const FiniteScrewCylindroid f(k.g1, k.v1, k.g2, k.v2);
    const double a1 = rnd.uniform(-M_PI, M_PI), a2 = rnd.uniform(-M_PI, M_PI);
    if (std::abs(std::remainder(a1 - a2, 2 * M_PI)) < 1e-3) continue;
    const double r4 = rnd.uniform(-5, 5);
    const GeneratorCombination c = combine_generators(f, a1, rnd.uniform(-3, 3), a2, rnd.uniform(-3, 3), r4);
    const double tol = 1e-10 * k.scale / f.sin_beta();
    const FiniteScrew g = f.screw(c.alpha);
    ASSERT_LE((g.axis - c.direction).norm(), 1e-10 / f.sin_beta()) << i;
    ASSERT_LE((g.point - c.point).norm(), tol) << i;
    ASSERT_NEAR(g.parkin_pitch() + r4, c.pitch, tol) << i;
    ASSERT_NEAR(g.angle, c.angle_from_pitch, 1e-8 / f.sin_beta()) << i;
  }
  EXPECT_THROW(combine_generators(example1(), 0.3, 0.0, 1.0, 0.0), InputError);
  EXPECT_THROW(combine_generators(example1(), 0.3, 1.0, 0.3, -1.0), InputError);
}

}  // namespace
}  // namespace screwmesh::geom
