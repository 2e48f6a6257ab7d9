#pragma once
// rod_mesh: a capped circular cylinder (a rod, a pin, a boss) as a closed outward triangle mesh.
#include "screwmesh/core/triangle_mesh.h"
#include "screwmesh/geom/vec.h"

namespace screwmesh::mesh {

// The rod from a to b (mm, a ≠ b) of the given radius (mm, > 0): a regular prism with `segments`
// (≥ 3) sides inscribed in the cylinder, with a ring of vertices at least every side width
// (2π r / segments) along it so that no face is much longer than wide, closed by two fans. phase (radians) turns the ring about
// the axis, from the reference direction any_perpendicular(b − a).
// Volume: (segments/2) r² sin(2π/segments) |b − a|. Throws core::InputError naming the argument:
// "b" (not finite, or equal to a), "radius" (not a finite length > 0), "segments" (< 3).
core::TriangleMesh rod_mesh(const geom::Vec3& a, const geom::Vec3& b, double radius, int segments,
                            double phase = 0.0);

}  // namespace screwmesh::mesh
