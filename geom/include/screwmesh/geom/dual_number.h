#pragma once
// DualNumber: a + ε b with ε² = 0. Dual angles θ̂ = θ + ε d describe the relative position of two
// lines (angle θ, distance d); functions of dual numbers follow f(a + εb) = f(a) + ε b f'(a).
#include <cmath>

namespace screwmesh::geom {

struct DualNumber {
  double re = 0.0;  // real part (an angle in radians, or a magnitude)
  double du = 0.0;  // dual part (a distance, or a moment), same unit as the input

  constexpr DualNumber() = default;
  constexpr DualNumber(double r, double d = 0.0) : re(r), du(d) {}

  constexpr DualNumber operator-() const { return {-re, -du}; }
  constexpr DualNumber& operator+=(const DualNumber& o) { re += o.re; du += o.du; return *this; }
  constexpr DualNumber& operator-=(const DualNumber& o) { re -= o.re; du -= o.du; return *this; }
};

constexpr DualNumber operator+(DualNumber a, const DualNumber& b) { return a += b; }
constexpr DualNumber operator-(DualNumber a, const DualNumber& b) { return a -= b; }
// DUMULT of Perez Gracia appendix 1.
constexpr DualNumber operator*(const DualNumber& a, const DualNumber& b) {
  return {a.re * b.re, a.re * b.du + a.du * b.re};
}
// DUALINV of Perez Gracia appendix 1: 1/(a + εb) = 1/a − ε b/a². Needs a.re ≠ 0.
constexpr DualNumber inverse(const DualNumber& a) { return {1.0 / a.re, -a.du / (a.re * a.re)}; }
constexpr DualNumber operator/(const DualNumber& a, const DualNumber& b) { return a * inverse(b); }

inline DualNumber sqrt(const DualNumber& a) {
  const double s = std::sqrt(a.re);
  return {s, a.du / (2.0 * s)};
}
inline DualNumber sin(const DualNumber& a) { return {std::sin(a.re), a.du * std::cos(a.re)}; }
inline DualNumber cos(const DualNumber& a) { return {std::cos(a.re), -a.du * std::sin(a.re)}; }
inline DualNumber tan(const DualNumber& a) {
  const double c = std::cos(a.re);
  return {std::tan(a.re), a.du / (c * c)};
}
// atan2 of dual numbers: the dual angle whose sine and cosine are proportional to y and x.
inline DualNumber atan2(const DualNumber& y, const DualNumber& x) {
  const double r2 = x.re * x.re + y.re * y.re;
  return {std::atan2(y.re, x.re), (x.re * y.du - y.re * x.du) / r2};
}

}  // namespace screwmesh::geom
