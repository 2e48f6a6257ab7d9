#include "model_scale.h"

#include <cmath>
#include <cstdio>
#include <string>

#include "screwmesh/core/error.h"
#include "screwmesh/core/short_number.h"

namespace screwmesh::pipeline {

namespace {

// Triangles a run's solids need grow with the model's size over the chordal error: the default
// sample (88.9 mm across) wrote 46k, 86k and 218k triangles at 0.05, 0.02 and 0.01 mm. This
// estimate lies above those, and the limit keeps it under about 2 million (docs/spec.md,
// "Limits"; bench: BM_LargestAcceptedRun measures the run at the limit).
double estimated_triangles(double size_over_error) { return 50000.0 * std::pow(size_over_error / 1778.0, 1.2); }
constexpr double kMaxSizeOverChordalError = 40000.0;

using core::short_number;

// Refuses an option (`key`, at `value` mm) above `part` of the model's size. When the user left it at
// its default and set scale_mm, the scale is what made the model too small: the refusal names it.
void require_within(const ModelOptions& o, double size_mm, const char* key, double value, double default_value,
                    double part, const char* part_name) {
  if (!(value > part * size_mm)) return;
  const std::string limit = "at most " + std::string(part_name) + " of its size, " + short_number(part * size_mm) + " mm";
  if (o.scale_mm > 0.0 && value == default_value)
    throw core::InputError("scale_mm", short_number(o.scale_mm) + " mm a unit makes the model " + short_number(size_mm) +
                                           " mm across, too small for " + key + " (" + short_number(value) +
                                           " mm by default): " + limit);
  throw core::InputError(key, short_number(value) + " mm on a model " + short_number(size_mm) + " mm across: " + limit);
}

// Refuses, before any tessellation, sizes whose meshes would be unbounded or meaningless.
void require_bounded(const ModelOptions& o, double size_mm) {
  const double ratio = size_mm / o.chordal_error_mm;
  if (!(ratio <= kMaxSizeOverChordalError)) {
    const bool by_scale = o.scale_mm > 0.0 && o.chordal_error_mm == ModelOptions{}.chordal_error_mm;
    throw core::InputError(by_scale ? "scale_mm" : "chordal_error_mm",
                           "a model " + short_number(size_mm) + " mm across at a chordal error of " +
                               short_number(o.chordal_error_mm) + " mm would need about " +
                               short_number(estimated_triangles(ratio)) +
                               " triangles; the limit is 2e+06 (chordal error at least size / 40000 = " +
                               short_number(size_mm / kMaxSizeOverChordalError) + " mm)");
  }
  require_within(o, size_mm, "thickness_mm", o.thickness_mm, ModelOptions{}.thickness_mm, 0.25, "a quarter");
  require_within(o, size_mm, "clearance_mm", o.clearance_mm, ModelOptions{}.clearance_mm, 0.1, "a tenth");
}

}  // namespace

double model_scale(const ModelOptions& options, double extent) {
  double scale = 10.0;
  if (options.scale_mm > 0.0) {
    scale = options.scale_mm;
  } else if (extent > 0.0 && std::isfinite(extent)) {
    // a round number: 1, 2 or 5 times a power of ten
    const double raw = 120.0 / extent;
    const double p = std::pow(10.0, std::floor(std::log10(raw)));
    const double m = raw / p;
    scale = p * (m < 2.0 ? 1.0 : m < 5.0 ? 2.0 : 5.0);
  }
  require_bounded(options, scale * extent);
  return scale;
}

geom::TwoScrewCylindroid scaled_cylindroid(const geom::TwoScrewCylindroid& c, double k) {
  const auto scaled = [k](const geom::Screw& s) { return geom::Screw{{s.axis.direction, k * s.axis.moment}, k * s.pitch}; };
  return geom::TwoScrewCylindroid::from_screws(scaled(c.screw_a), scaled(c.screw_b));
}

}  // namespace screwmesh::pipeline
