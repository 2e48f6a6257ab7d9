#include "screwmesh/geom/quaternion.h"

namespace screwmesh::geom {

Quaternion Quaternion::from_axis_angle(const Vec3& axis, double angle) {
  return {std::cos(0.5 * angle), std::sin(0.5 * angle) * axis};
}

Quaternion Quaternion::inverse() const {
  const double n2 = squared_norm();
  return {w / n2, -v / n2};
}

Quaternion Quaternion::normalized() const {
  const double n = norm();
  return {w / n, v / n};
}

Mat3 Quaternion::rotation_matrix() const {
  const double x = v.x(), y = v.y(), z = v.z();
  Mat3 m;
  m << 1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y),
       2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x),
       2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y);
  return m;
}

Vec3 Quaternion::rotate(const Vec3& x) const {
  const Vec3 t = 2.0 * v.cross(x);
  return x + w * t + v.cross(t);
}

}  // namespace screwmesh::geom
