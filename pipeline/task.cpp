#include "screwmesh/pipeline/task.h"

namespace screwmesh::pipeline {

const std::vector<TaskKind>& task_kinds() {
  static const std::vector<std::string_view> kSynthesis = {"cylindroid", "tetrahedron",      "tetrahedron-frame", "links",
                                                           "assembly",   "print",            "clearance-coupon",  "kit",
                                                           "mjcf"};
  static const std::vector<std::string_view> kCylindroid = {"cylindroid", "cylindroid-strings", "clearance-coupon"};
  static const std::vector<TaskKind> kinds = {
      {"positions", kSynthesis, {"cylindroid", "tetrahedron", "links", "assembly", "print", "clearance-coupon"}},
      {"relative_screws", kSynthesis, {"cylindroid", "tetrahedron", "links", "assembly", "print", "clearance-coupon"}},
      {"line_displacement", kCylindroid, {"cylindroid", "cylindroid-strings"}},
      {"screws", kCylindroid, {"cylindroid", "cylindroid-strings"}},
  };
  return kinds;
}

const std::vector<std::string_view>& solid_names() {
  static const std::vector<std::string_view> names = {"cylindroid", "cylindroid-strings", "tetrahedron",
                                                      "tetrahedron-frame", "links", "assembly", "print",
                                                      "clearance-coupon", "kit", "mjcf"};
  return names;
}

const TaskKind* find_task_kind(std::string_view name) {
  for (const TaskKind& k : task_kinds())
    if (k.name == name) return &k;
  return nullptr;
}

const TaskKind& kind_of(const Task& t) { return task_kinds()[t.index()]; }

}  // namespace screwmesh::pipeline
