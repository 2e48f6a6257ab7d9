#pragma once
// Internal: errors of the geometry a task gives, named as arguments of build_model.
#include <utility>

#include "screwmesh/core/error.h"

namespace screwmesh::pipeline {

// make(), with an InputError's argument put under "task" ("g1" → "task.g1"; unnamed → "task"):
// the task is build_model's argument, and its members are the arguments geom names.
template <class Make>
auto from_task(Make&& make) {
  try {
    return std::forward<Make>(make)();
  } catch (const core::InputError& e) {
    throw core::InputError(e.field_path.empty() ? "task" : "task." + e.field_path, e.reason);
  }
}

}  // namespace screwmesh::pipeline
