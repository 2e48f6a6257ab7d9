#pragma once
// RigidTransform: a proper rigid displacement x ↦ R x + t of world points (docs/conventions.md conventions:
// 4×4 [[R, t], [0, 1]], maps the moving frame into the fixed frame).
#include <string>

#include "screwmesh/geom/dual_vector.h"

namespace screwmesh::geom {

struct RigidTransform {
  Mat3 rotation = Mat3::Identity();     // R, orthonormal, det +1
  Vec3 translation = Vec3::Zero();      // t, length unit

  static RigidTransform identity() { return {}; }
  // Rotation by angle (radians, right hand about axis.direction) about a line.
  static RigidTransform rotation_about(const Line& axis, double angle);
  // Translation by distance along a unit direction.
  static RigidTransform translation_along(const Vec3& direction, double distance) {
    return {Mat3::Identity(), distance * direction};
  }
  // From a 4×4 matrix given by a user: refuses (InputError naming "m") a matrix with a
  // non-finite entry, a last row other than [0,0,0,1], R not orthonormal within tol (max-norm of
  // RᵀR − I), or det R < 0. An accepted R is projected onto the nearest rotation.
  static RigidTransform from_matrix_checked(const Mat4& m, double tol = 1e-6);

  Mat4 matrix() const;
  RigidTransform inverse() const { return {rotation.transpose(), -(rotation.transpose() * translation)}; }

  Vec3 apply_point(const Vec3& x) const { return rotation * x + translation; }
  Vec3 apply_vector(const Vec3& v) const { return rotation * v; }
  // A line moves as d' = R d, m' = R m + t × R d (docs/conventions.md conventions).
  Line apply(const Line& l) const {
    const Vec3 d = rotation * l.direction;
    return {d, rotation * l.moment + translation.cross(d)};
  }
  // SCREWTRANS: the same coordinate change applied to a screw.
  DualVector apply(const DualVector& s) const {
    const Vec3 r = rotation * s.re;
    return {r, rotation * s.du + translation.cross(r)};
  }
};

// Composition: (a * b)(x) = a(b(x)).
inline RigidTransform operator*(const RigidTransform& a, const RigidTransform& b) {
  return {a.rotation * b.rotation, a.rotation * b.translation + a.translation};
}

}  // namespace screwmesh::geom
