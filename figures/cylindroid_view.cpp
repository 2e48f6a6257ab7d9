// cylindroid_view: from between the axes and a little above them, both axes and the surface's
// fold read at once.
#include "screwmesh/figures/cylindroid_view.h"

#include <cmath>

#include "screwmesh/core/angle_units.h"

namespace screwmesh::figures {

raytrace::View cylindroid_view(const geom::Vec3& nodal, const geom::Vec3& axis_first,
                               const geom::Vec3& axis_second, double elevation_deg) {
  const double az = 35.0 * core::kRadiansPerDegree, el = elevation_deg * core::kRadiansPerDegree;
  const geom::Vec3 across = std::cos(az) * axis_first + std::sin(az) * axis_second;
  return raytrace::View::from(std::cos(el) * across + std::sin(el) * nodal, nodal);
}

}  // namespace screwmesh::figures
