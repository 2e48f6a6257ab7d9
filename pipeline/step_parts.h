#pragma once
// Internal: format step — the links' exact solids beside their meshes and their placement on the
// bed (output/step_files.h writes them; refuse_inexact_solids, job.h, says which solids have them).
#include <vector>

#include "screwmesh/core/atomic_output.h"
#include "screwmesh/mesh/bennett_link_parts.h"
#include "screwmesh/mesh/clearance_coupon.h"
#include "screwmesh/pipeline/job.h"

namespace screwmesh::pipeline {

// Adds the exact solids of the links (Model::exact) for the parts link-1 … link-4 at the build
// pose, and for the assembly at the pose of assembled_axes (mm), placed as posed_links places them.
void add_exact_links(Model& m, const mesh::BennettLinkParts& links, const std::array<geom::Line, 4>& assembled_axes);

// The exact solid of a mesh whose triangles are its exact faces (the tetrahedron): a planar
// polyhedron of the same vertices.
geom::ExactSolid exact_polyhedron(const core::TriangleMesh& mesh);

// The exact solids of the clearance coupon's joints, pin-1, ring-1, pin-2 … (its file's solids).
std::vector<cad::StepSolid> exact_coupon(const std::vector<mesh::CouponJoint>& joints);

// The exact solids of the print: link-1 … link-4 of the motion, each moved as its mesh
// (moves[i]: from the build pose to the print's place).
std::vector<cad::StepSolid> exact_print(const LinkageMotion& motion, const std::array<geom::RigidTransform, 4>& moves);

// Moves the exact solids of m.parts[i] by moves[i] (the motions that laid the part's mesh on the bed).
void move_exact(Model& m, const std::vector<geom::RigidTransform>& moves);

}  // namespace screwmesh::pipeline
