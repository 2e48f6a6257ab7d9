#pragma once
// Modified Yu's coordinates (Perez Gracia §4.6, Fig. 4.6): the Bennett tetrahedron of an RR dyad
// in the principal frame of its cylindroid. The fixed axis G passes through the tetrahedron vertex
// (a cos κ/2, a sin κ/2, −c/2), the moving axis W through (b cos κ/2, −b sin κ/2, c/2): a and b
// are half the diagonals (signed), c the height (signed), κ the angle between the diagonals.
// The other dyad of the same Bennett linkage is the half turn about Z with fixed and moving
// exchanged, (b, a, −c, 2π − κ) (docs/conventions.md).
#include "screwmesh/geom/rr_dyad.h"

namespace screwmesh::geom {

struct ModifiedYu {
  double a = 0.0;      // length unit
  double b = 0.0;      // length unit
  double c = 0.0;      // length unit
  double kappa = 0.0;  // radians, in [0, 2π)

  // The tetrahedron vertices on G and on W (principal coordinates).
  Vec3 fixed_vertex() const;
  Vec3 moving_vertex() const;
  // G and W in principal coordinates: eqs. (4.18) and (4.19), oriented as printed (directions
  // (2bc sin κ/2, 2bc cos κ/2, 4ab sin κ/2 cos κ/2) and (−2ac sin κ/2, 2ac cos κ/2, …)).
  RRDyad dyad() const;
  // The other dyad's coordinates (b, a, −c, 2π − κ).
  ModifiedYu partner() const;

  // The coordinates of a dyad given in principal coordinates: the vertices are the feet of the
  // common normal of G and W. Exact for the dyads of a three-position task; for any other dyad the
  // parts of the feet that do not fit the tetrahedron (z_G ≠ −z_W, feet not symmetric about X)
  // are averaged out — fit_residual says how far off they were (length unit).
  static ModifiedYu from_dyad(const RRDyad& principal, double* fit_residual = nullptr);
};

}  // namespace screwmesh::geom
