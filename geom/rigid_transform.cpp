#include "screwmesh/geom/rigid_transform.h"

#include <cstdio>

#include "screwmesh/core/error.h"
#include "screwmesh/core/short_number.h"
#include "screwmesh/geom/quaternion.h"

namespace screwmesh::geom {

RigidTransform RigidTransform::rotation_about(const Line& axis, double angle) {
  const Mat3 r = Eigen::AngleAxisd(angle, axis.direction).toRotationMatrix();
  const Vec3 c = axis.point();
  return {r, c - r * c};
}

RigidTransform RigidTransform::from_matrix_checked(const Mat4& m, double tol) {
  const char* field = "m";
  if (!m.allFinite()) throw core::InputError(field, "matrix has a non-finite entry (NaN or Inf)");
  const double row = (m.row(3) - Eigen::RowVector4d(0, 0, 0, 1)).cwiseAbs().maxCoeff();
  if (row > 1e-12) throw core::InputError(field, "last row is not [0, 0, 0, 1]");
  const Mat3 r = m.topLeftCorner<3, 3>();
  const double off = (r.transpose() * r - Mat3::Identity()).cwiseAbs().maxCoeff();
  if (!(off <= tol))
    throw core::InputError(field, "rotation part is not orthonormal (|RᵀR−I| = " + core::scientific(off, 1) + ")");
  if (r.determinant() < 0.0)
    throw core::InputError(field, "rotation part has determinant −1 (a reflection, not a rotation)");
  const Mat3 proper = Quaternion::from_rotation_matrix(r).rotation_matrix();
  return {proper, m.topRightCorner<3, 1>()};
}

Mat4 RigidTransform::matrix() const {
  Mat4 m = Mat4::Identity();
  m.topLeftCorner<3, 3>() = rotation;
  m.topRightCorner<3, 1>() = translation;
  return m;
}

}  // namespace screwmesh::geom
