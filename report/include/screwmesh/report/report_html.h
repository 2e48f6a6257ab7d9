#pragma once
// report.html (docs/cli.md): one page for a person — the task as given, the results in tables
// with units, the proof residuals with pass/fail, every figure, every written file, and the 3D
// view. Built from the same values as report.json and manifest.json, so the page's numbers are
// theirs. It works opened from disk: its scripts are classic <script src> files beside it in
// report-assets/ (three.js bundled at set-up, the model as base64), nothing is fetched.
#include <optional>
#include <string>
#include <vector>

#include "screwmesh/spec/json_io.h"

namespace screwmesh::report {

using nlohmann::json;

// The folder of the report's assets inside DIR (write_report.h), every file of it the run's.
inline constexpr const char* kReportAssets = "report-assets";

// What the 3D view shows: the linkage moving (motion.glb, animation "cycle") or, for a task with
// no linkage, its solids standing still.
struct ReportView {
  std::string source;             // the glb it shows, relative to DIR: "motion.glb", "report-assets/view.glb"
  bool moves = false;             // an animation to play, with a slider for the input angle
  std::vector<double> theta_deg;  // the input angle of each key of the animation (degrees, from the build pose)
  std::string why_still;          // when it does not move: why (shown under the view)
};

struct ReportPage {
  json spec;      // the job spec as given (its "task", "description", …)
  json report;    // report.json's value
  json manifest;  // manifest.json's value
  std::optional<ReportView> view;  // unset: the run has no solid to show
  bool viewer_bundled = false;     // report-assets/three-viewer.js is there; else the page says why there is no 3D view
  json units;                      // the units of report's numbers (report_units); null: only the keys' own suffixes
};

// The page's HTML; its 3D view reads window.SCREWMESH_VIEW from report-assets/view.js and
// three.js from report-assets/three-viewer.js.
std::string report_html(const ReportPage& page);

}  // namespace screwmesh::report
