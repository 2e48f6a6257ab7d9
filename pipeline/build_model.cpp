#include "screwmesh/pipeline/build_model.h"

#include <type_traits>

#include "model_stages.h"
#include "task_errors.h"

namespace screwmesh::pipeline {

namespace {

// The synthesis of a three-position task (Perez Gracia ch. 5).
geom::RRSynthesis synthesis_of(const PositionsTask& t) {
  return from_task([&] { return geom::synthesize_rr(t.positions); });
}
geom::RRSynthesis synthesis_of(const RelativeScrewsTask& t) {
  return from_task([&] { return geom::synthesize_rr(t.s12, t.s13); });
}

}  // namespace

Model build_model(const Task& task, const ModelOptions& options) {
  Model m = std::visit(
      [&](const auto& t) {
        using T = std::decay_t<decltype(t)>;
        if constexpr (std::is_same_v<T, LineDisplacementTask>) return line_displacement_model(t, options);
        else if constexpr (std::is_same_v<T, ScrewsTask>) return screws_model(t, options);
        else return synthesis_model(synthesis_of(t), options);
      },
      task);
  m.report.task_kind = std::string(kind_of(task).name);
  m.report.description = options.description;
  return m;
}

}  // namespace screwmesh::pipeline
