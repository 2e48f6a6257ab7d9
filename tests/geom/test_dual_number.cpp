// Dual numbers: arithmetic, inverse and the functions of dual angles θ̂ = θ + εd.
#include <gtest/gtest.h>

#include <functional>

#include "random_geometry.h"
#include "screwmesh/geom/dual_number.h"

namespace screwmesh::geom {
namespace {

// f(a + εb) = f(a) + ε b f'(a): the dual part against a central difference of the real function.
void expect_derivative(const std::function<DualNumber(DualNumber)>& f, double a, double b) {
  const double h = 1e-6 * std::max(1.0, std::abs(a));
  const double fd = b * (f(DualNumber(a + h)).re - f(DualNumber(a - h)).re) / (2 * h);
  const DualNumber y = f(DualNumber(a, b));
  EXPECT_NEAR(y.du, fd, 1e-7 * std::max(1.0, std::abs(fd))) << "a = " << a << ", b = " << b;
}

TEST(DualNumber, ArithmeticFollowsEpsilonSquaredZero) {
  test::RandomGeometry rnd(1);
  for (int i = 0; i < 1000; ++i) {
    const DualNumber x(rnd.uniform(-5, 5), rnd.uniform(-5, 5)), y(rnd.uniform(0.5, 5), rnd.uniform(-5, 5));
    const DualNumber p = x * y, q = x / y, s = x + y, d = x - y;
    ASSERT_EQ(p.re, x.re * y.re);
    ASSERT_NEAR(p.du, x.re * y.du + x.du * y.re, 1e-14);  // DUMULT
    ASSERT_NEAR(q.re, x.re / y.re, 4e-16 * std::abs(x.re / y.re));
    ASSERT_NEAR(q.du, (x.du * y.re - x.re * y.du) / (y.re * y.re), 1e-13);
    ASSERT_EQ(s.re, x.re + y.re);
    ASSERT_EQ(d.du, x.du - y.du);
    const DualNumber one = y * inverse(y);  // DUALINV
    ASSERT_NEAR(one.re, 1.0, 1e-15);
    ASSERT_NEAR(one.du, 0.0, 1e-14);
    ASSERT_NEAR((q * y).du, x.du, 1e-13);
    ASSERT_EQ((-x).re, -x.re);
  }
}

TEST(DualNumber, FunctionsMatchFiniteDifferences) {
  test::RandomGeometry rnd(2);
  for (int i = 0; i < 300; ++i) {
    const double a = rnd.uniform(-3, 3), b = rnd.uniform(-2, 2);
    expect_derivative([](DualNumber x) { return sin(x); }, a, b);
    expect_derivative([](DualNumber x) { return cos(x); }, a, b);
    if (std::abs(std::cos(a)) > 0.1) expect_derivative([](DualNumber x) { return tan(x); }, a, b);
    expect_derivative([](DualNumber x) { return sqrt(x); }, std::abs(a) + 0.1, b);
    expect_derivative([](DualNumber x) { return inverse(x); }, std::abs(a) + 0.1, b);
    // atan2 along a direction (dy, dx) in its two arguments
    const double y0 = rnd.uniform(-2, 2), x0 = rnd.uniform(-2, 2), dy = rnd.uniform(-1, 1), dx = rnd.uniform(-1, 1);
    if (std::hypot(x0, y0) < 0.1) continue;
    const double h = 1e-6;
    const double fd = (std::atan2(y0 + h * dy, x0 + h * dx) - std::atan2(y0 - h * dy, x0 - h * dx)) / (2 * h);
    if (std::abs(std::atan2(y0, x0)) > 3.0) continue;  // the finite difference would straddle the cut at ±π
    EXPECT_NEAR(atan2(DualNumber(y0, dy), DualNumber(x0, dx)).du, fd, 1e-7 * std::max(1.0, std::abs(fd)));
  }
}

TEST(DualNumber, IdentitiesOfDualAngles) {
  test::RandomGeometry rnd(3);
  for (int i = 0; i < 10000; ++i) {
    const DualNumber t(rnd.uniform(-3.1, 3.1), rnd.uniform(-10, 10));
    const DualNumber s = sin(t), c = cos(t);
    const DualNumber one = s * s + c * c;
    ASSERT_NEAR(one.re, 1.0, 1e-15);
    ASSERT_NEAR(one.du, 0.0, 1e-14);
    if (std::abs(c.re) > 1e-3) {
      const DualNumber q = s / c, tn = tan(t);
      ASSERT_NEAR(q.re, tn.re, 1e-12 * (1 + tn.re * tn.re));
      ASSERT_NEAR(q.du, tn.du, 1e-12 * std::max(1.0, std::abs(tn.du)));
    }
    const DualNumber back = atan2(s, c);
    ASSERT_NEAR(back.re, t.re, 1e-15 * 4);
    ASSERT_NEAR(back.du, t.du, 1e-14);
    // atan2 depends only on the direction of (x, y): a positive dual factor does not change it
    const DualNumber k(rnd.uniform(0.1, 5), rnd.uniform(-5, 5));
    const DualNumber scaled = atan2(k * s, k * c);
    ASSERT_NEAR(scaled.re, t.re, 1e-14);
    ASSERT_NEAR(scaled.du, t.du, 1e-12 * std::max(1.0, std::abs(k.du / k.re)));
    // double angle: sin 2θ̂ = 2 sin θ̂ cos θ̂
    const DualNumber d2 = sin(t + t), two = DualNumber(2.0) * s * c;
    ASSERT_NEAR(d2.re, two.re, 1e-14);
    ASSERT_NEAR(d2.du, two.du, 1e-13);
  }
}

TEST(DualNumber, SquareRootSquaresBack) {
  test::RandomGeometry rnd(4);
  for (int i = 0; i < 1000; ++i) {
    const DualNumber x(rnd.uniform(1e-3, 100), rnd.uniform(-100, 100));
    const DualNumber r = sqrt(x), sq = r * r;
    ASSERT_NEAR(sq.re, x.re, 1e-13 * x.re);
    ASSERT_NEAR(sq.du, x.du, 1e-12 * std::abs(x.du) + 1e-14);
    ASSERT_GT(r.re, 0.0);
  }
}

TEST(DualNumber, KnownValues) {
  // tan(θ̂/2) for θ = π/2, d = 3: 1 + ε 3/(2 cos²(π/4)) = 1 + 3ε (Perez Gracia appendix 1's K)
  const DualNumber k = tan(DualNumber(M_PI / 4, 1.5));
  EXPECT_NEAR(k.re, 1.0, 1e-15);
  EXPECT_NEAR(k.du, 3.0, 1e-14);
  const DualNumber c = cos(DualNumber(M_PI / 2, 2.0));  // cos θ − ε d sin θ
  EXPECT_NEAR(c.re, 0.0, 1e-16);
  EXPECT_NEAR(c.du, -2.0, 1e-15);
  const DualNumber i = inverse(DualNumber(2.0, 3.0));  // 1/a − ε b/a²
  EXPECT_EQ(i.re, 0.5);
  EXPECT_EQ(i.du, -0.75);
}

}  // namespace
}  // namespace screwmesh::geom
