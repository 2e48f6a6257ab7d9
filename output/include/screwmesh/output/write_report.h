#pragma once
// write_report: DIR/report.html and its assets, DIR/report-assets/ — three-viewer.js (three.js
// bundled by scripts/setup, copied), view.js (the glb of the 3D view as base64, so that the page
// opened from disk fetches nothing) and, for a task with no motion, view.glb (its solids).
#include <filesystem>
#include <string>

#include "screwmesh/spec/json_io.h"
#include "screwmesh/report/report_html.h"
#include "screwmesh/core/atomic_output.h"
#include "screwmesh/pipeline/model.h"

namespace screwmesh::output {

using nlohmann::json;

// The three.js bundle to copy: $SCREWMESH_REPORT_BUNDLE when set, else the one scripts/setup
// makes in the source tree screwmesh was built from (.node/report/three-viewer.js). Empty when
// that file does not exist.
std::filesystem::path viewer_bundle();

// bytes in base64 (RFC 4648, with padding).
std::string base64(const std::string& bytes);

// Writes the report of the run in dir (the staging folder, holding the run's files already)
// through out. The 3D view shows dir/motion.glb when the model has a motion and the file is
// there, else the model's solids (the assembly when there is one) standing still. Without the
// bundle the report is written all the same, with no 3D view and a line saying why (README,
// "The report"). Throws core::OutputError when a file cannot be written.
void write_report(const std::filesystem::path& dir, const json& spec, const json& report, const json& manifest,
                  const pipeline::Model& model, core::AtomicOutput& out);

}  // namespace screwmesh::output
