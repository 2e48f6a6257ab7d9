// The geometry stage of `screwmesh run`: dispatch on the task kind.
#include <cmath>

#include "model.h"
#include "subcommands.h"

namespace screwmesh::cli {

double model_scale(const RunSpec& spec, double extent) {
  if (spec.scale_mm > 0.0) return spec.scale_mm;
  if (!(extent > 0.0) || !std::isfinite(extent)) return 10.0;
  // a round number: 1, 2 or 5 times a power of ten
  const double raw = 120.0 / extent;
  const double p = std::pow(10.0, std::floor(std::log10(raw)));
  const double m = raw / p;
  return p * (m < 2.0 ? 1.0 : m < 5.0 ? 2.0 : 5.0);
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
