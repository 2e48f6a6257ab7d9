#pragma once
// The common normal of two lines and their dual angle (Perez Gracia appendix 1: LINENORM gives the
// feet, NORMALINE the normal line, ANGDIST the dual angle).
#include "screwmesh/geom/dual_number.h"
#include "screwmesh/geom/line.h"

namespace screwmesh::geom {

struct CommonNormal {
  Vec3 foot_a = Vec3::Zero();  // where the normal meets a (length unit)
  Vec3 foot_b = Vec3::Zero();  // where the normal meets b (length unit)
  Line normal;                 // through foot_a, unit direction n
  // θ̂ = θ + ε d: b is a screwed by θ (radians, right hand about n) and slid by d (length unit,
  // signed, foot_b = foot_a + d n). With â, b̂ the unit dual vectors of the lines,
  // â·b̂ = cos θ̂ and â×b̂ = sin θ̂ n̂ (Perez Gracia appendix 1).
  DualNumber angle;
  bool parallel = false;       // the normal is not unique (a ∥ b, or a = ±b)
};

// The common normal directed from a to b: n = unit(a.direction × b.direction), so θ ∈ (0, π) and d
// may be negative (the sign Perez Gracia's principal frame uses, docs/conventions.md).
// Lines whose directions make a sine ≤ parallel_tol are treated as parallel (then θ = 0, or π for
// antiparallel lines): the normal is the perpendicular from a's foot point a.point() to b, with
// d ≥ 0; for coincident lines (d = 0 to rounding) it is any_perpendicular(a.direction) through
// a.point(). Below the tolerance the feet (at distance ~ |r|/sin θ) lose digits as eps / sin θ.
CommonNormal common_normal(const Line& a, const Line& b, double parallel_tol = 1e-10);

}  // namespace screwmesh::geom
