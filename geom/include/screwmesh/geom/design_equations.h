#pragma once
// The design equations of the three-position RR synthesis in Modified Yu's coordinates (Perez
// Gracia §4.7): eq. (4.20) ties the tetrahedron to the cylindroid, eqs. (4.21)-(4.22) — the
// printed algeq1..algeq4 of §4.7.2 with docs/conventions.md, misprint 7 corrected (algeq1 takes algeq2's form)
// — are the four equations in (a, b, c, κ). Here they are the cross-check of the closed-form
// synthesis: at its solution every residual is at rounding level.
#include <array>

#include "screwmesh/geom/modified_yu.h"

namespace screwmesh::geom {

// A relative screw S1i as the design equations see it: in principal coordinates its axis meets Z
// at right angles at height d, along (cos δ, sin δ, 0).
struct PrincipalScrewPlace {
  double delta = 0.0;  // δ_i, radians
  double d = 0.0;      // d_i, length unit
  double angle = 0.0;  // θ_1i, radians in [0, π]
  double slide = 0.0;  // t_1i, length unit
  // From a finite screw given in principal coordinates (its axis must cross Z at right angles).
  static PrincipalScrewPlace from_screw(const FiniteScrew& principal);
};

struct DesignResiduals {
  // algeq1, algeq2 (eq. 4.21): the printed tan(θ/2) + num/den multiplied by cos(θ/2) den and
  // divided by the sum of the absolute values of its terms — a relative (backward) residual,
  // finite at half turns and meaningful where a nearly flat tetrahedron sends num, den → 0.
  std::array<double, 2> rotation{};
  // algeq3, algeq4 (eq. 4.22): t/2 − S·(Q − U), length unit.
  std::array<double, 2> translation{};
  // eq. (4.20): c sin 2δ_i + 2 d_i sin κ, length unit.
  std::array<double, 2> cylindroid{};
  double max_abs() const;
};

DesignResiduals design_residuals(const ModifiedYu& yu, const std::array<PrincipalScrewPlace, 2>& s);

}  // namespace screwmesh::geom
