#pragma once
// DualQuaternion: Q̂ = q + ε q⁰. A unit dual quaternion q + ε ½ t q is the displacement
// x ↦ q x q* + t (Perez Gracia ch. 2, eqs. (2.6)-(2.8)); products compose displacements like the
// screw matrices they stand for.
#include "screwmesh/geom/finite_screw.h"
#include "screwmesh/geom/quaternion.h"

namespace screwmesh::geom {

struct DualQuaternion {
  Quaternion real = Quaternion::identity();         // the rotation q
  Quaternion dual = {0.0, Vec3::Zero()};            // q⁰ = ½ t q

  static DualQuaternion identity() { return {}; }
  static DualQuaternion from_transform(const RigidTransform& t);
  // cos(θ̂/2) + sin(θ̂/2) Ŝ for the twist of a finite screw (θ̂ = θ + ελ, Ŝ its unit axis line).
  static DualQuaternion from_finite_screw(const FiniteScrew& s);

  RigidTransform to_transform() const;
  // The translation t = 2 q⁰ q*.
  Vec3 translation() const { return 2.0 * (dual * real.conjugate()).v; }
  // Quaternion conjugate of both parts: the inverse of a unit dual quaternion.
  DualQuaternion conjugate() const { return {real.conjugate(), dual.conjugate()}; }
  // Dual norm Q̂ Q̂* = |q|² + ε 2 q·q⁰ (a unit dual quaternion has (1, 0)).
  DualNumber squared_norm() const {
    return {real.squared_norm(), 2.0 * (real.w * dual.w + real.v.dot(dual.v))};
  }
  // Action on a point: R x + t.
  Vec3 apply_point(const Vec3& x) const { return real.rotate(x) + translation(); }
  // Action on a line, Q̂ l̂ Q̂* with l̂ = d + ε m: the moved line.
  Line apply(const Line& l) const;
};

inline DualQuaternion operator*(const DualQuaternion& a, const DualQuaternion& b) {
  return {a.real * b.real, a.real * b.dual + a.dual * b.real};
}

}  // namespace screwmesh::geom
