#include "model_scale.h"

#include <cmath>
#include <cstdio>
#include <string>

#include "screwmesh/core/input_error.h"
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
  if (o.thickness_mm > 0.25 * size_mm)
    throw core::InputError("thickness_mm", short_number(o.thickness_mm) + " mm on a model " + short_number(size_mm) +
                                               " mm across: at most a quarter of its size, " +
                                               short_number(0.25 * size_mm) + " mm");
  if (o.clearance_mm > 0.1 * size_mm)
    throw core::InputError("clearance_mm", short_number(o.clearance_mm) + " mm on a model " + short_number(size_mm) +
                                               " mm across: at most a tenth of its size, " +
                                               short_number(0.1 * size_mm) + " mm");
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
