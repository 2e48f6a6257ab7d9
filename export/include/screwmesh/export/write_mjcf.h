#pragma once
// write_mjcf: a Bennett linkage as an MJCF model for MuJoCo 2.2 (linkage.xml) with the meshes it
// names beside it (binary STL in mm, scaled to metres by the model). Link 4 is fixed to the world;
// links 1-3 are a chain of bodies on hinges joint-1 … joint-3 along the joint axes; the loop is
// closed at joint 4 by the connect equality `loop`; a position actuator `drive` turns joint-1.
// Every body frame is the world frame at the build pose, so the build pose is the model's
// reference pose (qpos0 = 0) and every coordinate in the file is a world coordinate there.
// Each link's full mesh is visual only; it collides through its convex pieces (cylinders,
// capsules, balls: MuJoCo primitives, exact), the pieces the clearance certificate measures, and
// the coaxial pieces of two neighbours at their common joint (ring round pin, boss and head),
// which the certificate does not sweep, are kept out of each other's contacts by their
// contype/conaffinity bits (docs/file_formats.md, "MJCF").
#include <array>
#include <filesystem>
#include <string>
#include <vector>

#include "screwmesh/core/atomic_output.h"
#include "screwmesh/core/part.h"
#include "screwmesh/export/write_part_files.h"
#include "screwmesh/geom/line.h"
#include "screwmesh/geom/link_layout.h"

namespace screwmesh::export_ {

// A body's mass (kg), centre of mass (mm, world frame at the build pose) and inertia tensor about
// it (kg·mm², world axes).
struct MjcfInertial {
  double mass_kg = 0.0;
  geom::Vec3 com_mm = geom::Vec3::Zero();
  geom::Mat3 inertia_kg_mm2 = geom::Mat3::Zero();
};

// One link: its solid at the build pose (mm, world frame; part.name names the mesh file), its
// convex pieces (mm, the same frame; piece.joint ≥ 0 for a piece coaxial with that joint) and its
// mass properties.
struct MjcfLink {
  core::Part part;
  std::vector<geom::LinkPiece> pieces;
  MjcfInertial inertial;
};

// The model: links 1-4 (link 4 the ground), the joint axes J1 … J4 at the build pose with a point
// of each (mm: the joint's centre, where the connect's anchor sits for joint 4), and the joints'
// and drive's physics.
struct MjcfLinkage {
  std::array<MjcfLink, 4> links;
  std::array<geom::Line, 4> axes;
  std::array<geom::Vec3, 4> joint_centre;
  double damping_nms = 0.0;     // every joint's viscous damping, N·m·s/rad
  double friction_nm = 0.0;     // every joint's dry friction (MuJoCo frictionloss), N·m
  double drive_kp_nm = 0.0;     // the position servo's gain on joint-1, N·m/rad (> 0)
  double timestep_s = 0.0005;   // the simulation's step
};

// The files written: the model and its meshes (paths as written, dir / name).
struct MjcfFiles {
  std::filesystem::path xml;
  std::vector<WrittenFile> meshes;  // link-1.stl … link-4.stl, parts named as the links
};

// The MJCF text of the model, naming the meshes link-1.stl … link-4.stl beside it. The same model
// gives the same bytes (numbers in their shortest round-trip form).
std::string mjcf_text(const MjcfLinkage& model);

// Writes dir/linkage.xml and the four meshes (dir must exist), staged into out. Throws
// core::OutputError for a mesh that cannot be written, and for a model no MJCF file can hold: a
// link without mass or a keeled piece (a link shaped for printing alone, no MuJoCo primitive).
MjcfFiles write_mjcf(const MjcfLinkage& model, const std::filesystem::path& dir, core::AtomicOutput& out);

}  // namespace screwmesh::export_
