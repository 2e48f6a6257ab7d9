#pragma once
// FiniteScrewCylindroid: the ∞¹ finite screws that carry a directed line g1 with a point v1 on it
// onto the line g2 with the point v2 (Ramahi-Tokad, the whole paper; docs/conventions.md conventions).
//
// The generators are parametrized by α ∈ [−π, π], the extra rotation about L2 after the minimal
// rotation T12 (eq. 14). Everything is evaluated with the half angle (s, c) = (sin α/2, cos α/2)
// instead of tan(α/2), so α = ±π (the limiting generator, e → ∞) is an ordinary point.
// Positions on the nodal line are measured from C0, the foot of the α = π generator, which
// stays well conditioned when g1 and g2 are nearly antiparallel (Sticher's origin then runs off
// to infinity); only nearly parallel g1, g2 — where the cylindroid itself becomes infinitely
// long — are ill conditioned, and exactly parallel ones are refused.
#include <array>
#include <span>
#include <string>

#include "screwmesh/geom/finite_screw.h"
#include "screwmesh/geom/screw.h"

namespace screwmesh::geom {

class FiniteScrewCylindroid {
 public:
  // g1, g2: directions of the line in places 1 and 2 (non-zero; normalized here); v1, v2: the
  // point on it in both places (length unit), all in any world frame. Refuses (InputError naming
  // the argument, "g1" … "v2") non-finite or zero input, g2 parallel to g1 within
  // kParallelTolerance (the screw axes are then parallel lines, no nodal line) and the identity.
  // Antiparallel g2 = −g1 and a fixed point v1 = v2 are accepted: their limiting cylindroids are
  // flat pencils of lines.
  FiniteScrewCylindroid(const Vec3& g1, const Vec3& v1, const Vec3& g2, const Vec3& v2);

  // sin β below this (radians, about half the angle between g1 and g2) is "parallel".
  static constexpr double kParallelTolerance = 1e-9;

  const Vec3& g1() const { return g1_; }
  const Vec3& v1() const { return v1_; }
  const Vec3& g2() const { return g2_; }
  const Vec3& v2() const { return v2_; }

  // ---- eq. (35), corrected (docs/conventions.md, misprint 4, 5): half the signed distance between the lines along
  // g1 × g2, h = (v2 − foot2)·g2 − (v1 − foot1)·g1 from the feet of the common perpendicular, and
  // 2β = atan2(|g1 × g2|, g1·g2) ∈ [0, π], computed as β = atan2(|g1 − g2|, |g1 + g2|).
  double d() const { return d_; }
  double h() const { return h_; }  // 0 for exactly antiparallel lines (the feet are free)
  double beta() const { return beta_; }
  double sin_beta() const { return sb_; }
  double cos_beta() const { return cb_; }

  // Sticher's frame (eq. 17): x along g1 × g2, origin the midpoint of the common perpendicular,
  // g1 = (0, sin β, cos β), g2 = (0, −sin β, cos β). Maps Sticher coordinates to the world.
  RigidTransform sticher_to_world() const { return {axes_, origin_}; }
  RigidTransform world_to_sticher() const { return sticher_to_world().inverse(); }

  // ---- the general route, eqs. (13)-(16), in world coordinates.
  Mat3 t12() const;                  // rotation by 2β about g1 × g2, T12 g1 = g2
  Vec3 xi12() const;                 // ξ12 = v2 − T12 v1 (docs/conventions.md, misprint 3)
  RigidTransform h12() const { return {t12(), xi12()}; }
  Mat3 t2(double alpha) const;       // eq. (15): α right-handed about +g2
  Mat3 t1(double alpha) const;       // T1α = T2α T12
  Vec3 xi1(double alpha) const;      // ξ1α = v2 − T1α v1
  // $1α = $2α H12 (eq. 14), with $2α the rotation by α about L2 through v2.
  RigidTransform displacement(double alpha) const;
  // Its screw (θ1α, n1α, λ1α, ζ⊥1α) by Chasles (eqs. 7, 10, 12, 16).
  FiniteScrew screw_general(double alpha) const;

  // ---- the closed forms, eq. (19) (docs/conventions.md, misprint 2), α ∈ [−π, π].
  // The same screw in world coordinates; n·(g1 × g2) ≥ 0, θ ∈ (0, π].
  FiniteScrew screw(double alpha) const;
  double angle(double alpha) const;    // θ1α, radians: tan(θ/2) = √(sin²β + tan²(α/2)) / cos β
  double slide(double alpha) const;    // λ1α, length unit
  double slope(double alpha) const;    // e = tan(α/2) / sin β (eq. 20); ±∞-ish at α = ±π
  double nodal_y(double alpha) const;  // Yα (eq. 21): where the generator meets the nodal line

