// The one place where the library's argument names become the spec's JSON paths (issue 14).
#include <gtest/gtest.h>

#include <string>

#include "screwmesh/spec/json_io.h"
#include "screwmesh/spec/run_spec.h"

namespace screwmesh::spec {
namespace {

std::string spec_path(const std::string& argument, const std::string& kind) {
  return at_spec_path(core::InputError(argument, "why"), kind).field_path;
}

TEST(SpecPaths, TaskMembersGoUnderTheirKind) {
  EXPECT_EQ(spec_path("task.g1", "line_displacement"), "task.line_displacement.g1");
  EXPECT_EQ(spec_path("task.positions[2]", "positions"), "task.positions[2]");
  EXPECT_EQ(spec_path("task.s12", "relative_screws"), "task.relative_screws[0]");
  EXPECT_EQ(spec_path("task.s13", "relative_screws"), "task.relative_screws[1]");
  EXPECT_EQ(spec_path("task.screws[1]", "screws"), "task.screws[1]");
  EXPECT_EQ(spec_path("task", "positions"), "task.positions");  // the task as a whole
}

TEST(SpecPaths, OptionsAndFiguresAreTheSpecsOwnNames) {
  EXPECT_EQ(spec_path("scale_mm", "positions"), "scale_mm");
  EXPECT_EQ(spec_path("figures[3].preset", "screws"), "figures[3].preset");
  EXPECT_EQ(spec_path("tasks", "screws"), "tasks");  // not a member of "task"
}

TEST(SpecPaths, RerootedRenamesLibraryArguments) {
  const auto reroot = [](const std::string& field, const std::string& parent) {
    return rerooted(core::InputError(field, "why"), parent, "").field_path;
  };
  EXPECT_EQ(reroot("s13", ""), "relative_screws[1]");
  EXPECT_EQ(reroot("m", "positions[1]"), "positions[1]");  // from_matrix_checked: the value itself
  EXPECT_EQ(reroot("mu", "combine"), "combine.mu");
  EXPECT_EQ(reroot("", "task"), "task");
  EXPECT_EQ(rerooted(core::InputError("", "why"), "task", "positions").field_path, "task.positions");
  EXPECT_EQ(rerooted(core::InputError("s12", "why"), "", "").reason, "why");
}

}  // namespace
}  // namespace screwmesh::spec
