#pragma once
// bennett_link_parts: the four links of a Bennett linkage as printable parts (Perez Gracia ch. 4),
// tessellated inside the convex pieces of a geom::LinkLayout (link_layout.h), so that the gaps
// geom::link_clearance certifies on the pieces hold for the meshes. Link i (exported as
// link-(i+1)) is one solid: at joint i a boss with its pin and captive head turned as one
// profile, at joint i+1 a ring whose hole takes link i+1's pin with the radial clearance, and the
// bar between them, straight or cranked through two knees.
#include <array>

#include "screwmesh/core/triangle_mesh.h"
#include "screwmesh/geom/link_layout.h"
#include "screwmesh/geom/rigid_transform.h"

namespace screwmesh::mesh {

struct BennettLinkParts {
  std::array<core::TriangleMesh, 4> links;  // world frame at the build pose, mm
  geom::LinkLayout layout;                  // what they were tessellated from (axes in mm)
};

// The parts of a layout, every circle within chordal_error (mm, > 0) of its true circle.
BennettLinkParts bennett_link_parts(const geom::LinkLayout& layout, double chordal_error = 0.05);

// The parts for the joint axes (world, mm) of the build pose, with the straight-bar design and
// the sizes from geom::size_links; throws what geom::link_lengths, size_links and link_layout throw.
BennettLinkParts bennett_link_parts(const std::array<geom::Line, 4>& joint_axes_mm,
                                    const geom::LinkSizeOptions& sizes = {}, double chordal_error = 0.05);

// The rigid motion (mm) that carries link i from the build pose to the pose whose joint axes
// (mm) are axes.
geom::RigidTransform link_motion(const BennettLinkParts& parts, int link, const std::array<geom::Line, 4>& axes);

// The four links moved to the pose with the given joint axes (mm).
std::array<core::TriangleMesh, 4> posed_links(const BennettLinkParts& parts, const std::array<geom::Line, 4>& axes);

}  // namespace screwmesh::mesh
