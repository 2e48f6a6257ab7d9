#pragma once
// cylindroid_view: the view every cylindroid preset is seen from.
#include "screwmesh/geom/vec.h"
#include "screwmesh/raytrace/camera.h"

namespace screwmesh::figures {

// The classical view of a cylindroid: its nodal line upright, seen from between its principal
// axes (35° from axis_first toward axis_second) and elevation_deg above the plane they span.
// Inputs are unit directions (world); the view's distance is left to the framing.
raytrace::View cylindroid_view(const geom::Vec3& nodal, const geom::Vec3& axis_first,
                               const geom::Vec3& axis_second, double elevation_deg = 20.0);

}  // namespace screwmesh::figures
