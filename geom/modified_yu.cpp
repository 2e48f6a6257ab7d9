#include "screwmesh/geom/modified_yu.h"

#include <cmath>

#include "screwmesh/geom/bennett_tetrahedron.h"
#include "screwmesh/geom/common_normal.h"

namespace screwmesh::geom {

Vec3 ModifiedYu::fixed_vertex() const {
  return {a * std::cos(0.5 * kappa), a * std::sin(0.5 * kappa), -0.5 * c};
}

Vec3 ModifiedYu::moving_vertex() const {
  return {b * std::cos(0.5 * kappa), -b * std::sin(0.5 * kappa), 0.5 * c};
}

// Eqs. (4.18)-(4.19) are the Bennett tetrahedron's axes of the same four numbers.
RRDyad ModifiedYu::dyad() const {
  const BennettTetrahedron t{a, b, c, kappa};
  return {t.fixed_axis(), t.moving_axis()};
}

ModifiedYu ModifiedYu::partner() const {
  return {b, a, -c, kappa > 0.0 ? 2.0 * M_PI - kappa : 0.0};
}

ModifiedYu ModifiedYu::from_dyad(const RRDyad& principal, double* fit_residual) {
  const CommonNormal n = common_normal(principal.fixed_axis, principal.moving_axis);
  const Vec3 pg = n.foot_a, pw = n.foot_b;
  // (x_G, y_G) = a (cos κ/2, sin κ/2) and (x_W, −y_W) = b (cos κ/2, sin κ/2): the half angle is
  // the direction that best fits both, the dominant eigenvector of the 2×2 scatter.
  const Eigen::Vector2d u1(pg.x(), pg.y()), u2(pw.x(), -pw.y());
  const Eigen::Matrix2d scatter = u1 * u1.transpose() + u2 * u2.transpose();
  // Dominant eigenvector of a symmetric 2×2 in closed form: angle ψ with tan 2ψ = 2 s01/(s00 − s11).
  const double psi = 0.5 * std::atan2(2.0 * scatter(0, 1), scatter(0, 0) - scatter(1, 1));
  double half = psi < 0.0 ? psi + M_PI : psi;  // κ/2 ∈ [0, π)
  if (half >= M_PI) half -= M_PI;
  const Eigen::Vector2d dir(std::cos(half), std::sin(half));
  ModifiedYu y{u1.dot(dir), u2.dot(dir), pw.z() - pg.z(), 2.0 * half};
  if (fit_residual) {
    const Vec3 eg = pg - y.fixed_vertex(), ew = pw - y.moving_vertex();
    *fit_residual = std::max(eg.norm(), ew.norm());
  }
  return y;
}

}  // namespace screwmesh::geom
