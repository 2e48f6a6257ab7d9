#pragma once
// sphere_mesh: a latitude-longitude sphere as a closed outward triangle mesh.
#include "screwmesh/geom/triangle_mesh.h"

namespace screwmesh::mesh {

// The sphere about center (mm) of the given radius (mm, > 0), vertices on the sphere: `segments`
// (even, ≥ 4) meridians and segments/2 latitude bands, the poles on the z axis (a lathe_mesh).
// sphere_segments(radius, chordal_error) gives segments for a chordal error.
geom::TriangleMesh sphere_mesh(const geom::Vec3& center, double radius, int segments);

}  // namespace screwmesh::mesh
