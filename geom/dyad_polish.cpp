#include "screwmesh/geom/dyad_polish.h"

#include <cmath>

#include <Eigen/LU>

namespace screwmesh::geom {

namespace {

using Vec6 = Eigen::Matrix<double, 6, 1>;
using Mat6 = Eigen::Matrix<double, 6, 6>;

// Ad_T of a twist (ω, v), v the velocity of the point at the origin: (Rω, Rv + t × Rω).
Mat6 adjoint(const RigidTransform& t) {
  Mat6 a = Mat6::Zero();
  a.topLeftCorner<3, 3>() = t.rotation;
  a.bottomRightCorner<3, 3>() = t.rotation;
  a.bottomLeftCorner<3, 3>() = skew(t.translation) * t.rotation;
  return a;
}

Vec6 twist(const Vec3& w, const Vec3& v) {
  Vec6 x;
  x << w, v;
  return x;
}

// The four twists that move a line (turn about two normals through its foot, slide along them),
// translations scaled by `scale` so that the unknowns are of one size.
Eigen::Matrix<double, 6, 4> line_moves(const Line& l, double scale) {
  const Vec3 p = l.point(), e1 = any_perpendicular(l.direction), e2 = l.direction.cross(e1);
  Eigen::Matrix<double, 6, 4> m;
  m.col(0) = twist(e1, p.cross(e1));
  m.col(1) = twist(e2, p.cross(e2));
  m.col(2) = twist(Vec3::Zero(), scale * e1);
  m.col(3) = twist(Vec3::Zero(), scale * e2);
  return m;
}

// The error twist of E = model · d⁻¹ (near the identity: the rotation vector and translation).
Vec6 error_twist(const RigidTransform& model, const RigidTransform& d) {
  const RigidTransform e = model * d.inverse();
  const Mat3 a = 0.5 * (e.rotation - e.rotation.transpose());
  return twist(Vec3(a(2, 1), a(0, 2), a(1, 0)), e.translation);
}

RigidTransform exp_twist(const Vec6& x) {
  const Vec3 w = x.head<3>();
  const double angle = w.norm();
  const Mat3 r = angle > 0.0 ? Mat3(Eigen::AngleAxisd(angle, w / angle)) : Mat3::Identity();
  return {r, x.tail<3>()};
}

double error_of(const PolishedDyad& p, const std::array<RigidTransform, 2>& d, double scale) {
  double e = 0.0;
  for (int i = 0; i < 2; ++i) e = std::max(e, reach_error(p.dyad, p.theta[i], p.phi[i], d[i], scale));
  return e;
}

}  // namespace

double reach_gap(const RigidTransform& reached, const RigidTransform& goal, double scale) {
  return std::max((reached.rotation - goal.rotation).cwiseAbs().maxCoeff(),
                  (reached.translation - goal.translation).cwiseAbs().maxCoeff() / scale);
}

double reach_error(const RRDyad& dyad, double theta, double phi, const RigidTransform& d, double scale) {
  return reach_gap(dyad.displacement(theta, phi), d, scale);
}

PolishedDyad polish_dyad(const RRDyad& start, const std::array<double, 2>& theta,
                         const std::array<double, 2>& phi, const std::array<RigidTransform, 2>& d,
                         double scale, int max_steps) {
  PolishedDyad best{start, theta, phi, 0.0, 0};
  best.residual = error_of(best, d, scale);
  // Machine precision already (a few units in the last place): nothing to polish.
  constexpr double kDone = 1e-15;
  for (int step = 0; step < max_steps && best.residual > kDone; ++step) {
    const RRDyad& dy = best.dyad;
    const Eigen::Matrix<double, 6, 4> mg = line_moves(dy.fixed_axis, scale);
    const Eigen::Matrix<double, 6, 4> mw = line_moves(dy.moving_axis, scale);
    Eigen::Matrix<double, 12, 12> jac = Eigen::Matrix<double, 12, 12>::Zero();
    Eigen::Matrix<double, 12, 1> rhs;
    for (int i = 0; i < 2; ++i) {
      const RigidTransform rg = RigidTransform::rotation_about(dy.fixed_axis, best.theta[i]);
      const RigidTransform rw = RigidTransform::rotation_about(dy.moving_axis, best.phi[i]);
      const Mat6 ag = adjoint(rg);
      Eigen::Matrix<double, 6, 12> rows = Eigen::Matrix<double, 6, 12>::Zero();
      // left-perturbation twists of Rot_G Rot_W
      rows.block<6, 4>(0, 0) = (Mat6::Identity() - ag) * mg;                // moving G
      rows.block<6, 4>(0, 4) = ag * (Mat6::Identity() - adjoint(rw)) * mw;  // moving W
      rows.col(8 + i) = twist(dy.fixed_axis.direction, dy.fixed_axis.moment);                    // θ_i
      rows.col(10 + i) = ag * twist(dy.moving_axis.direction, dy.moving_axis.moment);           // φ_i
      rows.bottomRows<3>() /= scale;
      jac.middleRows<6>(6 * i) = rows;
      Vec6 e = error_twist(rg * rw, d[i]);
      e.tail<3>() /= scale;
      rhs.segment<6>(6 * i) = -e;
    }
    const Eigen::Matrix<double, 12, 1> x = jac.partialPivLu().solve(rhs);
    if (!x.allFinite()) break;
    PolishedDyad next = best;
    next.dyad.fixed_axis = exp_twist(mg * x.segment<4>(0)).apply(dy.fixed_axis);
    next.dyad.moving_axis = exp_twist(mw * x.segment<4>(4)).apply(dy.moving_axis);
    for (int i = 0; i < 2; ++i) {
      next.theta[i] += x(8 + i);
      next.phi[i] += x(10 + i);
    }
    next.residual = error_of(next, d, scale);
    if (!(next.residual < best.residual)) break;
    next.steps = best.steps + 1;
    best = next;
  }
  return best;
}

}  // namespace screwmesh::geom
