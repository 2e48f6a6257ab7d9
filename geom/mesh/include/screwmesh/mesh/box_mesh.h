#pragma once
// box_mesh: a rectangular box as a closed outward triangle mesh (8 vertices, 12 triangles).
#include "screwmesh/geom/rigid_transform.h"
#include "screwmesh/core/triangle_mesh.h"

namespace screwmesh::mesh {

// The axis-aligned box [lo, hi] (mm; lo < hi componentwise).
core::TriangleMesh box_mesh(const geom::Vec3& lo, const geom::Vec3& hi);

// The box [−half_extents, half_extents] of frame coordinates, placed by frame (frame → world).
core::TriangleMesh box_mesh(const geom::RigidTransform& frame, const geom::Vec3& half_extents);

}  // namespace screwmesh::mesh
