// Mesh writes are atomic: a write that fails (no such directory, a rename onto a directory)
// leaves neither a partial file nor a stray temporary (core::AtomicOutput itself: tests/core).
#include <fstream>

#include <gtest/gtest.h>

#include "export_fixture.h"
#include "screwmesh/core/error.h"
#include "screwmesh/export/import_mesh.h"
#include "screwmesh/export/write_mesh.h"

namespace screwmesh::test {
namespace {

namespace fs = std::filesystem;

class AtomicWrites : public ScratchDir {};

TEST_F(AtomicWrites, EveryFormatFailingOntoADirectoryLeavesNoTrace) {
  const auto parts = three_parts();
  for (const auto f : export_::all_formats()) {
    SCOPED_TRACE(std::string(export_::format_name(f)));
    const auto target = dir / std::string("scene").append(export_::extension(f));
    fs::create_directories(target / "occupied");
    EXPECT_THROW(export_::write_mesh(parts, target, f), core::OutputError);
    EXPECT_EQ(listing(), std::vector<std::string>{target.filename().string()});
    fs::remove_all(target);
  }
}

TEST_F(AtomicWrites, ObjWhoseMaterialFileCannotBePlacedWritesNeitherFile) {
  fs::create_directories(dir / "scene.mtl" / "occupied");
  EXPECT_THROW(export_::write_mesh(three_parts(), dir / "scene.obj", export_::MeshFormat::obj), core::OutputError);
  EXPECT_EQ(listing(), std::vector<std::string>{"scene.mtl"});
}

TEST_F(AtomicWrites, MissingDirectoryIsAnOutputErrorAndCreatesNothing) {
  for (const auto f : export_::all_formats()) {
    SCOPED_TRACE(std::string(export_::format_name(f)));
    EXPECT_THROW(export_::write_mesh(three_parts(), dir / "no" / std::string("x").append(export_::extension(f)), f),
                 core::OutputError);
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
