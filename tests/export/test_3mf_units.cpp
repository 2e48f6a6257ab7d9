// A 3MF file's numbers are in the unit its <model> element names (3MF core specification 3.4);
// assimp 5.2's reader ignores it, import_parts honours it: a part written in millimetres whose
// package is then relabelled unit="inch" reads back 25.4 times as large. glTF's unit is the
// metre (glb files are written in metres and read back in millimetres: test_glb.cpp).
#include <gtest/gtest.h>
#include <zip.h>

#include "export_fixture.h"
#include "screwmesh/export/import_mesh.h"
#include "screwmesh/export/write_mesh.h"
#include "screwmesh/core/error.h"
#include "screwmesh/geom/vec.h"
#include "screwmesh/core/part.h"

namespace screwmesh::test {
namespace {

constexpr const char* kModelPart = "3D/3dmodel.model";

// The text of one entry of a zip archive.
std::string read_zip_entry(const std::filesystem::path& path, const char* entry) {
  int code = 0;
  zip_t* z = zip_open(path.c_str(), ZIP_RDONLY, &code);
  EXPECT_NE(z, nullptr) << code;
  if (!z) return {};
  zip_stat_t st;
  std::string text;
  if (zip_stat(z, entry, 0, &st) == 0) {
    text.resize(std::size_t(st.size));
    zip_file_t* f = zip_fopen(z, entry, 0);
    EXPECT_EQ(zip_fread(f, text.data(), text.size()), zip_int64_t(text.size()));
    zip_fclose(f);
  }
  zip_discard(z);
  return text;
}

// Replaces the first `from` in the package's model part by `to`.
void edit_model(const std::filesystem::path& path, const std::string& from, const std::string& to) {
  std::string model = read_zip_entry(path, kModelPart);
  const auto at = model.find(from);
  ASSERT_NE(at, std::string::npos) << from;
  model.replace(at, from.size(), to);
  int code = 0;
  zip_t* z = zip_open(path.c_str(), 0, &code);
  ASSERT_NE(z, nullptr) << code;
  zip_source_t* s = zip_source_buffer(z, model.data(), model.size(), 0);
  ASSERT_NE(s, nullptr);
  ASSERT_GE(zip_file_add(z, kModelPart, s, ZIP_FL_OVERWRITE), 0) << zip_strerror(z);
  ASSERT_EQ(zip_close(z), 0);
}

Box scaled(const Box& b, double s) { return {b.lo * s, b.hi * s}; }

class ThreeMfUnits : public ScratchDir {};

TEST_F(ThreeMfUnits, WrittenInMillimetres) {
  const auto path = dir / "parts.3mf";
  export_::write_mesh(three_parts(), path, export_::MeshFormat::threemf);
  EXPECT_NE(read_zip_entry(path, kModelPart).find("unit=\"millimeter\""), std::string::npos);
}

TEST_F(ThreeMfUnits, EverySpecifiedUnitScalesThePartsOnImport) {
  const auto parts = three_parts();
  const std::pair<const char*, double> units[] = {{"micron", 1e-3}, {"millimeter", 1.0}, {"centimeter", 10.0},
                                                  {"inch", 25.4},   {"foot", 304.8},     {"meter", 1000.0}};
  for (const auto& [unit, mm] : units) {
    SCOPED_TRACE(unit);
    const auto path = dir / (std::string(unit) + ".3mf");
    export_::write_mesh(parts, path, export_::MeshFormat::threemf);
    edit_model(path, "unit=\"millimeter\"", std::string("unit=\"") + unit + "\"");
    const auto back = export_::import_parts(path);
    ASSERT_EQ(back.size(), parts.size());
    for (std::size_t i = 0; i < parts.size(); ++i) {
      EXPECT_EQ(back[i].name, parts[i].name);
      EXPECT_EQ(back[i].mesh.triangle_count(), parts[i].mesh.triangle_count());
      EXPECT_LT(box_distance(bounding_box(back[i].mesh), scaled(bounding_box(parts[i].mesh), mm)), 1e-6);
      EXPECT_TRUE(closed_and_oriented(back[i].mesh));
    }
  }
}

TEST_F(ThreeMfUnits, NoUnitAttributeMeansMillimetres) {
  const core::Part part{"cube", cube(3.0, Vec3(1, 2, 3)), Vec3(1, 0, 0)};
  const auto path = dir / "cube.3mf";
  export_::write_mesh(std::span(&part, 1), path, export_::MeshFormat::threemf);
  edit_model(path, "unit=\"millimeter\"", "");
  ASSERT_EQ(read_zip_entry(path, kModelPart).find("unit="), std::string::npos);
  EXPECT_LT(box_distance(bounding_box(export_::import_mesh(path)), bounding_box(part.mesh)), 1e-6);
}

TEST_F(ThreeMfUnits, UnknownUnitIsAnInputErrorNamingTheFile) {
  const core::Part part{"cube", cube(3.0, Vec3(1, 2, 3)), Vec3(1, 0, 0)};
  const auto path = dir / "cube.3mf";
  export_::write_mesh(std::span(&part, 1), path, export_::MeshFormat::threemf);
  edit_model(path, "unit=\"millimeter\"", "unit=\"furlong\"");
  try {
    export_::import_parts(path);
    ADD_FAILURE() << "an unknown unit was accepted";
  } catch (const core::InputError& e) {
    EXPECT_EQ(e.field_path, path.string());
    EXPECT_NE(std::string(e.what()).find("furlong"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace screwmesh::test
