#pragma once
// A Bennett linkage for the link-part tests, by Denavit-Hartenberg parameters: links a, α, b, β,
// a, α, b, β with a / sin α = b / sin β, zero offsets, and the closure
// tan(θ1/2) tan(θ2/2) = sin((β + α)/2) / sin((β − α)/2), θ3 = 2π − θ1, θ4 = 2π − θ2 (Bennett).
// Tests check its loop closure; the library's geom::BennettLinkage replaces it once on main.
#include <array>
#include <cmath>

#include "screwmesh/geom/rigid_transform.h"

namespace screwmesh::test {

struct DhBennett {
  double a = 60, alpha = 50 * M_PI / 180, b = 0, beta = 0;
  geom::RigidTransform placement;  // the frame of joint 1 in the world

  static DhBennett from(double a, double alpha, double b, const geom::RigidTransform& placement = {}) {
    DhBennett l;
    l.a = a;
    l.alpha = alpha;
    l.b = b;
    l.beta = std::asin(b * std::sin(alpha) / a);
    l.placement = placement;
    return l;
  }

  static geom::RigidTransform dh(double theta, double length, double twist) {
    const Eigen::AngleAxisd rz(theta, geom::Vec3::UnitZ()), rx(twist, geom::Vec3::UnitX());
    return {(rz * rx).toRotationMatrix(), rz * geom::Vec3(length, 0, 0)};
  }

  std::array<double, 4> joint_angles(double theta1) const {
    const double k = std::sin((beta + alpha) / 2) / std::sin((beta - alpha) / 2);
    const double theta2 = 2 * std::atan(k / std::tan(theta1 / 2));
    return {theta1, theta2, 2 * M_PI - theta1, 2 * M_PI - theta2};
  }

  // The frames of joints 1…4 and, last, the frame after closing the loop (equal to the first).
  std::array<geom::RigidTransform, 5> frames(double theta1) const {
    const auto q = joint_angles(theta1);
    const double len[4] = {a, b, a, b}, tw[4] = {alpha, beta, alpha, beta};
    std::array<geom::RigidTransform, 5> f;
    f[0] = placement;
    for (int i = 0; i < 4; ++i) f[i + 1] = f[i] * dh(q[i], len[i], tw[i]);
    return f;
  }

  std::array<geom::Line, 4> axes(double theta1) const {
    const auto f = frames(theta1);
    std::array<geom::Line, 4> l;
    for (int i = 0; i < 4; ++i) l[i] = geom::Line::from_point_direction(f[i].translation, f[i].rotation.col(2));
    return l;
  }

  double closure_residual(double theta1) const {
    const auto f = frames(theta1);
    return std::max((f[4].rotation - f[0].rotation).cwiseAbs().maxCoeff(),
                    (f[4].translation - f[0].translation).cwiseAbs().maxCoeff() / a);
  }
};

}  // namespace screwmesh::test
