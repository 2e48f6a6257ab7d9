#pragma once
// DualVector: a screw in Plücker coordinates ŝ = s + ε s⁰ (Perez Gracia appendix 1). A unit line is
// (d, m); a screw of magnitude k and pitch p on line (d, m) is k (d, m + p d).
#include "screwmesh/geom/dual_number.h"
#include "screwmesh/geom/line.h"

namespace screwmesh::geom {

struct DualVector {
  Vec3 re = Vec3::Zero();  // real part s (direction times magnitude)
  Vec3 du = Vec3::Zero();  // dual part s⁰ (moment, length unit times magnitude)

  // The unit screw of a line (pitch 0).
  static DualVector from_line(const Line& l) { return {l.direction, l.moment}; }
  // k (d, m + p d): the screw on axis with the given pitch (length unit) and magnitude k.
  static DualVector from_axis_pitch(const Line& axis, double pitch, double magnitude = 1.0) {
    return {magnitude * axis.direction, magnitude * (axis.moment + pitch * axis.direction)};
  }

  DualVector& operator+=(const DualVector& o) { re += o.re; du += o.du; return *this; }
  DualVector& operator-=(const DualVector& o) { re -= o.re; du -= o.du; return *this; }
  DualVector operator-() const { return {-re, -du}; }

  // SCREWDOT: ŝ·t̂ = s·t + ε (s·t⁰ + s⁰·t).
  DualNumber dot(const DualVector& o) const { return {re.dot(o.re), re.dot(o.du) + du.dot(o.re)}; }
  // SCREWCROSS: ŝ×t̂ = s×t + ε (s×t⁰ + s⁰×t).
  DualVector cross(const DualVector& o) const {
    return {re.cross(o.re), re.cross(o.du) + du.cross(o.re)};
  }
  // DUALMAG: the dual magnitude (k, k p) with k = |s| and p the pitch; needs s ≠ 0.
  DualNumber magnitude() const {
    const double k = re.norm();
    return {k, re.dot(du) / k};
  }
  // Pitch s·s⁰ / s·s (length unit); needs s ≠ 0.
  double pitch() const { return re.dot(du) / re.squaredNorm(); }
  // ISLINE: true when the pitch is zero within tol (relative to |s⁰|/|s|).
  bool is_line(double tol = 1e-12) const {
    return std::abs(re.dot(du)) <= tol * re.norm() * std::max(du.norm(), re.norm());
  }
  // AXISCREW: the unit line carrying the screw; needs s ≠ 0.
  Line axis() const {
    const double k = re.norm();
    return {re / k, (du - pitch() * re) / k};
  }
};

inline DualVector operator+(DualVector a, const DualVector& b) { return a += b; }
inline DualVector operator-(DualVector a, const DualVector& b) { return a -= b; }
inline DualVector operator*(double k, const DualVector& a) { return {k * a.re, k * a.du}; }
// DUVEMULT: (a + εb)(s + εs⁰) = a s + ε (a s⁰ + b s).
inline DualVector operator*(const DualNumber& k, const DualVector& a) {
  return {k.re * a.re, k.re * a.du + k.du * a.re};
}

}  // namespace screwmesh::geom
