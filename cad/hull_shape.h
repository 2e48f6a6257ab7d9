#pragma once
// hull_shape: the exact B-rep of a geom::ConvexHullSolid — the convex hull of a round rod (or a
// ball) and a few points — face by face: the rod's end planes and its cylinder where they stay on
// the hull, the planes that touch the points and the circles, and the oblique cones from a point
// to an arc of an end circle (ruled surfaces, exact: a line through the point and the circle).
// Only cad/*.cpp include this header (it includes OCCT's).
#include <string>

#include <TopoDS_Shape.hxx>

#include "screwmesh/geom/exact_solid.h"

namespace screwmesh::cad {

// The hull as one closed solid (mm). Throws core::Error (internal) naming `solid` when it cannot be made.
TopoDS_Shape hull_shape(const geom::ConvexHullSolid& hull, const std::string& solid);

}  // namespace screwmesh::cad
