#pragma once
// kit_link_solid: a bolted kit's link i of a LinkLayout (LinkSizes::bolt) as an ExactSolid (world
// frame at the build pose, mm): each printed piece the convex hull of its rod or ball and its keel's
// points, less each joint's teardrop hole — the pieces and points mesh::kit_link_parts
// tessellates, with the holes' exact circles where the mesh circumscribes them.
#include "screwmesh/geom/exact_solid.h"
#include "screwmesh/geom/link_layout.h"

namespace screwmesh::geom {

// The points a keel adds to piece p's rod or ball (ConvexPart::keel; none without a keel).
std::vector<Vec3> keel_points(const ConvexPart& p);

// The teardrop hole through boss or ring p: its clearance circle of `radius` (mm), run on 1 mm past
// both faces, with a crown kKeelSteepness steep toward the unit `up` (none where up is zero).
ConvexHullSolid teardrop_hole(const ConvexPart& p, double radius, const Vec3& up);

// Link i (0…3) of the kit: its pieces but the hardware, less the holes of its boss and ring.
ExactSolid kit_link_solid(const LinkLayout& kit, int i);

}  // namespace screwmesh::geom
