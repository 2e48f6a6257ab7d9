// core::AtomicOutput: a write that fails (a rename onto a directory, a writer that throws
// half-way) leaves neither a partial file nor a stray temporary, and an existing file of the same
// name unchanged.
#include <fstream>
#include <iterator>
#include <stdexcept>

#include <gtest/gtest.h>

#include "scratch_dir.h"
#include "screwmesh/core/atomic_output.h"

namespace screwmesh::test {
namespace {

namespace fs = std::filesystem;

class AtomicOutputFiles : public ScratchDir {};

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

TEST_F(AtomicOutputFiles, TemporariesLiveBesideTheTargetUntilCommit) {
  const auto target = dir / "a.txt";
  {
    core::AtomicOutput out;
    const auto tmp = out.temporary_for(target);
    EXPECT_EQ(tmp.parent_path(), dir);  // same directory: rename is atomic
    EXPECT_EQ(out.temporary_for(target), tmp);
    std::ofstream(tmp) << "complete";
    EXPECT_FALSE(fs::exists(target));
    out.commit();
  }
  EXPECT_EQ(listing(), std::vector<std::string>{"a.txt"});
  EXPECT_EQ(slurp(target), "complete");
}

TEST_F(AtomicOutputFiles, WriterThatThrowsHalfWayLeavesNothingAndKeepsTheOldFile) {
  const auto target = dir / "b.txt";
  std::ofstream(target) << "old";
  try {
    core::AtomicOutput out;
    std::ofstream(out.temporary_for(target)) << "half of the ne";
    throw std::runtime_error("disk on fire");
  } catch (const std::runtime_error&) {
  }
  EXPECT_EQ(listing(), std::vector<std::string>{"b.txt"});
  EXPECT_EQ(slurp(target), "old");
}

TEST_F(AtomicOutputFiles, FailedRenameUndoesTheWholeCommit) {
  // The second target is a non-empty directory: rename onto it fails after the first succeeded.
  fs::create_directories(dir / "second" / "occupied");
  core::AtomicOutput out;
  std::ofstream(out.temporary_for(dir / "first")) << "1";
  std::ofstream(out.temporary_for(dir / "second")) << "2";
  EXPECT_THROW(out.commit(), core::OutputError);
  EXPECT_EQ(listing(), std::vector<std::string>{"second"});
  EXPECT_TRUE(fs::is_directory(dir / "second" / "occupied"));
}

}  // namespace
}  // namespace screwmesh::test
