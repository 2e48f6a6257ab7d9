#pragma once
// bennett_link_parts: the four links of a Bennett linkage as printable parts (Perez Gracia ch. 4).
// Link i (i = 0…3; exported as link-(i+1)) joins joint axis i to joint axis i+1 (mod 4): a bar
// between its two bosses along the common normal of the axes, a boss coaxial with each axis, an
// integral pin at joint i and a hole at joint i+1 that takes link i+1's pin with a radial clearance.
// At each joint the two bosses sit side by side along the axis, separated by an axial gap.
#include <array>

#include "screwmesh/geom/line.h"
#include "screwmesh/geom/rigid_transform.h"
#include "screwmesh/core/triangle_mesh.h"

namespace screwmesh::mesh {

// Sizes in millimetres at the model scale; a value ≤ 0 means "size it from the linkage".
struct LinkPartOptions {
  double scale = 0;            // mm per input length unit; default: the longest link is 80 mm
  double clearance = 0.3;      // radial clearance between pin and hole (mm, ≥ 0)
  double boss_radius = 0;      // default min(0.1 × longest link, 0.22 × shortest link)
  double boss_width = 0;       // axial length of a boss; default 1.2 × boss radius
  double pin_radius = 0;       // default 0.45 × boss radius
  double bar_radius = 0;       // default 0.3 × boss radius
  double axial_gap = 0;        // between the two bosses of a joint; default max(2 × clearance, 0.4)
  double chordal_error = 0.05; // of every tessellated circle (mm)
};

// The dimensions actually used (mm), after defaults.
struct LinkPartDimensions {
  double scale = 0, clearance = 0, boss_radius = 0, boss_width = 0, pin_radius = 0,
         hole_radius = 0,  // inradius of the hole polygon: pin_radius + clearance
         bar_radius = 0, axial_gap = 0, chordal_error = 0;
  std::array<double, 4> link_lengths{};  // |common normal| of axes i, i+1 (mm)
};

struct BennettLinkParts {
  std::array<core::TriangleMesh, 4> links;  // world frame at the build pose, mm
  std::array<geom::Line, 4> axes;           // the joint axes of the build pose (input unit)
  LinkPartDimensions dimensions;
};

// The parts for the joint axes of one pose (world, input length unit; axis i is joint i).
// Throws core::InputError("joint_axes[i]", …) for a non-finite axis, two consecutive axes that are
// parallel or meet (a link needs skew axes), and, naming the member of options, ("clearance", …)
// for a negative clearance or one that leaves no wall around a hole, ("bar_radius", …) for a bar
// too thick for its boss and ("boss_radius", …) for bosses that overlap on the shortest link.
BennettLinkParts bennett_link_parts(const std::array<geom::Line, 4>& joint_axes,
                                    const LinkPartOptions& options = {});

// The rigid motion (mm) that carries link i from the build pose to the pose whose joint axes are
// axes (input unit): the frame of (axis i, axis i+1), SCREWFRAME, at the new pose times the inverse
// of the frame at the build pose.
geom::RigidTransform link_motion(const BennettLinkParts& parts, int link,
                                 const std::array<geom::Line, 4>& axes);

// The four links moved to the pose with the given joint axes.
std::array<core::TriangleMesh, 4> posed_links(const BennettLinkParts& parts,
                                              const std::array<geom::Line, 4>& axes);

}  // namespace screwmesh::mesh
