// Every format written re-imports (through screwmesh's readers) with the same parts, triangle counts, bounding
// boxes (to 1e-6 of the part's size) and colours, and each closed solid reads back closed.
#include <fstream>
#include <map>

#include <gtest/gtest.h>

#include "export_fixture.h"
#include "screwmesh/export/import_mesh.h"
#include "screwmesh/export/write_mesh.h"
#include "screwmesh/core/error.h"
#include "screwmesh/geom/vec.h"
#include "screwmesh/core/part.h"

namespace screwmesh::test {
namespace {

using export_::MeshFormat;

class RoundTrip : public ScratchDir, public ::testing::WithParamInterface<MeshFormat> {
 protected:
  std::filesystem::path file(const std::string& stem) const {
    return dir / (stem + std::string(export_::extension(GetParam())));
  }
};

TEST_P(RoundTrip, AssemblyKeepsPartsCountsBoxesAndClosedness) {
  const auto parts = three_parts();
  const auto path = file("assembly");
  export_::write_mesh(parts, path, GetParam());
  const auto back = export_::import_parts(path);

  if (!export_::keeps_parts(GetParam())) {
    // STL and PLY hold one nameless mesh: the union of the parts, named after the file.
    ASSERT_EQ(back.size(), 1u);
    EXPECT_EQ(back[0].name, "assembly");
    TriangleMesh all;
    for (const auto& p : parts) all = appended(all, p.mesh);
    EXPECT_EQ(back[0].mesh.triangle_count(), all.triangle_count());
    EXPECT_EQ(back[0].mesh.vertices.size(), all.vertices.size());  // welded: no corner left apart
    EXPECT_LT(box_distance(bounding_box(back[0].mesh), bounding_box(all)), 1e-6);
    EXPECT_TRUE(closed_and_oriented(back[0].mesh));
    EXPECT_NEAR(signed_volume(back[0].mesh), signed_volume(all), 1e-5 * signed_volume(all));
    return;
  }

  ASSERT_EQ(back.size(), parts.size());
  std::map<std::string, const core::Part*> by_name;
  for (const auto& p : back) by_name[p.name] = &p;
  for (const auto& p : parts) {
    SCOPED_TRACE(p.name);
    ASSERT_TRUE(by_name.contains(p.name));
    const core::Part& q = *by_name[p.name];
    EXPECT_EQ(q.mesh.triangle_count(), p.mesh.triangle_count());
    EXPECT_EQ(q.mesh.vertices.size(), p.mesh.vertices.size());
    EXPECT_LT(box_distance(bounding_box(q.mesh), bounding_box(p.mesh)), 1e-6);
    EXPECT_TRUE(closed_and_oriented(q.mesh));
    EXPECT_NEAR(signed_volume(q.mesh), signed_volume(p.mesh), 1e-5 * signed_volume(p.mesh));
    EXPECT_LT((q.color - p.color).cwiseAbs().maxCoeff(), 0.5 / 255.0 + 1e-6);
  }
}

TEST_P(RoundTrip, EachPartAloneReadsBackAsItself) {
  for (const auto& p : three_parts()) {
    SCOPED_TRACE(p.name);
    const auto path = file(p.name);
    export_::write_mesh(std::span(&p, 1), path, GetParam());
    const auto back = export_::import_parts(path);
    ASSERT_EQ(back.size(), 1u);
    EXPECT_EQ(back[0].name, p.name);
    EXPECT_EQ(back[0].mesh.triangle_count(), p.mesh.triangle_count());
    EXPECT_LT(box_distance(bounding_box(back[0].mesh), bounding_box(p.mesh)), 1e-6);
    EXPECT_TRUE(closed_and_oriented(back[0].mesh));
    const auto merged = export_::import_mesh(path);
    EXPECT_EQ(merged.triangle_count(), p.mesh.triangle_count());
  }
}

// One triangle a face and every edge a crease: no corner is shared, which assimp's exporter
// handles apart from the shared case (the OBJ writer once failed on it without a message).
TEST_P(RoundTrip, SolidWithoutSharedCornersWrites) {
  TriangleMesh tet;
  tet.vertices = {Vec3(0, 0, 0), Vec3(10, 0, 0), Vec3(0, 10, 0), Vec3(0, 0, 10)};
  tet.triangles = {{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}};
  const core::Part part{"tetrahedron", tet, Vec3(0.5, 0.7, 0.4)};
  const auto path = file("tetrahedron");
  export_::write_mesh(std::span(&part, 1), path, GetParam());
  const auto back = export_::import_mesh(path);
  EXPECT_EQ(back.triangle_count(), 4u);
  EXPECT_TRUE(closed_and_oriented(back));
  EXPECT_NEAR(signed_volume(back), 1000.0 / 6.0, 1e-3);
}

INSTANTIATE_TEST_SUITE_P(Formats, RoundTrip, ::testing::ValuesIn(export_::all_formats()),
                         [](const auto& info) {
                           std::string n(export_::format_name(info.param));
                           std::replace(n.begin(), n.end(), '-', '_');
                           return n == "3mf" ? std::string("threemf") : n;
                         });

TEST(Import, MissingOrUnreadableFileIsAnInputErrorNamingThePath) {
  EXPECT_THROW(export_::import_parts("/nonexistent/screwmesh/x.stl"), core::InputError);
  const auto junk = std::filesystem::temp_directory_path() / ("screwmesh-junk-" + std::to_string(::getpid()) + ".obj");
  { std::ofstream(junk) << "this is not a mesh\n"; }
  try {
    export_::import_parts(junk);
    ADD_FAILURE() << "a file without triangles was accepted";
  } catch (const core::InputError& e) {
    EXPECT_EQ(e.field_path, junk.string());
  }
  std::filesystem::remove(junk);
}

}  // namespace
}  // namespace screwmesh::test
