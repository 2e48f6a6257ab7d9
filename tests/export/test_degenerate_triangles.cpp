// Degenerate triangles never reach a file: one that repeats an index is dropped (the solid stays
// closed), one of zero area with three distinct corners is refused, as are broken indices and
// non-finite coordinates. A refused write leaves nothing behind.
#include <cstring>

#include <gtest/gtest.h>

#include "export_fixture.h"
#include "screwmesh/core/error.h"
#include "screwmesh/export/import_mesh.h"
#include "screwmesh/export/remove_degenerate_triangles.h"
#include "screwmesh/export/write_mesh.h"
#include "screwmesh/geom/vec.h"
#include "screwmesh/core/part.h"

namespace screwmesh::test {
namespace {

TEST(RemoveDegenerateTriangles, DropsRepeatedIndexTrianglesAndUnusedVertices) {
  TriangleMesh m = icosphere(3.0, Vec3(1, 2, 3), 1);
  const std::size_t triangles = m.triangle_count(), vertices = m.vertices.size();
  m.triangles.push_back({4, 4, 7});
  m.triangles.push_back({2, 9, 2});
  m.vertices.push_back(Vec3(100, 100, 100));  // used by nobody
  const TriangleMesh clean = export_::remove_degenerate_triangles(m, "icosphere");
  EXPECT_EQ(clean.triangle_count(), triangles);
  EXPECT_EQ(clean.vertices.size(), vertices);
  EXPECT_TRUE(closed_and_oriented(clean));
  EXPECT_NEAR(signed_volume(clean), signed_volume(icosphere(3.0, Vec3(1, 2, 3), 1)), 1e-12);
}

TEST(RemoveDegenerateTriangles, RefusesZeroAreaBadIndexAndNonFinite) {
  TriangleMesh m = cube(1.0, Vec3::Zero());
  m.vertices.push_back(0.5 * (m.vertices[0] + m.vertices[1]));  // on edge 0-1: collinear
  TriangleMesh collinear = m;
  collinear.triangles.push_back({0, 8, 1});
  try {
    export_::remove_degenerate_triangles(collinear, "cube");
    ADD_FAILURE() << "zero-area triangle accepted";
  } catch (const core::OutputError& e) {
    EXPECT_NE(std::string(e.what()).find("part 'cube': triangle 12"), std::string::npos) << e.what();
  }
  // Distinct vertices that round to the same float position: zero area in the file.
  TriangleMesh doubled = cube(1.0, Vec3::Zero());
  doubled.vertices.push_back(doubled.vertices[0] + Vec3(1e-12, 0, 0));
  doubled.triangles.push_back({0, 8, 3});
  EXPECT_THROW(export_::remove_degenerate_triangles(doubled, "cube"), core::OutputError);
  TriangleMesh bad_index = cube(1.0, Vec3::Zero());
  bad_index.triangles.push_back({0, 1, 99});
  EXPECT_THROW(export_::remove_degenerate_triangles(bad_index, "cube"), core::OutputError);
  TriangleMesh nan = cube(1.0, Vec3::Zero());
  nan.vertices[3].y() = std::nan("");
  EXPECT_THROW(export_::remove_degenerate_triangles(nan, "cube"), core::OutputError);
}

class DegenerateExport : public ScratchDir {};

TEST_F(DegenerateExport, RepeatedIndexTrianglesAreDroppedFromEveryFormat) {
  core::Part part{"icosphere", icosphere(5.0, Vec3(0.3, 0.2, 0.1), 2), Vec3(0.4, 0.4, 0.4)};
  const std::size_t triangles = part.mesh.triangle_count();
  part.mesh.triangles.push_back({1, 1, 2});
  for (const auto f : export_::all_formats()) {
    SCOPED_TRACE(std::string(export_::format_name(f)));
    const auto path = dir / ("ico" + std::string(export_::extension(f)));
    EXPECT_EQ(export_::write_mesh(std::span(&part, 1), path, f), triangles);
    if (f == export_::MeshFormat::stl_binary) {  // the facet count in the header is the count written
      EXPECT_EQ(std::filesystem::file_size(path), 84 + 50 * triangles);
      std::uint32_t count = 0;
      std::memcpy(&count, slurp(path).data() + 80, 4);
      EXPECT_EQ(count, triangles);
    }
    const TriangleMesh back = export_::import_mesh(path);
    EXPECT_EQ(back.triangle_count(), triangles);
    EXPECT_TRUE(closed_and_oriented(back));
  }
}

TEST_F(DegenerateExport, RefusedPartWritesNothingAndKeepsTheOldFile) {
  const core::Part good{"cube", cube(1.0, Vec3::Zero()), Vec3(1, 0, 0)};
  core::Part bad = good;
  bad.mesh.vertices.push_back(Vec3(0, -0.5, -0.5));  // midpoint of edge 0-1
  bad.mesh.triangles.push_back({0, 8, 1});
  for (const auto f : export_::all_formats()) {
    SCOPED_TRACE(std::string(export_::format_name(f)));
    const auto path = dir / ("cube" + std::string(export_::extension(f)));
    export_::write_mesh(std::span(&good, 1), path, f);
    const auto before = listing();
    const auto size = std::filesystem::file_size(path);
    EXPECT_THROW(export_::write_mesh(std::span(&bad, 1), path, f), core::OutputError);
    EXPECT_EQ(listing(), before);
    EXPECT_EQ(std::filesystem::file_size(path), size);
    EXPECT_EQ(export_::import_mesh(path).triangle_count(), 12u);
  }
}

}  // namespace
}  // namespace screwmesh::test
