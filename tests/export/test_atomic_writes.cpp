// Writes are atomic: a write that fails (no such directory, a rename onto a directory, a writer
// that throws half-way) leaves neither a partial file nor a stray temporary, and an existing file
// of the same name unchanged.
#include <fstream>

#include <gtest/gtest.h>

#include "export_fixture.h"
#include "screwmesh/core/atomic_output.h"
#include "screwmesh/export/export_error.h"
#include "screwmesh/export/import_mesh.h"
#include "screwmesh/export/write_mesh.h"

namespace screwmesh::test {
namespace {

namespace fs = std::filesystem;

class AtomicWrites : public ScratchDir {};

TEST_F(AtomicWrites, TemporariesLiveBesideTheTargetUntilCommit) {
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

TEST_F(AtomicWrites, WriterThatThrowsHalfWayLeavesNothingAndKeepsTheOldFile) {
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

TEST_F(AtomicWrites, FailedRenameUndoesTheWholeCommit) {
  // The second target is a non-empty directory: rename onto it fails after the first succeeded.
  fs::create_directories(dir / "second" / "occupied");
  core::AtomicOutput out;
  std::ofstream(out.temporary_for(dir / "first")) << "1";
  std::ofstream(out.temporary_for(dir / "second")) << "2";
  EXPECT_THROW(out.commit(), core::OutputError);
  EXPECT_EQ(listing(), std::vector<std::string>{"second"});
  EXPECT_TRUE(fs::is_directory(dir / "second" / "occupied"));
}

TEST_F(AtomicWrites, EveryFormatFailingOntoADirectoryLeavesNoTrace) {
  const auto parts = three_parts();
  for (const auto f : export_::all_formats()) {
    SCOPED_TRACE(std::string(export_::format_name(f)));
    const auto target = dir / ("scene" + std::string(export_::extension(f)));
    fs::create_directories(target / "occupied");
    EXPECT_THROW(export_::write_mesh(parts, target, f), export_::ExportError);
    EXPECT_EQ(listing(), std::vector<std::string>{target.filename().string()});
    fs::remove_all(target);
  }
}

TEST_F(AtomicWrites, ObjWhoseMaterialFileCannotBePlacedWritesNeitherFile) {
  fs::create_directories(dir / "scene.mtl" / "occupied");
  EXPECT_THROW(export_::write_mesh(three_parts(), dir / "scene.obj", export_::MeshFormat::obj), export_::ExportError);
  EXPECT_EQ(listing(), std::vector<std::string>{"scene.mtl"});
}

TEST_F(AtomicWrites, MissingDirectoryIsAnExportErrorAndCreatesNothing) {
  for (const auto f : export_::all_formats()) {
    SCOPED_TRACE(std::string(export_::format_name(f)));
    EXPECT_THROW(export_::write_mesh(three_parts(), dir / "no" / ("x" + std::string(export_::extension(f))), f),
                 export_::ExportError);
  }
  EXPECT_TRUE(listing().empty());
}

TEST_F(AtomicWrites, ObjReferencesItsMaterialFileByItsFinalName) {
  export_::write_mesh(three_parts(), dir / "scene.obj", export_::MeshFormat::obj);
  EXPECT_EQ(listing(), (std::vector<std::string>{"scene.mtl", "scene.obj"}));
  EXPECT_NE(slurp(dir / "scene.obj").find("mtllib scene.mtl"), std::string::npos);
}

}  // namespace
}  // namespace screwmesh::test
