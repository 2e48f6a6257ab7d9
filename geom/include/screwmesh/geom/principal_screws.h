#pragma once
// Parkin's eigenvalue route to the principal screws of a 2-system (Perez Gracia eqs. (3.25)-(3.28)):
// independent of the closed forms of TwoScrewCylindroid, kept as their cross-check.
#include <array>

#include <Eigen/Core>

#include "screwmesh/geom/dual_vector.h"

namespace screwmesh::geom {

struct PrincipalScrews {
  std::array<double, 2> pitch{};           // P_min, P_max (length unit), ascending
  std::array<Eigen::Vector2d, 2> coefficients;  // K_X, K_Y: H = K(0) S_A + K(1) S_B
  std::array<DualVector, 2> screw;         // H_X, H_Y, unit real part, pitch as above
};

// The principal screws of the 2-system spanned by the screws sa, sb (any non-zero, non-parallel
// real parts, any magnitudes): the generalized eigenproblem D K = 2P G K of eq. (3.28), G the Gram
// matrix of the real parts and D the dual part of the dual Gram matrix (eq. 3.27).
PrincipalScrews principal_screws_by_eigen(const DualVector& sa, const DualVector& sb);

}  // namespace screwmesh::geom
