#pragma once
// Three-position synthesis of spatial RR dyads (Perez Gracia chs. 4-5; Tsai and Roth 1973): the
// two dyads that reach three given positions, the Bennett linkage they form, the cylindroid of the
// relative screws with its principal frame, Modified Yu's coordinates of each dyad, and the proof:
// for every dyad and position the joint angles that reach it and the residual.
//
// Method (three_pose_motion.h): the quadratic motion through the three poses and its two
// factorizations, in closed form up to one symmetric 3×3 eigenvalue problem. The printed design
// equations (4.20)-(4.22) are evaluated at the result as its cross-check, and each dyad is
// verified against the input by reach() with no help from the solver.
#include <array>
#include <string>

#include "screwmesh/geom/design_equations.h"
#include "screwmesh/geom/two_screw_cylindroid.h"

namespace screwmesh::geom {

// The dimensions of the Bennett linkage G–W–V–H formed by the two dyads (G, W) and (H, V):
// cranks G–W and H–V, ground G–H, coupler W–V (eq. 2.2: sin ρ / r = sin ξ / p).
struct BennettDimensions {
  double r = 0.0, rho = 0.0;  // crank length (length unit) and twist (radians, (0, π))
  double p = 0.0, xi = 0.0;   // ground/coupler length and twist
  // How far the four links are from Bennett's conditions: |GW| − |HV|, |GH| − |WV| (length) and
  // the twists likewise (radians), and sin ρ / r − sin ξ / p (1/length).
  double crank_mismatch = 0.0, link_mismatch = 0.0, twist_mismatch = 0.0, ratio_residual = 0.0;
};

struct SynthesizedDyad {
  RRDyad world;                    // fixed axis; moving axis where it is at position 1
  RRDyad principal;                // the same in the principal frame of the cylindroid
  ModifiedYu yu;                   // (a, b, c, κ)
  double yu_fit = 0.0;             // distance of the common-normal feet from the tetrahedron (length)
  std::array<DyadReach, 3> reach;  // positions 1, 2, 3: angles and residual of D_1i
  DesignResiduals design;          // eqs. (4.20)-(4.22) at yu
};

struct RRSynthesis {
  std::array<FiniteScrew, 2> relative_screws;  // S12, S13 in the world frame
  TwoScrewCylindroid cylindroid;                // of S12, S13 (Parkin pitch); its principal frame
  std::array<SynthesizedDyad, 2> dyads;         // (G, W) with yu.c ≥ 0, then (H, V)
  BennettDimensions bennett;
  double scale = 1.0;          // length scale of the task: residuals of translations are relative to it
  double max_residual = 0.0;   // largest reach residual over dyads and positions (matrix entries)
  double relative_residual = 0.0;  // the same with translation entries divided by scale
};

// Synthesis from three positions (moving frame → world, docs/conventions.md: D_1i = P_i · P_1⁻¹). Refuses with
// InputError naming the argument (e.g. "positions[2]") equal positions, pure translations between two
// positions, parallel relative screws, zero slide between two positions, and tasks with no
// isolated real solution.
RRSynthesis synthesize_rr(const std::array<RigidTransform, 3>& positions);
// Synthesis from the relative displacement screws S12, S13 (world frame); InputError names "s12"
// or "s13".
RRSynthesis synthesize_rr(const FiniteScrew& s12, const FiniteScrew& s13);

}  // namespace screwmesh::geom
