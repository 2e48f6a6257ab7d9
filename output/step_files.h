#pragma once
// Internal: format step — the STEP files of a model's exact solids (cad::write_step).
#include <filesystem>
#include <vector>

#include "screwmesh/core/atomic_output.h"
#include "screwmesh/output/write_job_files.h"

namespace screwmesh::output {

// DIR/NAME.step for every part and the assembly: one named solid per part, as placed in the mesh
// files. Staged in `out`. Throws core::Error (internal).
std::vector<MeshOutput> step_stage(const pipeline::Model& model, const std::filesystem::path& root, core::AtomicOutput& out);

}  // namespace screwmesh::output
