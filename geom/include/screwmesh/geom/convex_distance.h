#pragma once
// convex_distance: the distance between two convex parts by the Gilbert-Johnson-Keerthi
// algorithm, with a certified lower bound (the support-function duality gap) as well as the
// distance of two points that lie in the parts (an upper bound).
#include "screwmesh/geom/convex_part.h"

namespace screwmesh::geom {

struct ConvexDistance {
  double lower = 0.0;  // ≤ the true distance (0 when the parts meet)
  double upper = 0.0;  // ≥ the true distance: the distance of two points in the parts
};

// Distance between p and q (length unit), to within tolerance (absolute, > 0) between the bounds.
ConvexDistance convex_distance(const ConvexPart& p, const ConvexPart& q, double tolerance = 1e-6);

}  // namespace screwmesh::geom
