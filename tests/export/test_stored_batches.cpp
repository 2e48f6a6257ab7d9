// The writers judge triangles in runs of a few hundred (StoredBatch): a dropped or refused
// triangle must be the same one wherever it falls against a run's boundary, and the binary STL
// records must follow the mesh's triangles in order across runs and parts.
#include <cmath>
#include <cstring>
#include <string>

#include <gtest/gtest.h>

#include "export_fixture.h"
#include "screwmesh/core/error.h"
#include "screwmesh/export/remove_degenerate_triangles.h"
#include "screwmesh/export/write_mesh.h"
#include "screwmesh/geom/vec.h"
#include "screwmesh/core/part.h"

namespace screwmesh::test {
namespace {

// Positions at and around the run boundaries (runs of 256), and the last triangle.
std::vector<std::size_t> positions(std::size_t triangles) { return {0, 3, 255, 256, 257, 511, 512, 1500, triangles - 1}; }

TriangleMesh big_torus() { return torus(12.5, 3.1, Vec3(-40.3, 7.7, 2.9), 48, 24); }  // 2304 triangles

std::string refusal(const TriangleMesh& m) {
  try {
    export_::remove_degenerate_triangles(m, "torus");
  } catch (const core::OutputError& e) {
    return e.what();
  }
  return "accepted";
}

TEST(StoredBatches, RefusalNamesTheTriangleWhereverItFalls) {
  const TriangleMesh base = big_torus();
  for (const std::size_t p : positions(base.triangle_count())) {
    SCOPED_TRACE("at " + std::to_string(p));
    const std::string named = "part 'torus': triangle " + std::to_string(p) + " ";
    const auto& t = base.triangles[p];
    TriangleMesh collinear = base;  // a corner doubled within float rounding: zero area as stored
    collinear.vertices.push_back(base.vertices[t[0]] * (1.0 + 1e-13));
    collinear.triangles.insert(collinear.triangles.begin() + long(p), {t[0], std::uint32_t(base.vertices.size()), t[1]});
    EXPECT_EQ(refusal(collinear).find(named + "is degenerate"), 0u) << refusal(collinear);
    TriangleMesh out_of_range = base;
    out_of_range.triangles.insert(out_of_range.triangles.begin() + long(p), {t[0], t[1], 99999});
    EXPECT_EQ(refusal(out_of_range).find(named + "has vertex index 99999 of 1152"), 0u) << refusal(out_of_range);
    TriangleMesh not_finite = base;
    not_finite.vertices.push_back(Vec3(1.0, std::nan(""), 2.0));
    not_finite.triangles.insert(not_finite.triangles.begin() + long(p), {t[0], t[1], std::uint32_t(base.vertices.size())});
    EXPECT_EQ(refusal(not_finite).find(named + "has a coordinate that is not a finite float"), 0u) << refusal(not_finite);
  }
}

TEST(StoredBatches, ANonFiniteVertexNoTriangleUsesIsDroppedNotRefused) {
  TriangleMesh m = big_torus();
  m.vertices.push_back(Vec3(std::nan(""), 0, 0));
  EXPECT_FALSE(export_::has_nothing_to_remove(m, "torus"));
  const TriangleMesh clean = export_::remove_degenerate_triangles(m, "torus");
  EXPECT_EQ(clean.vertices.size(), m.vertices.size() - 1);
  EXPECT_EQ(clean.triangle_count(), m.triangle_count());
}

class StoredBatchesStl : public ScratchDir {};

TEST_F(StoredBatchesStl, RecordsFollowTheTrianglesInOrderAcrossRunsAndParts) {
  std::vector<core::Part> parts = three_parts();
  core::Part& torus_part = parts[2];
  torus_part.mesh = big_torus();
  const std::vector<std::array<std::uint32_t, 3>> kept = torus_part.mesh.triangles;
  const auto at = positions(kept.size());
  // Inserted from the back, so that each lands before the original triangle at that position.
  for (auto it = at.rbegin(); it != at.rend(); ++it)
    torus_part.mesh.triangles.insert(torus_part.mesh.triangles.begin() + long(*it), {5, 5, 6});  // dropped
  const auto path = dir / "scene.stl";
  std::size_t expected = 0;
  for (const auto& part : parts) expected += part.mesh.triangle_count();
  expected -= at.size();
  ASSERT_EQ(export_::write_mesh(parts, path, export_::MeshFormat::stl_binary), expected);
  const std::string bytes = slurp(path);
  ASSERT_EQ(bytes.size(), 84 + 50 * expected);
  std::size_t record = 0;
  double worst_normal = 0.0;
  for (std::size_t part = 0; part < parts.size(); ++part) {
    const TriangleMesh& m = parts[part].mesh;
    const auto& triangles = part == 2 ? kept : m.triangles;
    for (const auto& t : triangles) {
      float f[12];
      std::memcpy(f, bytes.data() + 84 + 50 * record++, sizeof f);
      Vec3 corner[3];
      for (int c = 0; c < 3; ++c) {
        for (int k = 0; k < 3; ++k) ASSERT_EQ(f[3 + 3 * c + k], float(m.vertices[t[c]][k])) << "record " << record - 1;
        corner[c] = Vec3(f[3 + 3 * c], f[4 + 3 * c], f[5 + 3 * c]);
      }
      const Vec3 own = (corner[1] - corner[0]).cross(corner[2] - corner[0]).normalized();
      worst_normal = std::max(worst_normal, (Vec3(f[0], f[1], f[2]) - own).norm());
    }
  }
  EXPECT_EQ(record, expected);
  EXPECT_LT(worst_normal, 1e-6);
}

}  // namespace
}  // namespace screwmesh::test
