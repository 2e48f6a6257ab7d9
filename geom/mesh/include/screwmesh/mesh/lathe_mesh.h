#pragma once
// lathe_mesh: a solid of revolution from a profile in the (r, z) half-plane, as a closed outward mesh.
#include <array>
#include <vector>

#include "screwmesh/core/triangle_mesh.h"
#include "screwmesh/geom/vec.h"

namespace screwmesh::mesh {

// The profile (r, z) (mm; r ≥ 0) turned about the axis through origin along the unit direction
// axis (z along it), with `segments` (≥ 3) rings of vertices at angles phase + 2π k / segments from
// any_perpendicular(axis). The profile runs counter-clockwise in the (r, z) plane (material on its
// left). Either it starts and ends on the axis (r = 0 exactly at both ends and nowhere else: a
// solid of genus 0, the end points become poles) or it lies off the axis (r > 0 everywhere) and
// is closed by joining its last point to its first (a ring, genus 1). Profile points must be
// distinct and the profile simple; the result is then a valid solid. Throws core::InputError
// naming the argument: "axis" (not a unit vector), "segments" (< 3), "profile" (fewer than 3
// points, or on the axis at one end only), "profile[k]" (r ≤ 0 at a point that is not a pole).
core::TriangleMesh lathe_mesh(const geom::Vec3& origin, const geom::Vec3& axis,
                              const std::vector<std::array<double, 2>>& profile, int segments,
                              double phase = 0.0);

}  // namespace screwmesh::mesh
