#pragma once
// Internal: the print stage of build_model — the solids "print" and "clearance-coupon", and the
// placement of every part on the printer's bed.
#include <vector>

#include "screwmesh/pipeline/build_model.h"

namespace screwmesh::pipeline {

// Whether the print stage, not the task's stage, makes the solid.
bool is_print_solid(Solid solid);

// Adds the print solids that options.solids names, in its order, to m.parts, each already on the
// bed: "print", the links assembled at the key of m.motion and on the face that need the least
// support (print_model.cpp), and "clearance-coupon" (mesh::clearance_coupon). Throws
// core::InputError("solids", …) when "print" is asked of a task kind that makes no links, or when
// the links collide at every pose tried.
void add_print_parts(Model& m, const Task& task, const ModelOptions& options);

// Every part laid on a printable face (mesh::lay_flat), in parallel; returns each part's motion.
std::vector<geom::RigidTransform> lay_parts_flat(std::vector<core::Part>& parts);

// The parts set side by side along +X, 10 mm apart, each centred on y = 0 with its lowest point
// at z = 0, the row centred on x = 0: one plate, as the "parts" figure shows it. Returns each
// part's motion (a translation).
std::vector<geom::RigidTransform> arrange_on_bed(std::vector<core::Part>& parts);

}  // namespace screwmesh::pipeline
