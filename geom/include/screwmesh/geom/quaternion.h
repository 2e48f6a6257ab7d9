#pragma once
// Quaternion w + v (Hamilton convention, as in Perez Gracia appendix 2: QUADD, QUMULT, QUCONJ,
// QUNORM, QUANGLE, QUINV). A unit quaternion (cos θ/2, sin θ/2 s) is a rotation by θ about s.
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
  static Quaternion from_rotation_matrix(const Mat3& r);

  Quaternion& operator+=(const Quaternion& o) { w += o.w; v += o.v; return *this; }  // QUADD
  Quaternion& operator*=(double k) { w *= k; v *= k; return *this; }                   // QUSMULT

  Quaternion conjugate() const { return {w, -v}; }                                   // QUCONJ
  double squared_norm() const { return w * w + v.squaredNorm(); }
  double norm() const { return std::sqrt(squared_norm()); }                            // QUNORM
  Quaternion inverse() const;                                                          // QUINV
  Quaternion normalized() const;
  // Rotation angle in [0, 2π) of a unit quaternion (QUANGLE): 2 atan2(|v|, w).
  double angle() const { return 2.0 * std::atan2(v.norm(), w); }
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

}  // namespace screwmesh::geom
