// The geometry stage of `screwmesh run`: from the spec's task to the report and the solids.
#include "model.h"
#include "subcommands.h"

namespace screwmesh::cli {

namespace {

// The relative screws S12, S13 of a three-position task (world frame, D_1i = P_i P_1⁻¹).
json relative_screws_report(const RunSpec& spec) {
  std::vector<geom::FiniteScrew> screws;
  if (spec.task_kind == "positions") {
    if (!spec.task.is_array() || spec.task.size() != 3)
      throw geom::InputError("task.positions", "expected three transforms");
    const auto p1 = read_transform(spec.task[0], "task.positions[0]");
    for (std::size_t i = 1; i < 3; ++i)
      screws.push_back(geom::FiniteScrew::from_transform(
          read_transform(spec.task[i], index_path("task.positions", i)) * p1.inverse()));
  } else {
    if (!spec.task.is_array() || spec.task.size() != 2)
      throw geom::InputError("task.relative_screws", "expected two displacements");
    for (std::size_t i = 0; i < 2; ++i)
      screws.push_back(read_displacement(spec.task[i], index_path("task.relative_screws", i)));
  }
  return {{"S12", displacement_json(screws[0])}, {"S13", displacement_json(screws[1])}};
}

}  // namespace

Model build_model(const RunSpec& spec) {
  Model m;
  m.report["task_kind"] = spec.task_kind;
  if (!spec.description.empty()) m.report["description"] = spec.description;
  if (spec.task_kind == "positions" || spec.task_kind == "relative_screws") {
    m.report["relative_screws"] = relative_screws_report(spec);
  } else {
    throw geom::InputError("task." + spec.task_kind, "this task kind is not supported yet");
  }
  return m;
}

}  // namespace screwmesh::cli
