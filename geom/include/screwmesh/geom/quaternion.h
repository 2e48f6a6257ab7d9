#pragma once
// Quaternion w + v (Hamilton convention, as in Perez Gracia appendix 2: QUADD, QUMULT, QUCONJ,
// QUNORM, QUANGLE, QUINV). A unit quaternion (cos θ/2, sin θ/2 s) is a rotation by θ about s.
#include <algorithm>
#include <cmath>

#include "screwmesh/geom/vec.h"

namespace screwmesh::geom {

struct Quaternion {
  double w = 1.0;            // scalar part
  Vec3 v = Vec3::Zero();     // vector part

  // The identity rotation.
  static Quaternion identity() { return {1.0, Vec3::Zero()}; }
  // Rotation by angle (radians, right hand) about a unit axis.
  static Quaternion from_axis_angle(const Vec3& axis, double angle);
  // The unit quaternion of a rotation matrix (Shepperd's method; R need only be near-orthonormal,
  // the result is normalized, so it is the rotation nearest R in the quaternion sense). w ≥ 0.
  static Quaternion from_rotation_matrix(const Mat3& r) { return scaled_from_rotation_matrix(r).normalized(); }
  // A positive multiple of from_rotation_matrix(r) (w ≥ 0), without the normalization.
  static Quaternion scaled_from_rotation_matrix(const Mat3& r);

  Quaternion& operator+=(const Quaternion& o) { w += o.w; v += o.v; return *this; }  // QUADD
  Quaternion& operator*=(double k) { w *= k; v *= k; return *this; }                   // QUSMULT

  Quaternion conjugate() const { return {w, -v}; }                                   // QUCONJ
  double squared_norm() const { return w * w + v.squaredNorm(); }                      // QUNORM
  double norm() const { return std::sqrt(squared_norm()); }
  Quaternion inverse() const;                                                          // QUINV
  Quaternion normalized() const;
  // QUANGLE: the polar angle φ ∈ [0, π] of q = |q| (cos φ + sin φ u), any non-zero q.
  double polar_angle() const { return std::atan2(v.norm(), w); }
  // Rotation angle in [0, 2π] of a unit quaternion: 2 φ.
  double angle() const { return 2.0 * polar_angle(); }
  // The 3×3 rotation matrix of a unit quaternion.
  Mat3 rotation_matrix() const;
  // q v q* for a unit quaternion: the rotated vector.
  Vec3 rotate(const Vec3& x) const;
};

inline Quaternion operator+(Quaternion a, const Quaternion& b) { return a += b; }
inline Quaternion operator*(double k, Quaternion a) { return a *= k; }
// QUMULT: Hamilton product.
inline Quaternion operator*(const Quaternion& a, const Quaternion& b) {
  return {a.w * b.w - a.v.dot(b.v), a.w * b.v + b.w * a.v + a.v.cross(b.v)};
}

// Inline: it is the first step of Chasles' decomposition, whose speed is specified.
inline Quaternion Quaternion::scaled_from_rotation_matrix(const Mat3& r) {
  // Shepperd: build q from the largest of 4w², 4x², 4y², 4z² (the diagonal values dg below) so that
  // no cancellation occurs. Each candidate is 4c·q for its pivot component c; dividing by c (a
  // sqrt and a division) is left to the caller, who often needs only ratios. The pivot is chosen
  // by selects, not branches: on random rotations a branch would mispredict about half the time.
  const double tr = r.trace();
  const double dg[4] = {1.0 + tr, 1.0 + 2.0 * r(0, 0) - tr, 1.0 + 2.0 * r(1, 1) - tr,
                        1.0 + 2.0 * r(2, 2) - tr};
  const double a0 = r(2, 1) - r(1, 2), a1 = r(0, 2) - r(2, 0), a2 = r(1, 0) - r(0, 1);  // 4w·(x,y,z)
  const double b0 = r(1, 2) + r(2, 1), b1 = r(0, 2) + r(2, 0), b2 = r(0, 1) + r(1, 0);  // 4(yz,xz,xy)
  // candidates per component (a 4×4 table read back by row stalls store forwarding)
  const double w[4] = {dg[0], a0, a1, a2}, x[4] = {a0, dg[1], b2, b1};
  const double y[4] = {a1, b2, dg[2], b0}, z[4] = {a2, b1, b0, dg[3]};
  // k = the first index of the largest dg, from comparisons turned into integers
  const int k01 = dg[1] > dg[0], k23 = dg[3] > dg[2];
  const int high = std::max(dg[2], dg[3]) > std::max(dg[0], dg[1]);
  const int k = k01 + high * (2 + k23 - k01);
  const double sign = std::copysign(1.0, w[k]);  // w ≥ 0
  return {sign * w[k], Vec3(sign * x[k], sign * y[k], sign * z[k])};
}

}  // namespace screwmesh::geom
