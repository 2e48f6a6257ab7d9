#pragma once
// Model: what the geometry stage of a job computes from its task — the numbers of the report,
// the solids to export, and the scenes its figures can show — as typed values.
#include <array>
#include <cstddef>
#include <functional>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "screwmesh/cad/step_writer.h"
#include "screwmesh/core/part.h"
#include "screwmesh/export/write_mjcf.h"
#include "screwmesh/geom/finite_screw_cylindroid.h"
#include "screwmesh/geom/rigid_transform.h"
#include "screwmesh/geom/rr_synthesis.h"
#include "screwmesh/geom/two_screw_cylindroid.h"
#include "screwmesh/mesh/print_analysis.h"
#include "screwmesh/raytrace/figure.h"

namespace screwmesh::pipeline {

// The assembly's motion as the certified clearance sweep found it (geom::link_clearance): input
// angles θ from the build pose (position 1), in degrees.
struct AssemblyReport {
  bool full_turn = false;                                   // free over the whole cycle
  std::vector<std::array<double, 2>> collision_free_ranges_deg;
  double input_angle_deg = 0.0;                             // the pose of the assembly's files
  double min_clearance_mm = 0.0;         // least certified gap between two links over the ranges
  double min_clearance_at_deg = 0.0;     // where it occurs
  std::array<int, 2> min_clearance_links{};  // between which links (1…4)
  double joint_clearance_mm = 0.0;       // radial gap of pin and hole at every joint
  double axial_clearance_mm = 0.0;       // axial gap between the links at every joint
  std::size_t distance_queries = 0;      // the certificate's work: GJK distance queries
  std::size_t designs_tried = 0;         // the design search's work
  std::string design;                    // the chosen design, in words
  std::string why_not_full_turn;         // empty on a full turn
};

// What the printability analysis (mesh::analyze_print, FDM physics) found of the print-in-place
// layout (report.json "print"), and why no print was written when it refused it.
struct PrintReport {
  mesh::PrintAnalysis analysis;  // parts in the links' order
  std::string refusal;           // empty when the print is written
};

// The bolted kit (report.json "kit"): its hardware and bill of materials, its certificate, and
// the printability analysis of each link printed alone.
struct KitBillLine {
  std::string item, size;
  double length_mm = 0.0;  // a screw's length; a washer's or nut's thickness
  int count = 0;
};
struct KitReport {
  std::string screw;                    // "M3"
  std::vector<KitBillLine> bill_of_materials;
  double hole_diameter_mm = 0.0;        // the plain holes
  double washer_gap_mm = 0.0;           // the axial gap at every joint: one washer
  bool full_turn = false;
  std::vector<std::array<double, 2>> collision_free_ranges_deg;
  double min_clearance_mm = 0.0;        // least certified gap between two links, hardware included
  std::size_t designs_tried = 0;        // 0: the print-in-place design served
  std::vector<mesh::PrintAnalysis> parts;  // per link, printed alone
  std::string refusal;                  // why no kit is written (empty when it is)
  std::string support_needed;           // written with kit_allow_support: the links that need support
};

// The exact numbers of a job, in the input's length unit (report.json).
struct Report {
  std::string task_kind;
  std::string description;
  double scale_mm = 1.0;  // millimetres per input length unit
  std::optional<geom::FiniteScrewCylindroid> line_displacement;  // task line_displacement
  std::optional<geom::TwoScrewCylindroid> screws;                // task screws
  std::optional<geom::RRSynthesis> synthesis;                    // tasks positions, relative_screws
  std::optional<AssemblyReport> assembly;                        // when the assembly is made
  std::optional<PrintReport> print;                              // when the print is asked for
  std::optional<KitReport> kit;                                  // when the kit is asked for
};

// The linkage's motion, for motion.glb: the four links at the build pose (mm, world frame) and,
// per key, the rigid motion (mm) that carries each link from the build pose to the key's pose.
// The keys run one a degree over a full turn, or over the widest collision-free range.
struct LinkageMotion {
  std::array<core::Part, 4> links;
  std::array<geom::ExactSolid, 4> exact;                   // the links' exact solids (geom::link_solid), same frame
  std::vector<double> theta_deg;                           // input angle of each key, from the build pose
  std::vector<std::array<geom::RigidTransform, 4>> poses;  // per key, link i's motion
  bool full_turn = false;                                  // the keys close a full turn
};

struct Model {
  Report report;
  std::optional<LinkageMotion> motion;  // synthesis tasks whose links are made
  std::optional<export_::MjcfLinkage> mjcf;  // solid mjcf: the linkage for MuJoCo (mujoco/linkage.xml)
  std::vector<core::Part> parts;     // the solids, in millimetres, each checked and exported alone
  std::vector<core::Part> assembly;  // when not empty: parts checked and exported together as "assembly"
  std::vector<core::Part> placed;    // parts already turned to print (the kit): the print stage sets them on the bed
  // The exact solids (format step) of the parts and the assembly that have them, by part name:
  // one named solid each, placed as the part's mesh is (links: link-1 …; assembly: its four links).
  std::map<std::string, std::vector<cad::StepSolid>> exact;
  // Figure scenes by preset name: geometry, lines and view; the job adds size and look.
  std::map<std::string, raytrace::Figure> scenes;
  // Presets that move, by name: the scene at input angle θ (radians from the build pose); a
  // figure with "frames" renders one per step of the cycle as an image sequence.
  std::map<std::string, std::function<raytrace::Figure(double theta)>> motions;
};

}  // namespace screwmesh::pipeline
