#pragma once
// Basic Eigen aliases and the skew (cross-product) matrix used throughout the screw algebra.
#include <Eigen/Core>
#include <Eigen/Geometry>

namespace screwmesh::geom {

using Vec3 = Eigen::Vector3d;
using Mat3 = Eigen::Matrix3d;
using Mat4 = Eigen::Matrix4d;

// The skew-symmetric matrix A of a with A b = a × b (Ramahi-Tokad eq. (1)).
inline Mat3 skew(const Vec3& a) {
  Mat3 m;
  m << 0, -a.z(), a.y(), a.z(), 0, -a.x(), -a.y(), a.x(), 0;
  return m;
}

// A unit vector perpendicular to n (n unit); deterministic, well conditioned for every n.
inline Vec3 any_perpendicular(const Vec3& n) {
  const Vec3 helper = std::abs(n.x()) < 0.57735 ? Vec3::UnitX()
                      : std::abs(n.y()) < 0.57735 ? Vec3::UnitY() : Vec3::UnitZ();
  return n.cross(helper).normalized();
}

}  // namespace screwmesh::geom
