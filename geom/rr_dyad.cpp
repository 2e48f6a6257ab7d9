#include "screwmesh/geom/rr_dyad.h"

#include <algorithm>
#include <cmath>

#include <Eigen/QR>

namespace screwmesh::geom {

namespace {

using Vec8 = Eigen::Matrix<double, 8, 1>;

Vec8 components(const DualQuaternion& q) {
  Vec8 v;
  v << q.real.w, q.real.v, q.dual.w, q.dual.v;
  return v;
}

// A unit line as the pure dual quaternion Ĝ = (0, g) + ε (0, g⁰).
DualQuaternion pure(const Line& l) { return {{0.0, l.direction}, {0.0, l.moment}}; }

// The least-squares x of J x = b for a 6×2 J by modified Gram-Schmidt on [J | b]: as stable as a
// Householder QR for two columns, and a fifth of its cost in the Gauss-Newton loop. NaN when the
// columns are dependent (the caller stops).
Eigen::Vector2d least_squares(const Eigen::Matrix<double, 6, 2>& j, Eigen::Matrix<double, 6, 1> b) {
  const double r00 = j.col(0).norm();
  const Eigen::Matrix<double, 6, 1> q0 = j.col(0) / r00;
  const double r01 = q0.dot(j.col(1));
  const Eigen::Matrix<double, 6, 1> u = j.col(1) - r01 * q0;
  const double r11 = u.norm();
  const double y0 = q0.dot(b);
  b -= y0 * q0;
  const double x1 = u.dot(b) / (r11 * r11);
  return {(y0 - r01 * x1) / r00, x1};
}

}  // namespace

RigidTransform RRDyad::displacement(double theta, double phi) const {
  return RigidTransform::rotation_about(fixed_axis, theta) *
         RigidTransform::rotation_about(moving_axis, phi);
}

DyadReach reach(const RRDyad& dyad, const RigidTransform& d) {
  // Solve where the dyad is, in units of its size: angles do not depend on the frame, but far
  // from the origin the dual parts would swamp the real ones (and outweigh them in least squares).
  const Vec3 o = 0.5 * (dyad.fixed_axis.point() + dyad.moving_axis.point());
  const RigidTransform to_local{Mat3::Identity(), -o}, to_world{Mat3::Identity(), o};
  const RRDyad local = dyad.transformed(to_local);
  const RigidTransform dl = to_local * d * to_world;
  const double length = std::max({local.fixed_axis.moment.norm(), local.moving_axis.moment.norm(),
                                  dl.translation.norm(), 1e-300});
  const auto scaled = [length](const DualQuaternion& q) {
    Vec8 v = components(q);
    v.tail<4>() /= length;
    return v;
  };
  const DualQuaternion g = pure(local.fixed_axis), w = pure(local.moving_axis);
  Eigen::Matrix<double, 8, 4> basis;
  basis.col(0) = scaled(DualQuaternion::identity());
  basis.col(1) = scaled(g);
  basis.col(2) = scaled(w);
  basis.col(3) = scaled(g * w);
  const Eigen::Vector4d x = basis.householderQr().solve(scaled(DualQuaternion::from_transform(dl)));
  // x = (cθcφ, sθcφ, cθsφ, sθsφ) with half angles: columns (x0, x1) = cφ (cθ, sθ), (x2, x3) = sφ (cθ, sθ).
  const Eigen::Vector2d col0(x(0), x(1)), col1(x(2), x(3));
  const Eigen::Vector2d a = (col0.squaredNorm() >= col1.squaredNorm() ? col0 : col1).normalized();
  const Eigen::Vector2d b(a.dot(col0), a.dot(col1));
  DyadReach r;
  r.theta = 2.0 * std::atan2(a(1), a(0));
  r.phi = 2.0 * std::atan2(b(1), b(0));
  // Gauss-Newton on the six reaching equations in (θ, φ) from that linear start: the least squares
  // above weighs rotation and translation rows by a single length, which costs digits when one joint
  // is far away and turns little (a dyad near its RP limit).
  for (int step = 0; step < 3; ++step) {
    const RigidTransform rg = RigidTransform::rotation_about(local.fixed_axis, r.theta);
    const RigidTransform rw = RigidTransform::rotation_about(local.moving_axis, r.phi);
    const RigidTransform e = rg * rw * dl.inverse();
    const Mat3 k = 0.5 * (e.rotation - e.rotation.transpose());
    Eigen::Matrix<double, 6, 1> err;
    err << k(2, 1), k(0, 2), k(1, 0), e.translation / length;
    if (err.cwiseAbs().maxCoeff() <= 2e-16) break;  // at rounding level already
    const Line moved_w = rg.apply(local.moving_axis);
    Eigen::Matrix<double, 6, 2> jac;
    jac.col(0) << local.fixed_axis.direction, local.fixed_axis.moment / length;
    jac.col(1) << moved_w.direction, moved_w.moment / length;
    const Eigen::Vector2d dx = least_squares(jac, -err);
    if (!dx.allFinite()) break;
    r.theta += dx(0);
    r.phi += dx(1);
  }
  r.theta = std::remainder(r.theta, 2.0 * M_PI);
  r.phi = std::remainder(r.phi, 2.0 * M_PI);
  const Mat4 diff = dyad.displacement(r.theta, r.phi).matrix() - d.matrix();
  r.residual = diff.topRows<3>().cwiseAbs().maxCoeff();
  return r;
}

}  // namespace screwmesh::geom
