#include "screwmesh/geom/dual_quaternion.h"

namespace screwmesh::geom {

DualQuaternion DualQuaternion::from_transform(const RigidTransform& t) {
  const Quaternion q = Quaternion::from_rotation_matrix(t.rotation);
  return {q, 0.5 * (Quaternion{0.0, t.translation} * q)};
}

DualQuaternion DualQuaternion::from_finite_screw(const FiniteScrew& s) {
  if (s.kind != ScrewKind::screw) {
    const Vec3 t = s.kind == ScrewKind::translation ? Vec3(s.translation * s.axis) : Vec3::Zero();
    return {Quaternion::identity(), {0.0, 0.5 * t}};
  }
  const DualNumber half(0.5 * s.angle, 0.5 * s.translation);
  const DualNumber c = cos(half), sn = sin(half);
  const Vec3 m = s.point.cross(s.axis);
  // (c + ε c⁰) + (sn + ε sn⁰)(n + ε m)
  return {{c.re, sn.re * s.axis}, {c.du, sn.re * m + sn.du * s.axis}};
}

RigidTransform DualQuaternion::to_transform() const {
  return {real.rotation_matrix(), translation()};
}

Line DualQuaternion::apply(const Line& l) const {
  const Vec3 d = real.rotate(l.direction);
  return {d, real.rotate(l.moment) + translation().cross(d)};
}

}  // namespace screwmesh::geom
