// core/error.h: every kind of failure maps to the exit code docs/cli.md gives it, a type of the
// vocabulary carries its kind, and the one error line is never empty nor two lines.
#include <filesystem>
#include <new>
#include <stdexcept>
#include <vector>

#include <gtest/gtest.h>

#include "screwmesh/core/error.h"

namespace screwmesh::test {
namespace {

using core::ErrorKind;

// docs/cli.md: 2 bad input, 3 an invalid mesh or interpenetrating links, 1 anything else.
TEST(ExitCode, OfEachKindIsTheContracts) {
  EXPECT_EQ(core::exit_code(ErrorKind::bad_input), 2);
  EXPECT_EQ(core::exit_code(ErrorKind::invalid_mesh), 3);
  EXPECT_EQ(core::exit_code(ErrorKind::output), 1);
  EXPECT_EQ(core::exit_code(ErrorKind::internal), 1);
}

TEST(ExitCode, OfEachTypeIsItsKinds) {
  const core::InputError input("positions[1]", "rotation part is not orthonormal");
  EXPECT_EQ(input.kind, ErrorKind::bad_input);
  EXPECT_EQ(core::exit_code(input), 2);
  EXPECT_STREQ(input.what(), "positions[1]: rotation part is not orthonormal");
  EXPECT_EQ(core::exit_code(core::InvalidMeshError("link-1: not closed")), 3);
  EXPECT_EQ(core::exit_code(core::OutputError("out/a.stl: No space left on device")), 1);
  EXPECT_EQ(core::exit_code(core::Error(ErrorKind::internal, "mesh_union: corefinement failed")), 1);
  EXPECT_EQ(core::exit_code(core::Error(ErrorKind::bad_input, "x: why")), 2);
}

// Seen through a reference to its base, as the command line's one catch sees it.
TEST(ExitCode, SurvivesACatchByBase) {
  try {
    throw core::InvalidMeshError("assembly_angle_deg: at 10 deg link-1 and link-2 interpenetrate");
  } catch (const std::exception& e) {
    EXPECT_EQ(core::exit_code(e), 3);
  }
}

// Exceptions from outside the vocabulary are internal failures: exit 1, never 0, 2 or 3.
TEST(ExitCode, OfAnyOtherExceptionIsOne) {
  EXPECT_EQ(core::exit_code(std::runtime_error("x")), 1);
  EXPECT_EQ(core::exit_code(std::bad_alloc()), 1);
  EXPECT_EQ(core::exit_code(std::filesystem::filesystem_error("x", std::error_code())), 1);
  try {
    (void)std::vector<int>().at(1);
  } catch (const std::exception& e) {
    EXPECT_EQ(core::exit_code(e), 1);
  }
}

TEST(OneLine, IsNeverEmptyAndNeverTwoLines) {
  EXPECT_EQ(core::one_line("", 2), "bad input (no reason given)");
  EXPECT_EQ(core::one_line("", 1), "failed (no reason given)");
  EXPECT_EQ(core::one_line("", 3), "failed (no reason given)");
  EXPECT_EQ(core::one_line("first\nsecond\r\n", 1), "first second  ");
  EXPECT_EQ(core::one_line("x: why", 2), "x: why");
}

}  // namespace
}  // namespace screwmesh::test
