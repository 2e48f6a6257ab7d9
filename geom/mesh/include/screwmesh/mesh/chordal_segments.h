#pragma once
// chordal_segments: how finely to tessellate a circle or a sphere for a given chordal error.
#include <algorithm>
#include <cmath>

namespace screwmesh::mesh {

// The number n ≥ min_segments of sides of a regular polygon inscribed in a circle of radius r (mm)
// whose sagitta r (1 − cos(π/n)) is at most chordal_error (mm).
inline int circle_segments(double radius, double chordal_error, int min_segments = 3) {
  if (chordal_error >= radius) return min_segments;
  const double half_angle = std::acos(1.0 - chordal_error / radius);  // π/n at the bound
  return std::max(min_segments, static_cast<int>(std::ceil(M_PI / half_angle - 1e-9)));
}

// Equator segments (even) of a latitude-longitude sphere of radius r whose facets lie within
// chordal_error of the sphere: the widest facet, at the equator, is inscribed in a circle of
// angular radius ≈ √2 π / n (half its diagonal), so its sagitta is r (1 − cos(√2 π/n)).
inline int sphere_segments(double radius, double chordal_error, int min_segments = 4) {
  const int n = circle_segments(radius, chordal_error, 3);
  const int m = static_cast<int>(std::ceil(std::sqrt(2.0) * n));
  return std::max(min_segments, m + (m & 1));
}

}  // namespace screwmesh::mesh
