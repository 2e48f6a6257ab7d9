#pragma once
// build_model: the geometry stage of a job — task and options in, numbers, solids and scenes out.
#include <cmath>
#include <string>
#include <vector>

#include "screwmesh/pipeline/model.h"
#include "screwmesh/pipeline/task.h"

namespace screwmesh::pipeline {

// How the solids are sized and tessellated (docs/spec.md); the names are the spec's.
struct ModelOptions {
  std::string description;
  std::vector<Solid> solids;        // each one the task kind can make (TaskKind::solids)
  double scale_mm = 0.0;            // millimetres per input length unit; 0: sized from the geometry
  double thickness_mm = 1.2;        // wall of the printable cylindroid solid
  double clearance_mm = 0.3;        // radial joint clearance of the link parts, and the least gap
                                    // between two links all through the motion
  double axial_clearance_mm = 0.3;  // axial gap between the two links at a joint, and pin head
  double chordal_error_mm = 0.05;   // tessellation tolerance
  std::string kit_screw = "M3";     // the kit's metric screws (geom::kit_hardware)
  bool kit_allow_support = false;   // write a kit whose links need support, saying which (else refuse it)
  double mjcf_density_g_cm3 = 1.24;  // solid mjcf: the links' material (PLA), g/cm³
  double mjcf_damping_nms = 2e-5;    // solid mjcf: every joint's viscous damping, N·m·s/rad
  double mjcf_friction_nm = 0.0;     // solid mjcf: every joint's dry friction, N·m
  double assembly_angle_deg = NAN;  // input angle θ of the assembly pose; NaN: the middle of the
                                    // widest collision-free range
  bool links_shown = false;         // a figure draws the links: make them even when no solid asks
};

// The model of task. Throws core::InputError naming the argument: "task" (or "task.g1",
// "task.positions[2]", "task.s13": a member of the task) for a task that has no such geometry,
// an option's name ("scale_mm", "solids", …) for options beyond docs/spec.md's limits.
Model build_model(const Task& task, const ModelOptions& options);

}  // namespace screwmesh::pipeline
