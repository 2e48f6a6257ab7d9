#pragma once
// Model: what the geometry stage of a job computes from the spec's task — the numbers of the
// report, the solids to export, and the scenes its figures can show.
#include <functional>
#include <map>
#include <string>
#include <vector>

#include "json_io.h"
#include "run_spec.h"
#include "screwmesh/core/part.h"
#include "screwmesh/geom/two_screw_cylindroid.h"
#include "screwmesh/raytrace/figure.h"

namespace screwmesh::cli {

struct Model {
  json report;                    // the exact numbers (report.json), in the input's unit
  std::vector<core::Part> parts;  // the solids, in millimetres, each checked and exported alone
  std::vector<core::Part> assembly;  // when not empty: parts checked and exported together as "assembly"
  double scale_mm = 1.0;          // millimetres per input length unit
  // Figure scenes by preset name: geometry, lines and view; the job adds size and look.
  std::map<std::string, raytrace::Figure> scenes;
  // Presets that move, by name: the scene at input angle θ (radians from the build pose); a
  // figure with "frames" renders one per step of the cycle as an image sequence.
  std::map<std::string, std::function<raytrace::Figure(double theta)>> motions;
};

// The geometry stage: task → numbers, solids and scenes. Throws InputError for a bad task.
Model build_model(const RunSpec& spec);

// The stage for the cylindroid tasks (line_displacement, screws).
Model build_cylindroid_model(const RunSpec& spec);
// The stage for the three-position tasks (positions, relative_screws).
Model build_synthesis_model(const RunSpec& spec);

// The cylindroid of c's two screws with every length and pitch multiplied by k (to millimetres).
geom::TwoScrewCylindroid scaled_cylindroid(const geom::TwoScrewCylindroid& c, double k);

// The scale (mm per input unit) that makes a model of the given extent (input units) about
// 120 mm across, unless the spec sets scale_mm. Throws InputError (scale_mm, chordal_error_mm,
// thickness_mm, clearance_mm) when the model at that scale is beyond the limits of docs/spec.md.
double model_scale(const RunSpec& spec, double extent);

}  // namespace screwmesh::cli
