#pragma once
// bed_placement: a solid laid on a printer's bed (the plane z = 0, +Z up) on one of its faces.
#include <vector>

#include "screwmesh/core/triangle_mesh.h"
#include "screwmesh/geom/rigid_transform.h"
#include "screwmesh/geom/vec.h"

namespace screwmesh::mesh {

// One plane of a solid's convex hull: the unit outward normal n and offset d of the plane
// n·x = d (every vertex has n·x ≤ d), and the area (mm²) of the hull's triangles in it. Turned
// so that n points down, the solid rests on this plane.
struct HullPlane {
  geom::Vec3 normal = geom::Vec3::UnitZ();
  double offset = 0.0;
  double hull_area = 0.0;
};

// The planes of the convex hull of mesh's vertices (convex_hull), coplanar hull triangles merged
// (normals within 1e-7 rad, offsets within 1e-7 of the solid's size), largest hull area first;
// empty for a flat or empty mesh. Each plane and its area are computed from the face's corners
// alone: CGAL triangulates and orders the hull differently from call to call, and the same mesh
// must give the same bits.
std::vector<HullPlane> hull_planes(const core::TriangleMesh& mesh);

// The area (mm²) of mesh's triangles that lie in the plane (every corner within 1e-6 of the
// solid's size of it) and face along its normal: where the solid touches the bed resting on it.
double contact_area(const core::TriangleMesh& mesh, const HullPlane& plane);

// contact_area of every plane at once (same order), each triangle tried only against the planes
// whose normals are within 1e-4 of its own: O(triangles × log planes), not planes × triangles.
std::vector<double> contact_areas(const core::TriangleMesh& mesh, const std::vector<HullPlane>& planes);

// The rigid motion that turns the unit vector `down` to −Z (the shortest rotation), then puts the
// lowest point at z = 0 and the centre of the bounding box over x = y = 0.
geom::RigidTransform onto_bed(const core::TriangleMesh& mesh, const geom::Vec3& down);

// The rigid motion that lays mesh on the bed on a printable face: its largest planar face (its
// triangles grouped by plane, by total area) that the whole solid lies behind, so that the first
// layer is that face, never a vertex or an edge; this is the hull plane of largest contact_area.
// On a solid with no such face among its 4096 largest (no planar hull face: a sphere is
// tessellated, so it has one), the hull plane of largest area. Identity for an empty mesh. Cost:
// sorting the triangles, and O(vertices) per face tried.
geom::RigidTransform lay_flat(const core::TriangleMesh& mesh);

}  // namespace screwmesh::mesh
