// The formats offered: each name parses back to its format; assimp's formats that do not
// re-import (binary fbx, assimp's stp; docs/dependencies.md) are not offered; step is ours (cad/); glTF alone is in metres.
#include <gtest/gtest.h>

#include "screwmesh/export/mesh_format.h"

namespace screwmesh::test {
namespace {

TEST(MeshFormat, NamesParseBackAndFormatsThatDoNotReimportAreNotOffered) {
  for (const auto f : export_::all_formats()) EXPECT_EQ(export_::parse_format(export_::format_name(f)), f);
  EXPECT_EQ(export_::all_formats().size(), 6u);
  for (const char* name : {"fbx", "stp", "stlb", "glb2", "STL", "STEP", ""})
    EXPECT_EQ(export_::parse_format(name), std::nullopt) << name;
}

// STEP is no mesh format: a spec may name it (cad::write_step writes it), write_mesh's suites do not take it.
TEST(MeshFormat, StepIsASpecFormatButNoMeshFormat) {
  EXPECT_EQ(export_::parse_format("step"), export_::MeshFormat::step);
  EXPECT_EQ(export_::spec_formats().size(), 7u);
  EXPECT_EQ(export_::spec_formats().back(), export_::MeshFormat::step);
  for (const auto f : export_::all_formats()) EXPECT_NE(f, export_::MeshFormat::step);
  EXPECT_EQ(export_::extension(export_::MeshFormat::step), ".step");
}

TEST(MeshFormat, OnlyGltfIsInMetresAndItsFilesAreJudgedSoByExtension) {
  for (const auto f : export_::all_formats())
    EXPECT_EQ(export_::file_units_per_millimetre(f), f == export_::MeshFormat::glb ? 1e-3 : 1.0) << export_::format_name(f);
  EXPECT_EQ(export_::file_units_per_millimetre(std::filesystem::path("a/b.GLB")), 1e-3);
  EXPECT_EQ(export_::file_units_per_millimetre(std::filesystem::path("b.gltf")), 1e-3);
  for (const char* p : {"b.stl", "b.obj", "b.ply", "b.3mf", "glb"})
    EXPECT_EQ(export_::file_units_per_millimetre(std::filesystem::path(p)), 1.0) << p;
}

}  // namespace
}  // namespace screwmesh::test
