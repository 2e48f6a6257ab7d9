#pragma once
// RRDyad: the spatial RR chain of Perez Gracia ch. 2 — a fixed axis G and a moving axis W — and
// the inverse problem of reaching a displacement with it: D = Rot_G(θ) · Rot_W(φ) (docs/conventions.md
// convention: rotate about the moving axis W where it is at position 1, then about G).
#include "screwmesh/geom/dual_quaternion.h"

namespace screwmesh::geom {

struct RRDyad {
  Line fixed_axis;   // G
  Line moving_axis;  // W, where it is at the reference position

  // Rot_G(θ) · Rot_W(φ), angles in radians (right hand about the axis directions).
  RigidTransform displacement(double theta, double phi) const;
  // The same dyad in other coordinates: both axes carried by t.
  RRDyad transformed(const RigidTransform& t) const { return {t.apply(fixed_axis), t.apply(moving_axis)}; }
};

// The joint angles that reach a displacement and how well they reach it.
struct DyadReach {
  double theta = 0.0;     // about the fixed axis, radians in (−π, π]
  double phi = 0.0;       // about the moving axis, radians in (−π, π]
  double residual = 0.0;  // max |D − Rot_G(θ) Rot_W(φ)| over the 3×4 matrix entries
};

// The angles (θ, φ) of dyad that best reach d, and the residual. The unit dual quaternion of d is
// written in the basis 1, Ĝ, Ŵ, ĜŴ of the dyad's image (Perez Gracia eq. 2.8: its coefficients are
// cθcφ, sθcφ, cθsφ, sθsφ of the half angles), solved by least squares over all eight components —
// translations included, so that nearly parallel axes (nearly planar dyads) keep their digits —
// and the half angles are read off that rank-one 2×2 array.
DyadReach reach(const RRDyad& dyad, const RigidTransform& d);

}  // namespace screwmesh::geom
