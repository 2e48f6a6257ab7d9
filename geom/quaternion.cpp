#include "screwmesh/geom/quaternion.h"

namespace screwmesh::geom {

Quaternion Quaternion::from_axis_angle(const Vec3& axis, double angle) {
  return {std::cos(0.5 * angle), std::sin(0.5 * angle) * axis};
}

Quaternion Quaternion::from_rotation_matrix(const Mat3& r) {
  // Shepperd: divide by the largest of 4w², 4x², 4y², 4z² so that no cancellation occurs.
  const double tr = r.trace();
  Quaternion q;
  if (tr >= r(0, 0) && tr >= r(1, 1) && tr >= r(2, 2)) {
    const double s = 2.0 * std::sqrt(1.0 + tr);
    q = {0.25 * s, Vec3(r(2, 1) - r(1, 2), r(0, 2) - r(2, 0), r(1, 0) - r(0, 1)) / s};
  } else if (r(0, 0) >= r(1, 1) && r(0, 0) >= r(2, 2)) {
    const double s = 2.0 * std::sqrt(1.0 + r(0, 0) - r(1, 1) - r(2, 2));
    q = {(r(2, 1) - r(1, 2)) / s, Vec3(0.25 * s, (r(0, 1) + r(1, 0)) / s, (r(0, 2) + r(2, 0)) / s)};
  } else if (r(1, 1) >= r(2, 2)) {
    const double s = 2.0 * std::sqrt(1.0 - r(0, 0) + r(1, 1) - r(2, 2));
    q = {(r(0, 2) - r(2, 0)) / s, Vec3((r(0, 1) + r(1, 0)) / s, 0.25 * s, (r(1, 2) + r(2, 1)) / s)};
  } else {
    const double s = 2.0 * std::sqrt(1.0 - r(0, 0) - r(1, 1) + r(2, 2));
    q = {(r(1, 0) - r(0, 1)) / s, Vec3((r(0, 2) + r(2, 0)) / s, (r(1, 2) + r(2, 1)) / s, 0.25 * s)};
  }
  if (q.w < 0.0) q *= -1.0;
  return q.normalized();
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
