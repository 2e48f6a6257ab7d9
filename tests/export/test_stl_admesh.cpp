// The STL files as admesh, an outside STL checker, sees them (docs/dependencies.md: facet normals averaged
// from vertex normals make admesh "fix" every facet; degenerate facets make an invalid STL).
// `admesh -e -d -v` checks exact edge matching, facet orientation and normal values; every count
// of something it had to fix must be 0. admesh checks one solid a file: an ASCII STL's solids (one
// a part) are split into files of their own first (stl_solids). Fails when admesh is not installed
// (scripts/setup installs it, apt admesh), as test_sample_files.cpp does.
#include <map>

#include <gtest/gtest.h>

#include "admesh_report.h"
#include "export_fixture.h"
#include "screwmesh/export/write_mesh.h"
#include "screwmesh/geom/vec.h"
#include "screwmesh/core/part.h"

namespace screwmesh::test {
namespace {

// Nothing to fix, facets and parts as written, the enclosed volume.
void expect_clean(const std::map<std::string, double>& r, std::size_t facets, int parts, double volume) {
  expect_nothing_fixed(r);
  if (!r.contains("Number of facets")) return;
  EXPECT_EQ(r.at("Number of facets"), double(facets));
  EXPECT_EQ(r.at("Number of parts"), parts);
  EXPECT_NEAR(r.at("Volume"), volume, 1e-4 * volume);
}

class StlAdmesh : public ScratchDir, public ::testing::WithParamInterface<export_::MeshFormat> {};

TEST_P(StlAdmesh, AssemblyAndPartsNeedNoFixing) {
  const auto parts = three_parts();
  const auto path = dir / "assembly.stl";
  export_::write_mesh(parts, path, GetParam());
  ASSERT_TRUE(admesh_installed()) << "admesh is not installed (scripts/setup installs it)";
  const auto solids = stl_solids(path, dir / "solids");
  if (GetParam() == export_::MeshFormat::stl_binary) {
    // Binary STL has no solids: the parts are one facet list, which admesh finds to be 3 parts.
    ASSERT_EQ(solids.size(), 1u);
    std::size_t facets = 0;
    double volume = 0;
    for (const auto& p : parts) {
      facets += p.mesh.triangle_count();
      volume += signed_volume(p.mesh);
    }
    expect_clean(admesh_report(solids[0].second), facets, int(parts.size()), volume);
  } else {
    // One solid a part, named after it, each a closed piece holding that part's facets.
    ASSERT_EQ(solids.size(), parts.size());
    for (std::size_t i = 0; i < parts.size(); ++i) {
      SCOPED_TRACE("solid " + solids[i].first);
      EXPECT_EQ(solids[i].first, parts[i].name);
      expect_clean(admesh_report(solids[i].second), parts[i].mesh.triangle_count(), 1, signed_volume(parts[i].mesh));
    }
  }
  for (const auto& p : parts) {
    SCOPED_TRACE(p.name);
    const auto one = dir / (p.name + ".stl");
    export_::write_mesh(std::span(&p, 1), one, GetParam());
    expect_clean(admesh_report(one), p.mesh.triangle_count(), 1, signed_volume(p.mesh));
  }
}

TEST_P(StlAdmesh, AFlippedFacetIsWhatAdmeshReverses) {
  // The check can fail: one facet turned inside out is found and reversed.
  core::Part part{"icosphere", icosphere(5.0, Vec3(1, 2, 3), 2), Vec3(0.5, 0.5, 0.5)};
  std::swap(part.mesh.triangles[7][1], part.mesh.triangles[7][2]);
  const auto path = dir / "flipped.stl";
  export_::write_mesh(std::span(&part, 1), path, GetParam());
  ASSERT_TRUE(admesh_installed()) << "admesh is not installed (scripts/setup installs it)";
  const auto report = admesh_report(path);
  ASSERT_TRUE(report.contains("Facets reversed"));
  EXPECT_EQ(report.at("Facets reversed"), 1);
}

INSTANTIATE_TEST_SUITE_P(Stl, StlAdmesh, ::testing::Values(export_::MeshFormat::stl_binary, export_::MeshFormat::stl_ascii),
                         [](const auto& info) { return info.param == export_::MeshFormat::stl_binary ? "binary" : "ascii"; });

}  // namespace
}  // namespace screwmesh::test
