#pragma once
// ThreePoseMotion: the Bennett coupler motion through three poses as a conic of the image space of
// dual quaternions, and its two RR dyads in closed form — the core of the three-position synthesis
// of spatial RR dyads (Perez Gracia chs. 4-5).
//
// The three poses 1, Q2, Q3 (pose 1 at the identity) span a plane X = x0 + x1 E1 + x2 E2 of dual
// quaternions; the plane meets Study's quadric in one conic, and that conic is the coupler motion
// of the Bennett linkage whose dyads solve the task (Huang: the relative screws of a Bennett
// coupler form a 2-system; Perez Gracia §2.5). On the plane, Study's form B (the dual part of
// X X̃) and the real norm form Ω (its real part) are 3×3 symmetric matrices. Write the motion as
// a quadratic motion polynomial C(t) = c (t − k)(t − h), a rotation about the fixed axis times a
// rotation about the moving axis. The norm of each factor, (t − k0)² + b², vanishes at a complex
// conjugate pair t = k0 ± i b, where C(t) is a complex point X of the conic with Ω(X, X) = 0 —
// a base point of the pencil B − μΩ — and there (i − K̂) C(X) = 0 with K̂ the axis as a unit dual
// vector. The four base points are two conjugate pairs; the real lines through each pair are the
// two real lines of the one indefinite degenerate member of the pencil, μ = μ₂ the middle
// generalized eigenvalue. With eigenvectors vj (VᵀΩV = I), α = √(μ₂ − μ₁), β = √(μ₃ − μ₂) and
// γ = √(μ₃ − μ₁), those chords carry the base points P ± i Q± with P = v₂ and
// Q± = (α v₃ ∓ β v₁) / γ, Ω-orthonormal. Solving (i − K̂)(C_P + i C_Q) = 0 gives the fixed axis
// K̂ = C_P C_Q⁻¹ on one chord, and C(X)(i − Ĥ) = 0 the moving axis Ĥ = C_Q⁻¹ C_P on the other:
//   dyad 0 = (C_P C_Q−⁻¹, C_Q+⁻¹ C_P),  dyad 1 = (C_P C_Q+⁻¹, C_Q−⁻¹ C_P).
// The real parts of C_P, C_Q are Ω-orthonormal, so every inverse is of a unit quaternion. Exactly
// two dyads, always real, whenever the middle eigenvalue is simple (Perez and McCarthy 2003:
// "there are always two solutions"). The only iterative step is the symmetric-definite 3×3
// eigenvalue problem (Cholesky and implicit symmetric QR: globally convergent, backward stable).
#include <array>

#include "screwmesh/geom/rr_dyad.h"

namespace screwmesh::geom {

// Why a task has no isolated real solution (Degeneracy::none when it has two).
enum class Degeneracy {
  none,
  parallel,      // R12 and R13 turn about parallel axes: the norm form Ω is singular
  split_conic,   // Study's form is singular on the plane: the conic is a line pair, which happens
                 // iff a relative displacement D12, D13 or D23 has zero slide
  double_chord,  // the middle eigenvalue is double: both chords, so both dyads, coincide
};

struct ThreePoseMotion {
  std::array<DualQuaternion, 3> basis{};  // 1, E1 ∝ Q2 − 1, E2 ∝ Q3 − 1 (unit real parts)
  Eigen::Matrix3d norm_form = Eigen::Matrix3d::Zero();   // Ω, dimensionless
  Eigen::Matrix3d study_form = Eigen::Matrix3d::Zero();  // B, length unit
  Eigen::Vector3d eigenvalues = Eigen::Vector3d::Zero(); // μ₁ ≤ μ₂ ≤ μ₃ of B − μΩ (length)
  Eigen::Matrix3d eigenvectors = Eigen::Matrix3d::Zero();  // v₁, v₂, v₃ with VᵀΩV = I
  std::array<Eigen::Vector3d, 2> chord{};  // Q+, Q−: base points v₂ ± i Q on the two chords
  std::array<RRDyad, 2> dyads{};           // (fixed, moving at pose 1) from chords (−, +), (+, −)
  Degeneracy degeneracy = Degeneracy::none;  // when not none, chord and dyads are not set
  double degeneracy_measure = 0.0;           // the relative size that fell below its tolerance

  // The dual quaternion Σ x_j basis_j of plane coordinates x (not unit).
  DualQuaternion point(const Eigen::Vector3d& x) const;
};

// The motion through the identity, q12 and q13 (unit dual quaternions of D12 and D13, any sign)
// and its two dyads. tol is the relative size below which Ω's volume, Study's form or the
// eigenvalue gap counts as zero. Works in any frame; precision is best with the origin near the
// task, where the dual parts carry no large lever arm.
ThreePoseMotion three_pose_motion(const DualQuaternion& q12, const DualQuaternion& q13,
                                  double tol = 1e-12);

}  // namespace screwmesh::geom
