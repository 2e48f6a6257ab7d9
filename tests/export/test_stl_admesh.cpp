// The STL files as admesh, an outside STL checker, sees them (STACK.md: facet normals averaged
// from vertex normals make admesh "fix" every facet; degenerate facets make an invalid STL).
// `admesh -e -d -v` checks exact edge matching, facet orientation and normal values; every count
// of something it had to fix must be 0. Skipped when admesh is not installed (apt admesh).
#include <cstdio>
#include <map>
#include <regex>
#include <sys/wait.h>

#include <gtest/gtest.h>

#include "export_fixture.h"
#include "screwmesh/export/write_mesh.h"

namespace screwmesh::test {
namespace {

// admesh's report of a file: "Label : number [number]" lines, by label (first number).
std::map<std::string, double> admesh_report(const std::filesystem::path& file, bool& ran) {
  ran = std::system("admesh --version > /dev/null 2>&1") == 0;
  std::map<std::string, double> report;
  if (!ran) return report;
  const std::string cmd = "admesh -e -d -v '" + file.string() + "' 2>&1";
  FILE* pipe = ::popen(cmd.c_str(), "r");
  std::string out;
  char buffer[4096];
  while (std::size_t n = std::fread(buffer, 1, sizeof buffer, pipe)) out.append(buffer, n);
  ::pclose(pipe);
  // admesh exits 0 whatever it finds: its text is the result. Two columns per line at most.
  static const std::regex field(R"(([A-Za-z][A-Za-z0-9 ]*[A-Za-z])\s*:\s*(-?[0-9.]+))");
  for (std::sregex_iterator it(out.begin(), out.end(), field), end; it != end; ++it)
    report.emplace((*it)[1].str(), std::stod((*it)[2].str()));
  return report;
}

// Nothing to fix, facets and parts as written, the enclosed volume.
void expect_clean(const std::map<std::string, double>& r, std::size_t facets, int parts, double volume) {
  ASSERT_TRUE(r.contains("Number of facets")) << "admesh printed no report";
  EXPECT_EQ(r.at("Number of facets"), double(facets));
  EXPECT_EQ(r.at("Number of parts"), parts);
  for (const char* fix : {"Total disconnected facets", "Degenerate facets", "Edges fixed", "Facets removed",
                          "Facets added", "Facets reversed", "Backwards edges", "Normals fixed"})
    EXPECT_EQ(r.at(fix), 0) << fix;
  EXPECT_NEAR(r.at("Volume"), volume, 1e-4 * volume);
}

class StlAdmesh : public ScratchDir, public ::testing::WithParamInterface<io::MeshFormat> {};

TEST_P(StlAdmesh, AssemblyAndPartsNeedNoFixing) {
  const auto parts = three_parts();
  const auto path = dir / "assembly.stl";
  io::write_mesh(parts, path, GetParam());
  bool ran = false;
  const auto report = admesh_report(path, ran);
  if (!ran) GTEST_SKIP() << "admesh is not installed";
  std::size_t facets = 0;
  double volume = 0;
  for (const auto& p : parts) {
    facets += p.mesh.triangle_count();
    volume += signed_volume(p.mesh);
  }
  expect_clean(report, facets, int(parts.size()), volume);
  for (const auto& p : parts) {
    SCOPED_TRACE(p.name);
    const auto one = dir / (p.name + ".stl");
    io::write_mesh(std::span(&p, 1), one, GetParam());
    expect_clean(admesh_report(one, ran), p.mesh.triangle_count(), 1, signed_volume(p.mesh));
  }
}

TEST_P(StlAdmesh, AFlippedFacetIsWhatAdmeshReverses) {
  // The check can fail: one facet turned inside out is found and reversed.
  geom::Part part{"icosphere", icosphere(5.0, Vec3(1, 2, 3), 2), Vec3(0.5, 0.5, 0.5)};
  std::swap(part.mesh.triangles[7][1], part.mesh.triangles[7][2]);
  const auto path = dir / "flipped.stl";
  io::write_mesh(std::span(&part, 1), path, GetParam());
  bool ran = false;
  const auto report = admesh_report(path, ran);
  if (!ran) GTEST_SKIP() << "admesh is not installed";
  ASSERT_TRUE(report.contains("Facets reversed"));
  EXPECT_EQ(report.at("Facets reversed"), 1);
}

INSTANTIATE_TEST_SUITE_P(Stl, StlAdmesh, ::testing::Values(io::MeshFormat::stl_binary, io::MeshFormat::stl_ascii),
                         [](const auto& info) { return info.param == io::MeshFormat::stl_binary ? "binary" : "ascii"; });

}  // namespace
}  // namespace screwmesh::test
