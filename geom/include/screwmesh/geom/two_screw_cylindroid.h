#pragma once
// TwoScrewCylindroid: the 2-system spanned by two screws S_A, S_B and the cylindroid its axes rule
// (Perez Gracia ch. 3, eqs. (3.1)-(3.24), with the docs/conventions.md corrections of eqs. 3.11, 3.13, 3.18,
// 3.24). Angles in radians, lengths and pitches in the input's unit.
//
// Frames. The "A frame" has its origin at the foot of the common normal on S_A, X = s_A,
// Z = unit(s_A × s_B) along the common normal and Y = Z × X; the orientation angle θ of a
// generator is measured from s_A about Z (eq. 3.15 with θ_A = z_A = 0). The principal frame (docs/conventions.md
// "Perez Gracia's principal frame") has the same Z, X = s_A rotated by σ/2 about Z (the
// minimum-pitch principal axis), Y the maximum-pitch principal axis, origin at foot_a + z0 Z.
#include <array>
#include <string>

#include "screwmesh/geom/rigid_transform.h"
#include "screwmesh/geom/screw.h"

namespace screwmesh::geom {

// What the two screws span.
enum class CylindroidKind {
  cylindroid,  // a proper cylindroid: P_max > P_min
  pencil,      // equal pitches on intersecting axes: a plane pencil of lines through the centre,
               // all of one pitch (A = 0; the principal axes are then s_A and Z × s_A, σ = 0)
};

struct TwoScrewCylindroid {
  Screw screw_a, screw_b;    // the generating screws as given (unit directions)
  Vec3 foot_a, foot_b;       // feet of the common normal on S_A and S_B
  double delta = 0.0;        // δ ∈ (0, π): angle from s_A to s_B about Z
  double d = 0.0;            // distance along Z from S_A to S_B (signed; eq. 3.10's d = z_B − z_A)
  double sigma = 0.0;        // σ ∈ (−π, π], docs/conventions.md atan2 form of eq. (3.13); σ/2 locates X
  double amplitude = 0.0;    // A ≥ 0 of eq. (3.12) = (P_max − P_min)/2
  double z0 = 0.0;           // eq. (3.20): the centre's distance from foot_a along Z
  double pitch_max = 0.0;    // eq. (3.16)
  double pitch_min = 0.0;    // eq. (3.16)
  RigidTransform principal_frame;  // principal coordinates → world
  CylindroidKind kind = CylindroidKind::cylindroid;

  // sin δ below this is read as parallel axes (the feet of the common normal lose every digit).
  static constexpr double kMinSinDelta = 1e-9;

  // The cylindroid of the pair of screws (a, b). Refuses (InputError naming "screws[0]" for a,
  // "screws[1]" for b) parallel or antiparallel axes — their 2-system holds a pure translation and
  // has no principal axes or nodal line — and identical screws (a 1-system); and non-finite or
  // zero input.
  static TwoScrewCylindroid from_screws(const Screw& a, const Screw& b);

  // Unit vectors of the frames, world coordinates.
  Vec3 nodal_direction() const { return principal_frame.rotation.col(2); }  // Z
  Vec3 min_axis_direction() const { return principal_frame.rotation.col(0); }  // X
  Vec3 max_axis_direction() const { return principal_frame.rotation.col(1); }  // Y
  // Where the principal axes cross the nodal line.
  Vec3 centre() const { return principal_frame.translation; }
  // The nodal line through the centre along Z (common normal of every generator).
  Line nodal_line() const { return Line::from_point_direction(centre(), nodal_direction()); }
  // The two ends of the surface on the nodal line, centre ∓ A Z (eq. 3.16's z_min, z_max).
  std::array<Vec3, 2> ends() const;
  // The principal axes as screws (eq. 3.19-3.21): of pitch P_max (along Y) and P_min (along X).
  Screw max_pitch_axis() const { return principal_generator(0.5 * M_PI); }
  Screw min_pitch_axis() const { return principal_generator(0.0); }

  // Pitch P(θ) and distance z(θ) from foot_a along Z of the generator at orientation θ from s_A:
  // the sinusoidal form, eq. (3.15).
  double pitch_at(double theta) const;
  double distance_at(double theta) const;
  // The generator at orientation θ from s_A about Z, in world coordinates (eq. 3.15).
  Screw generator(double theta) const { return principal_generator(theta - 0.5 * sigma); }
  // The generator at angle φ from the minimum-pitch axis X about Z: canonical form, eq. (3.22),
  // z = A sin 2φ and P = (P_max + P_min)/2 − A cos 2φ.
  Screw principal_generator(double phi) const;
  // Unit-magnitude coefficients (a, b) with generator(θ) = a S_A + b S_B, both unit (eq. 3.8).
  std::array<double, 2> combination(double theta) const;

  // Corrected eq. (3.18): (P − P̄)² + (z − z0)² − A², z measured like distance_at; 0 on the surface.
  double circle_residual(double pitch, double z) const;
  // Corrected eq. (3.24) at a world point: z(x² + y²) − (P_max − P_min) x y in principal
  // coordinates (length³); 0 exactly on the surface.
  double canonical_residual(const Vec3& world_point) const;
};

}  // namespace screwmesh::geom
