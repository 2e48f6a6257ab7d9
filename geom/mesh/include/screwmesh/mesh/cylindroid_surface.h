#pragma once
// cylindroid_surface: the cylindroid as a RuledSurface in its canonical form (Plücker's conoid).
#include "screwmesh/geom/finite_screw_cylindroid.h"
#include "screwmesh/mesh/ruled_surface.h"

namespace screwmesh::mesh {

// The cylindroid whose principal frame (Z along the nodal line, origin at the centre where the
// principal axes cross, X and Y the principal axes) is principal_frame (principal → world), of
// half nodal length A (length unit, A ≥ 0: the nodal segment is z ∈ [−A, A]). Its generator at
// orientation θ (radians, about Z from X) is the line through (0, 0, A sin 2θ) along
// (cos θ, sin θ, 0), i.e. z = A sin 2θ (Perez Gracia eq. (3.11) in the principal frame); u = θ over
// [theta0, theta1] and t ∈ [t0, t1] measured from the nodal line. θ and θ + π are the same line, so
// a range of length π with t symmetric about 0 is the whole surface.
// Throws core::InputError (fields "half_length", "theta", "t") for non-finite or empty ranges.
RuledSurface cylindroid_surface(const geom::RigidTransform& principal_frame, double half_length,
                                double theta0, double theta1, double t0, double t1);

// Ramahi-Tokad's finite screw cylindroid over α ∈ [alpha0, alpha1] ⊂ [−π, π] and t ∈ [t0, t1]
// (eq. (38): FSC(α, t), t measured from the nodal line), in c's world frame. Its nodal line is
// c.nodal_line(). α = ±π are ordinary generators (c evaluates half angles), so [−π, π] is the
// whole surface. Throws core::InputError ("alpha", "t") for non-finite or empty ranges.
RuledSurface finite_screw_cylindroid_surface(const geom::FiniteScrewCylindroid& c, double alpha0,
                                             double alpha1, double t0, double t1);

// The nodal line of cylindroid_surface(principal_frame, …): the principal Z axis, directed +Z.
inline geom::Line cylindroid_nodal_line(const geom::RigidTransform& principal_frame) {
  return principal_frame.apply(geom::Line{geom::Vec3::UnitZ(), geom::Vec3::Zero()});
}

}  // namespace screwmesh::mesh
