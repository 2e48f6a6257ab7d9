#pragma once
// sphere_mesh: a latitude-longitude sphere as a closed outward triangle mesh.
#include "screwmesh/core/triangle_mesh.h"
#include "screwmesh/geom/vec.h"

namespace screwmesh::mesh {

// The sphere about center (mm) of the given radius (mm, > 0), vertices on the sphere: `segments`
// (even, ≥ 4) meridians and segments/2 latitude bands, the poles on the unit `pole` axis and the
// first meridian at `phase` (rad) from any_perpendicular(pole) (a lathe_mesh). Booleans want
// their operands in general position: a caller fusing the sphere with other lathes turns its
// poles and meridians away from theirs. sphere_segments(radius, chordal_error) gives segments.
// Throws core::InputError naming the argument: "radius" (not a finite length > 0), "segments"
// (odd or < 4), "pole" (not a unit vector).
core::TriangleMesh sphere_mesh(const geom::Vec3& center, double radius, int segments,
                               const geom::Vec3& pole = geom::Vec3::UnitZ(), double phase = 0.0);

}  // namespace screwmesh::mesh
