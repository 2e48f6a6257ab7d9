#pragma once
// Screw: a line with a pitch (length unit per unit of rotation), the contract's
// {"direction", "point", "pitch"}. As a unit dual vector it is (d, m + p d) (Ramahi-Tokad eq. (5)).
#include "screwmesh/geom/dual_vector.h"

namespace screwmesh::geom {

struct Screw {
  Line axis;          // unit direction, moment
  double pitch = 0.0; // length unit

  static Screw from_point_direction(const Vec3& point, const Vec3& direction, double pitch) {
    return {Line::from_point_direction(point, direction), pitch};
  }
  // k (d, m + p d).
  DualVector dual_vector(double magnitude = 1.0) const {
    return DualVector::from_axis_pitch(axis, pitch, magnitude);
  }
};

}  // namespace screwmesh::geom
