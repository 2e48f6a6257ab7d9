#pragma once
// link_solid: the printed Bennett link i of a LinkLayout as an ExactSolid (world frame at the
// build pose, mm), the one source of the link's radii, stations and frames for its mesh
// (mesh::bennett_link_parts) and for its exact B-rep (cad::write_step).
#include "screwmesh/geom/exact_solid.h"
#include "screwmesh/geom/link_layout.h"

namespace screwmesh::geom {

// Each rod of a cranked bar runs on past its knees by this many bar radii, so that consecutive
// rods overlap there; the rim of the run-on end stays within the layout's knee ball
// (√(0.45² + 1) = 1.097 < 1.12 bar radii), so the rods lie inside the layout's pieces.
inline constexpr double kKneeRun = 0.45;

// Link i (0…3): the bar's rods in order along it, then two turned profiles — lathes[0] at joint i,
// the boss with its pin through the mate's ring and the head beyond, and lathes[1] at joint i+1,
// the ring whose hole (bore points) takes the next link's pin with the radial clearance.
ExactSolid link_solid(const LinkLayout& layout, int i);

}  // namespace screwmesh::geom