  // ---- the generator evaluator (eq. 38), for meshing. α ∈ [−π, π]; α = ±π is the limit.
  Line generator(double alpha) const;           // world line, oriented like screw(α)
  Line generator_pi() const { return generator(M_PI); }
  Vec3 direction(double alpha) const;           // n1α, world, unit
  Vec3 nodal_point(double alpha) const;         // world point where it meets the nodal line
  // FSC(α, t): the point at signed distance t along generator α from the nodal line.
  Vec3 surface_point(double alpha, double t) const;
  // out[k] = generator(alpha0 + k step) for a uniform grid (the mesher's case), without one
  // sincos per line: the half angle advances by a rotation, re-seeded every 32 steps so the
  // error stays at a few ulps. Every α on the grid must lie in [−π, π].
  void sample_generators(double alpha0, double step, std::span<Line> out) const;

  // ---- the nodal line and the extent of the surface (eqs. 21-23).
  Line nodal_line() const;           // through the centre (Ymid), along g1 − g2 (Sticher +y)
  Vec3 centre() const;               // world point at Ymid
  double y1() const;                 // the lower end (docs/conventions.md, misprint 6: eq 22's '+' root)
  double y2() const;                 // the upper end
  double y_mid() const;              // −h (sin²β + 1) / (4 sin β)
  double half_length() const;        // (Y2 − Y1)/2 = cos β √(h²cos²β + 4d²) / (4 sin β)
  Vec3 end_point(int i) const;       // world point at Y1 (i = 0) or Y2 (i = 1)
  double alpha_y1() const;           // the generator through Y1 (eq. 22)
  double alpha_y2() const;           // the generator through Y2
  // The two α whose generators meet the nodal line at Y (eq. 23); Y in [Y1, Y2] (InputError
  // "Y" otherwise, or when all generators meet the nodal line at one point).
  std::array<double, 2> alphas_at(double y) const;
  // The two central generators (through Ymid, mutually perpendicular): the principal axes,
  // largest Parkin pitch first.
  std::array<double, 2> central_alphas() const;
  std::array<double, 2> central_slopes() const;  // e1mid, e2mid; their product is −1

  // ---- the 2-system, eqs. (24)-(34).
  // Parkin's pitch λ / (2 tan(θ/2)) (eq. 33 with R4 = 0); 0 at α = ±π.
  double parkin_pitch(double alpha) const;
  // eq. (32)-(33): the only pitches that make the generators a 2-system, Parkin's plus R4.
  double pitch(double alpha, double r4 = 0.0) const { return parkin_pitch(alpha) + r4; }
  double pitch_of_slope(double e, double r4 = 0.0) const;  // eq. (32) as printed, in e
  double pitch_max() const;          // Parkin pitch of central_alphas()[0]
  double pitch_min() const;
  // The unit screw of generator α with pitch parkin + r4 (eq. 25), world Plücker coordinates.
  DualVector unit_screw(double alpha, double r4 = 0.0) const;
  // The basis screws of eq. (34) in the world, unit: ℘α=0 along g1 × g2 through Y = −h/(2 sin β)
  // with pitch r4 − d cot β; ℘α=π along g1 + g2 through Y = −h sin β / 2 with pitch r4 (docs/conventions.md, misprint 7).
  Screw basis_alpha_0(double r4 = 0.0) const;
  Screw basis_alpha_pi(double r4 = 0.0) const;

  // α of the generator whose Sticher direction is (cos φ, 0, sin φ), φ any angle (the line, not
  // its orientation, is meant): α = 2 atan(sin β tan φ) ∈ (−π, π].
  double alpha_of_direction_angle(double phi) const;

 private:
  struct Half { double s, c, dd; };  // sin α/2, cos α/2, D = s² + sin²β c²
  Half half(double alpha) const;
  double u_of(const Half& q) const;  // nodal coordinate from C0 (Y − Yπ)
  Line generator_of(double s, double c) const;
  double phi0() const;               // direction angle of the Y1 generator

  Vec3 g1_, v1_, g2_, v2_;
  Mat3 axes_;                // columns x, y, z of Sticher's frame in the world
  Vec3 x_, y_, z_;
  Vec3 origin_;              // Sticher's origin
  Vec3 c0_;                  // nodal point of the α = π generator (Y = −h sin β / 2)
  double beta_ = 0, sb_ = 0, cb_ = 0;
  double d_ = 0, h_ = 0, hc_ = 0;  // hc_ = h cos β, well conditioned where h is not
};

}  // namespace screwmesh::geom
