#pragma once
// Task: what a job computes the geometry of, as typed values (no JSON): one of the four task
// kinds of docs/spec.md, in the input's length unit. The registry of those kinds (their spec
// names and the solids each can make) is declared here, once.
#include <array>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include "screwmesh/geom/finite_screw.h"
#include "screwmesh/geom/rigid_transform.h"
#include "screwmesh/geom/screw.h"
#include "screwmesh/pipeline/solid.h"

namespace screwmesh::pipeline {

// Three goal positions of a moving frame (moving → world): the RR dyads that reach them.
struct PositionsTask {
  std::array<geom::RigidTransform, 3> positions;
};
// The relative displacements S12, S13 (world frame) of three positions: the same synthesis.
struct RelativeScrewsTask {
  geom::FiniteScrew s12, s13;
};
// A directed line with a point on it, carried from place 1 (g1, v1) to place 2 (g2, v2): its
// finite screw cylindroid (Ramahi-Tokad). g1, g2 unit.
struct LineDisplacementTask {
  geom::Vec3 g1, v1, g2, v2;
};
// Two screws: the cylindroid they span (Perez Gracia ch. 3).
struct ScrewsTask {
  std::array<geom::Screw, 2> screws;
};

using Task = std::variant<PositionsTask, RelativeScrewsTask, LineDisplacementTask, ScrewsTask>;

// One kind of task: its name in a spec and in report.json, and the solids it can make.
struct TaskKind {
  std::string_view name;
  std::vector<Solid> solids;          // every solid this kind can make, in spec order
  std::vector<Solid> default_solids;  // made when the spec names none
};

// The task kinds, in the order of the Task variant.
const std::vector<TaskKind>& task_kinds();
// The kind named `name`, or nullptr when no kind is; its index is that of its Task alternative.
const TaskKind* find_task_kind(std::string_view name);
// The kind of t (task_kinds()[t.index()]).
const TaskKind& kind_of(const Task& t);

}  // namespace screwmesh::pipeline
