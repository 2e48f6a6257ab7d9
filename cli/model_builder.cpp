// The geometry stage of `screwmesh run`: dispatch on the task kind.
#include <cmath>
#include <cstdio>
#include <string>

#include "model.h"
#include "screwmesh/core/input_error.h"
#include "subcommands.h"

namespace screwmesh::cli {

namespace {

// Triangles a run's solids need grow with the model's size over the chordal error: the default
// sample (88.9 mm across) wrote 46k, 86k and 218k triangles at 0.05, 0.02 and 0.01 mm. This
// estimate lies above those, and the limit keeps it under about 2 million (docs/spec.md,
// "Limits"; bench: BM_LargestAcceptedRun measures the run at the limit).
double estimated_triangles(double size_over_error) { return 50000.0 * std::pow(size_over_error / 1778.0, 1.2); }
constexpr double kMaxSizeOverChordalError = 40000.0;

std::string sci(double x) {
  char text[32];
  std::snprintf(text, sizeof text, "%.3g", x);
  return text;
}

// Refuses, before any tessellation, sizes whose meshes would be unbounded or meaningless.
void require_bounded(const RunSpec& spec, double size_mm) {
  const double ratio = size_mm / spec.chordal_error_mm;
  if (!(ratio <= kMaxSizeOverChordalError)) {
    const bool by_scale = spec.scale_mm > 0.0 && spec.chordal_error_mm == RunSpec{}.chordal_error_mm;
    throw core::InputError(by_scale ? "scale_mm" : "chordal_error_mm",
                           "a model " + sci(size_mm) + " mm across at a chordal error of " + sci(spec.chordal_error_mm) +
                               " mm would need about " + sci(estimated_triangles(ratio)) +
                               " triangles; the limit is 2e+06 (chordal error at least size / 40000 = " +
                               sci(size_mm / kMaxSizeOverChordalError) + " mm)");
  }
  if (spec.thickness_mm > 0.25 * size_mm)
    throw core::InputError("thickness_mm", sci(spec.thickness_mm) + " mm on a model " + sci(size_mm) +
                                               " mm across: at most a quarter of its size, " + sci(0.25 * size_mm) + " mm");
  if (spec.clearance_mm > 0.1 * size_mm)
    throw core::InputError("clearance_mm", sci(spec.clearance_mm) + " mm on a model " + sci(size_mm) +
                                               " mm across: at most a tenth of its size, " + sci(0.1 * size_mm) + " mm");
}

}  // namespace

double model_scale(const RunSpec& spec, double extent) {
  double scale = 10.0;
  if (spec.scale_mm > 0.0) {
    scale = spec.scale_mm;
  } else if (extent > 0.0 && std::isfinite(extent)) {
    // a round number: 1, 2 or 5 times a power of ten
    const double raw = 120.0 / extent;
    const double p = std::pow(10.0, std::floor(std::log10(raw)));
    const double m = raw / p;
    scale = p * (m < 2.0 ? 1.0 : m < 5.0 ? 2.0 : 5.0);
  }
  require_bounded(spec, scale * extent);
  return scale;
}

Model build_model(const RunSpec& spec) {
  Model m = spec.task_kind == "line_displacement" || spec.task_kind == "screws"
                ? build_cylindroid_model(spec)
                : build_synthesis_model(spec);
  m.report["task_kind"] = spec.task_kind;
  m.report["scale_mm"] = m.scale_mm;
  if (!spec.description.empty()) m.report["description"] = spec.description;
  return m;
}

}  // namespace screwmesh::cli
