#pragma once
// FiniteScrew: a rigid displacement as a finite twist (Chasles): rotation by angle θ ∈ [0, π] about
// the axis through point ζ⊥ along unit n, then translation λ along n. Ramahi-Tokad's quadruple
// (θ, n, λ, ζ⊥), eqs. (6)-(12).
#include <limits>

#include "screwmesh/geom/rigid_transform.h"

namespace screwmesh::geom {

// What a displacement is, as a screw.
enum class ScrewKind {
  screw,        // a proper screw axis (rotation angle > 0)
  translation,  // pure translation: infinite pitch, the axis has a direction but no location
  identity,     // no motion: no axis at all
};

struct FiniteScrew {
  Vec3 axis = Vec3::UnitZ();     // n, unit; for a translation the slide direction
  Vec3 point = Vec3::Zero();     // ζ⊥, the foot of the perpendicular from the origin to the axis
  double angle = 0.0;            // θ in radians, in [0, π]
  double translation = 0.0;      // λ, length unit, along n
  ScrewKind kind = ScrewKind::identity;

  // Rotation angles below this (radians) are read as a pure translation.
  static constexpr double kMinAngle = 1e-12;

  // A twist about a line by angle (radians, any sign) and slide (length unit); normalized so
  // that θ ∈ [0, π].
  static FiniteScrew from_axis(const Line& axis, double angle, double slide);
  // Chasles: the screw of a rigid displacement (Ramahi-Tokad eqs. (7), (10), (12), with eq. 7's
  // misprint corrected). At θ = π the axis sign is chosen so that its largest component is
  // positive.
  static FiniteScrew from_transform(const RigidTransform& t);

  // The screw matrix (Ramahi-Tokad eq. (9)) as a rigid transform.
  RigidTransform to_transform() const;
  // The screw axis as a line (meaningful for kind == screw).
  Line axis_line() const { return Line{axis, point.cross(axis)}; }
  // The inverse displacement: same axis line reversed, same angle, same slide.
  FiniteScrew inverse() const { return {-axis, point, angle, translation, kind}; }

  // Cardinal pitch λ/θ (length unit per radian); +∞ for a translation, NaN for the identity.
  double pitch() const;
  // Parkin's pitch λ / (2 tan(θ/2)) (Ramahi-Tokad eq. (33)); 0 at a half turn.
  double parkin_pitch() const;
  // Perez Gracia's screw of the displacement (docs/conventions.md conventions): tan(θ/2)(n + ε ζ⊥×n) +
  // ε (λ/2) n, of magnitude tan(θ/2) and Parkin's pitch. Infinite at θ = π.
  DualVector rodrigues_screw() const;
  // Appendix 1's dual magnitude tan(θ̂/2) with θ̂ = θ + ελ.
  DualNumber half_tangent() const;
};

}  // namespace screwmesh::geom
