#include "screwmesh/geom/three_pose_motion.h"

#include <cmath>

#include <Eigen/Eigenvalues>

namespace screwmesh::geom {

namespace {

using DQ = DualQuaternion;

DQ add(const DQ& a, const DQ& b) { return {a.real + b.real, a.dual + b.dual}; }
DQ scaled(double k, const DQ& a) { return {k * a.real, k * a.dual}; }
double dot4(const Quaternion& a, const Quaternion& b) { return a.w * b.w + a.v.dot(b.v); }

// (p + εq)⁻¹ = p⁻¹ − ε p⁻¹ q p⁻¹; needs p ≠ 0.
DQ inverse(const DQ& a) {
  const Quaternion pi = a.real.inverse();
  return {pi, -1.0 * (pi * a.dual * pi)};
}

// (Q − 1) / |real part of Q − 1| for a unit Q with real scalar ≥ 0. w − 1 = −|v|²/(1 + w) keeps
// the digits of small rotations (no cancellation), so the basis 1, E1, E2 of the plane stays
// well conditioned as the poses come together.
DQ unit_difference(const DQ& q) {
  DQ u = q;
  u.real.w = -q.real.v.squaredNorm() / (1.0 + q.real.w);
  const double n = u.real.norm();
  return n > 0.0 ? scaled(1.0 / n, u) : u;
}

// The unit line of the vector part of a dual quaternion that should be one (scalar parts and
// pitch vanish to rounding).
Line vector_line(const DQ& k) { return Line::from_plucker(k.real.v, k.dual.v); }

}  // namespace

DualQuaternion ThreePoseMotion::point(const Eigen::Vector3d& x) const {
  return add(add(scaled(x(0), basis[0]), scaled(x(1), basis[1])), scaled(x(2), basis[2]));
}

ThreePoseMotion three_pose_motion(const DualQuaternion& q12, const DualQuaternion& q13, double tol) {
  ThreePoseMotion m;
  auto canonical = [](DQ q) { return q.real.w < 0.0 ? scaled(-1.0, q) : q; };
  m.basis = {DQ::identity(), unit_difference(canonical(q12)), unit_difference(canonical(q13))};

  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) {
      m.norm_form(i, j) = dot4(m.basis[i].real, m.basis[j].real);
      m.study_form(i, j) =
          0.5 * (dot4(m.basis[i].real, m.basis[j].dual) + dot4(m.basis[i].dual, m.basis[j].real));
    }

  // Ω's determinant is the squared volume of three unit vectors: ≈ sin²δ of S12, S13.
  const double volume = std::sqrt(std::max(m.norm_form.determinant(), 0.0));
  if (!(volume > tol)) {
    m.degeneracy = Degeneracy::parallel;
    m.degeneracy_measure = volume;
    return m;
  }
  // B on the plane is singular iff a slide t12, t13 or t23 is zero (the conic splits).
  const double length = m.study_form.cwiseAbs().maxCoeff();
  const double split = length > 0.0 ? std::cbrt(std::abs(m.study_form.determinant())) / length : 0.0;
  if (!(split > tol)) {
    m.degeneracy = Degeneracy::split_conic;
    m.degeneracy_measure = split;
    return m;
  }

  const Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::Matrix3d> pencil(m.study_form, m.norm_form);
  m.eigenvalues = pencil.eigenvalues();
  m.eigenvectors = pencil.eigenvectors();
  const Eigen::Vector3d& mu = m.eigenvalues;
  const double lower = std::max(mu(1) - mu(0), 0.0), upper = std::max(mu(2) - mu(1), 0.0);
  const double spread = lower + upper;
  if (!(std::min(lower, upper) > tol * spread)) {
    m.degeneracy = Degeneracy::double_chord;
    m.degeneracy_measure = spread > 0.0 ? std::min(lower, upper) / spread : 0.0;
    return m;
  }
  const double alpha = std::sqrt(lower), beta = std::sqrt(upper), gamma = std::sqrt(spread);
  const Eigen::Vector3d v1 = m.eigenvectors.col(0), v3 = m.eigenvectors.col(2);
  m.chord = {(alpha * v3 - beta * v1) / gamma, (alpha * v3 + beta * v1) / gamma};

  const DQ cp = m.point(m.eigenvectors.col(1));
  const std::array<DQ, 2> cq = {m.point(m.chord[0]), m.point(m.chord[1])};
  const std::array<DQ, 2> cq_inv = {inverse(cq[0]), inverse(cq[1])};
  // fixed axis on one chord (C_P C_Q⁻¹), moving axis on the other (C_Q⁻¹ C_P)
  m.dyads[0] = {vector_line(cp * cq_inv[1]), vector_line(cq_inv[0] * cp)};
  m.dyads[1] = {vector_line(cp * cq_inv[0]), vector_line(cq_inv[1] * cp)};
  return m;
}

}  // namespace screwmesh::geom
