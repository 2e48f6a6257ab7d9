#include "screwmesh/geom/principal_screws.h"

#include <Eigen/Eigenvalues>

namespace screwmesh::geom {

PrincipalScrews principal_screws_by_eigen(const DualVector& sa, const DualVector& sb) {
  Eigen::Matrix2d g, dual;  // eq. (3.27): real and dual parts of [S_A S_B]ᵀ [S_A S_B]
  g << sa.re.dot(sa.re), sa.re.dot(sb.re), sa.re.dot(sb.re), sb.re.dot(sb.re);
  const double ab = sa.re.dot(sb.du) + sb.re.dot(sa.du);
  dual << 2.0 * sa.re.dot(sa.du), ab, ab, 2.0 * sb.re.dot(sb.du);
  // eq. (3.28); eigenvectors come G-normalized, Kᵀ G K = 1, so H has a unit real part
  const Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::Matrix2d> eig(dual, g);
  PrincipalScrews out;
  for (int i = 0; i < 2; ++i) {
    out.pitch[i] = 0.5 * eig.eigenvalues()(i);
    out.coefficients[i] = eig.eigenvectors().col(i);
    out.screw[i] = out.coefficients[i](0) * sa + out.coefficients[i](1) * sb;
  }
  return out;
}

}  // namespace screwmesh::geom
