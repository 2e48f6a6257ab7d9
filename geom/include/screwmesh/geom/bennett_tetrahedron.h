#pragma once
// BennettTetrahedron: the tetrahedron whose vertices are the joint feet of a Bennett linkage, in
// Modified Yu's coordinates (Perez Gracia §4.5-4.6, eqs. (4.18)-(4.19)). Origin at the centre of
// the tetrahedron, Z along the common perpendicular of its two diagonals (the nodal line of the
// coupler's cylindroid); the main diagonal A C (length 2|a|) lies at z = −c/2 along
// (cos κ/2, sin κ/2, 0), the upper diagonal B D (length 2|b|) at z = +c/2 along (cos κ/2, −sin κ/2, 0).
// The joints pass through A (fixed G), B (moving W), C (moving V), D (fixed H): the loop is
// G–W–V–H. Yu's original frame (§4.5) is the same with its origin at the midpoint of the main
// diagonal, the "base": see yu_frame().
#include <array>

#include "screwmesh/geom/rigid_transform.h"

namespace screwmesh::geom {

struct BennettTetrahedron {
  double a = 1.0;      // half the main diagonal (signed; length unit)
  double b = 1.0;      // half the upper diagonal (signed; length unit)
  double c = 1.0;      // height, the distance between the diagonals (signed; length unit)
  double kappa = 1.0;  // κ, angle between the diagonals (radians)

  // The fixed axis G of the dyad (a, b, c, κ), eq. (4.18), and its moving axis W, eq. (4.19), in
  // Modified Yu's coordinates (unit directions).
  Line fixed_axis() const;
  Line moving_axis() const;
  // The other dyad of the same linkage, (b, a, −c, 2π − κ) (docs/conventions.md): its fixed axis is H through D,
  // its moving axis V through C.
  BennettTetrahedron second_dyad() const;
  // The vertices A (on G), B (on W), C (on V), D (on H), Modified Yu's coordinates.
  std::array<Vec3, 4> vertices() const;
  // Yu's coordinates → Modified Yu's coordinates: a shift by −c/2 along Z.
  RigidTransform yu_frame() const { return RigidTransform::translation_along(Vec3::UnitZ(), -0.5 * c); }

  // The inverse of eqs. (4.18)-(4.19): (a, b, c, κ) from a dyad's fixed and moving axes given in
  // Modified Yu's coordinates, with κ ∈ [0, 2π) ((a, b, κ) and (−a, −b, κ + 2π) are one dyad).
  // residual (optional): the distance of the given lines from the rebuilt ones, max over direction
  // and moment — large when the dyad does not sit in Modified Yu's position.
  static BennettTetrahedron from_dyad(const Line& fixed, const Line& moving, double* residual = nullptr);
};

}  // namespace screwmesh::geom
