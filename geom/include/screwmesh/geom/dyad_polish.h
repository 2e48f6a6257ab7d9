#pragma once
// Newton's method on the reaching equations of an RR dyad over two displacements, D_1i =
// Rot_G(θ_i) · Rot_W(φ_i), i = 2, 3: twelve equations (two twists of the error E_i =
// Rot_G Rot_W D_1i⁻¹) in twelve unknowns (four for each line, four angles). It only polishes the
// closed-form dyads of three_pose_motion to the last digits; it is not a solver (it starts at the
// closed form, and keeps the start when a step does not reduce the residual).
#include <array>

#include "screwmesh/geom/rr_dyad.h"

namespace screwmesh::geom {

struct PolishedDyad {
  RRDyad dyad;
  std::array<double, 2> theta{}, phi{};  // radians, for the two displacements
  double residual = 0.0;                 // max over both of |rotation error|, |translation error| / scale
  int steps = 0;                         // Newton steps taken (accepted)
};

// How far `reached` is from `goal`: the largest entry of the rotation difference and of the
// translation difference divided by scale (a length: 1 gives the residual in input units).
double reach_gap(const RigidTransform& reached, const RigidTransform& goal, double scale);

// The error of dyad at angles (θ, φ) against d: reach_gap of its displacement Rot_G Rot_W.
double reach_error(const RRDyad& dyad, double theta, double phi, const RigidTransform& d, double scale);

// Up to max_steps Newton steps from (start, θ, φ) on the two displacements d; scale (length) balances
// translations against rotations.
PolishedDyad polish_dyad(const RRDyad& start, const std::array<double, 2>& theta,
                         const std::array<double, 2>& phi, const std::array<RigidTransform, 2>& d,
                         double scale, int max_steps = 4);

}  // namespace screwmesh::geom
