#pragma once
// The linear combination of two generators of a finite screw cylindroid, and the physical
// properties of the screw it gives (Ramahi-Tokad eqs. 36-37 and Example 2): the 2-system with
// pitch Parkin + R4 is closed under combination, and the result does not depend on R4.
#include "screwmesh/geom/finite_screw_cylindroid.h"

namespace screwmesh::geom {

struct GeneratorCombination {
  DualVector screw;            // μ1 ℘(α1) + μ2 ℘(α2) of unit screws (eq. 36), world, unnormalized
  double slope = 0;            // e3 (eq. 37); ±∞-like when the result is the α = π generator
  double alpha = 0;            // α3, the generator the result lies on, in (−π, π]
  double normalising_factor = 0;  // 1/√(1 + e3²) (Example 2: ℘13 = factor · ((1, 0, e3); …))
  // Physical properties read off the normalized screw, oriented like the generator α3:
  Vec3 direction;              // n13, unit
  Vec3 point;                  // ζ⊥13 = N13 m13⁰, the foot from the world origin
  double translation = 0;      // λ13 = n13·(v2 − v1), length unit
  double pitch = 0;            // p13 = n13·m13⁰ = Parkin + R4, length unit
  double angle_from_pitch = 0; // θ13 from eq. (33): tan(θ/2) = λ / (2 (p − R4)); NaN if λ = p − R4 = 0
  double angle = 0;            // θ13 by the closed form at α3 (always defined)
};

// μ1 ℘(α1) + μ2 ℘(α2) with both unit screws of pitch Parkin + r4; α in [−π, π]; (μ1, μ2) ≠ 0
// and the two generators distinct, else the result has no direction (InputError "mu").
GeneratorCombination combine_generators(const FiniteScrewCylindroid& fsc, double alpha1, double mu1,
                                        double alpha2, double mu2, double r4 = 0.0);

}  // namespace screwmesh::geom
