#include "screwmesh/pipeline/build_model.h"

#include <algorithm>
#include <type_traits>

#include "model_stages.h"
#include "print_model.h"
#include "step_parts.h"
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
  // The task's stage makes the task's solids; the print stage makes the print solids after it,
  // from the links' motion (so the links are made whenever the print is asked for).
  ModelOptions stage = options;
  std::erase_if(stage.solids, is_print_solid);
  stage.links_shown = options.links_shown || has_solid(options.solids, Solid::print);
  Model m = std::visit(
      [&](const auto& t) {
        using T = std::decay_t<decltype(t)>;
        if constexpr (std::is_same_v<T, LineDisplacementTask>) return line_displacement_model(t, stage);
        else if constexpr (std::is_same_v<T, ScrewsTask>) return screws_model(t, stage);
        else return synthesis_model(synthesis_of(t), stage);
      },
      task);
  // Every part of the task on a printable face; the print solids come placed; then all of them
  // side by side on the bed. The assembly stays in the world frame.
  // The exact solids (format step) move with their parts' meshes.
  move_exact(m, lay_parts_flat(m.parts));
  add_print_parts(m, task, options);
  for (auto& p : m.placed) m.parts.push_back(std::move(p));
  m.placed.clear();
  move_exact(m, arrange_on_bed(m.parts));
  m.report.task_kind = std::string(kind_of(task).name);
  m.report.description = options.description;
  return m;
}

}  // namespace screwmesh::pipeline
