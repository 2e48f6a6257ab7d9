#pragma once
// Composition of finite screws and the relative screw of two displacements (Perez Gracia
// appendix 1, SCREWAXIS2), by screw matrices and by the screws of magnitude tan(θ̂/2).
#include "screwmesh/geom/finite_screw.h"

namespace screwmesh::geom {

// The screw of the displacement "first a, then b" (both in the world frame): of b·a.
FiniteScrew compose(const FiniteScrew& a, const FiniteScrew& b);
// The relative screw from displacement a to displacement b: the one that, applied after a, gives
// b, i.e. of b·a⁻¹ (D_1i = P_i P_1⁻¹ of docs/conventions.md for a = P_1, b = P_i).
FiniteScrew relative_screw(const RigidTransform& a, const RigidTransform& b);

// Appendix 1's screw of a displacement, tan(θ̂/2) ŝ with θ̂ = θ + ελ and ŝ the unit axis line:
// magnitude tan(θ/2), pitch λ / sin θ (not Parkin's, see docs/conventions.md and FiniteScrew::rodrigues_screw).
// (0, λ/2 n) for a translation, 0 for the identity; infinite at a half turn.
DualVector half_tangent_screw(const FiniteScrew& s);
// The finite screw of a screw tan(θ̂/2) ŝ (SCREWAXIS2's last step): θ = 2 atan|s|,
// λ = 2 s·s⁰ / (|s| (1 + |s|²)), the axis by AXISCREW. A real part below tan(kMinAngle/2) is read
// as a translation by 2 s⁰ (the axis location is then lost, as in FiniteScrew::from_transform).
FiniteScrew finite_screw_from_half_tangent(const DualVector& k);
// SCREWAXIS2: the screw of "first a, then b" from the screws tan(θ̂/2) ŝ of each,
// S_c = (S_b + S_a + S_b × S_a) / (1 − S_b · S_a) — the dual form of Rodrigues' composition of
// rotations. Singular when the composite is a half turn (1 − S_b·S_a has zero real part).
DualVector compose_half_tangent(const DualVector& a, const DualVector& b);

}  // namespace screwmesh::geom
