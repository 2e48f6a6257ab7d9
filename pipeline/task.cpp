#include "screwmesh/pipeline/task.h"

namespace screwmesh::pipeline {

const std::vector<TaskKind>& task_kinds() {
  using enum Solid;
  static const std::vector<Solid> kSynthesis = {cylindroid, tetrahedron, tetrahedron_frame, links, assembly,
                                                print,      clearance_coupon, kit, mjcf};
  static const std::vector<Solid> kCylindroid = {cylindroid, cylindroid_strings, clearance_coupon};
  static const std::vector<Solid> kSynthesisDefault = {cylindroid, tetrahedron, links, assembly, print, clearance_coupon};
  static const std::vector<TaskKind> kinds = {
      {"positions", kSynthesis, kSynthesisDefault},
      {"relative_screws", kSynthesis, kSynthesisDefault},
      {"line_displacement", kCylindroid, {cylindroid, cylindroid_strings}},
      {"screws", kCylindroid, {cylindroid, cylindroid_strings}},
  };
  return kinds;
}

const TaskKind* find_task_kind(std::string_view name) {
  for (const TaskKind& k : task_kinds())
    if (k.name == name) return &k;
  return nullptr;
}

const TaskKind& kind_of(const Task& t) { return task_kinds()[t.index()]; }

}  // namespace screwmesh::pipeline
