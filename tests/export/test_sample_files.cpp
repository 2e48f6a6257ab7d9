// The files the run samples write (samples/default.json and samples/run_*.json, figures left out):
// admesh finds nothing to fix in any STL, the Khronos validator nothing to report in any glb, and
// a second run of the same spec writes every mesh file byte for byte the same (issues 13, 16:
// corefinement's triangle order and lib3mf's UUIDs once differed from run to run).
#include <fstream>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "admesh_report.h"
#include "export_fixture.h"
#include "gltf_validator.h"
#include "run_samples.h"

namespace screwmesh::test {
namespace {

namespace fs = std::filesystem;

// Runs `screwmesh run` on the sample without its figures (the meshes do not depend on them) into out.
void run_without_figures(const fs::path& sample, const fs::path& work, const fs::path& out) {
  std::ifstream in(sample);
  nlohmann::json spec = nlohmann::json::parse(in);
  spec.erase("figures");
  const fs::path spec_path = work / ("spec-" + sample.filename().string());
  std::ofstream(spec_path) << spec.dump();
  const std::string cmd = std::string(SCREWMESH_EXE) + " run '" + spec_path.string() + "' --out '" + out.string() +
                          "' > /dev/null 2> '" + (work / "stderr.txt").string() + "'";
  ASSERT_EQ(std::system(cmd.c_str()), 0) << slurp(work / "stderr.txt");
}

std::vector<fs::path> files_with(const fs::path& dir, const std::string& ext) {
  std::vector<fs::path> out;
  for (const auto& e : fs::directory_iterator(dir))
    if (e.path().extension() == ext) out.push_back(e.path());
  std::sort(out.begin(), out.end());
  return out;
}

class SampleFiles : public ScratchDir, public ::testing::WithParamInterface<fs::path> {};

TEST_P(SampleFiles, AdmeshAndTheValidatorFindNothingAndASecondRunWritesTheSameBytes) {
  const fs::path a = dir / "a", b = dir / "b";
  run_without_figures(GetParam(), dir, a);
  run_without_figures(GetParam(), dir, b);

  const auto stls = files_with(a, ".stl");
  ASSERT_TRUE(admesh_installed()) << "admesh is not installed (scripts/setup installs it)";
  for (const fs::path& stl : stls)
    for (const auto& [name, solid] : stl_solids(stl, dir / "solids" / stl.stem())) {
      SCOPED_TRACE(stl.filename().string() + ": solid " + name);
      expect_nothing_fixed(admesh_report(solid));
    }
  if (const auto glbs = files_with(a, ".glb"); !glbs.empty()) expect_gltf_valid(glbs);

  std::size_t compared = 0;
  for (const char* ext : {".stl", ".obj", ".mtl", ".ply", ".glb", ".3mf"})
    for (const fs::path& f : files_with(a, ext)) {
      EXPECT_TRUE(slurp(f) == slurp(b / f.filename())) << f.filename() << " differs between two runs";
      ++compared;
    }
  EXPECT_GT(compared, 0u);
  EXPECT_GT(stls.size(), 0u);
}

INSTANTIATE_TEST_SUITE_P(Samples, SampleFiles, ::testing::ValuesIn(run_samples()), [](const auto& info) {
  std::string n = info.param.stem().string();
  std::replace_if(n.begin(), n.end(), [](char c) { return !std::isalnum(static_cast<unsigned char>(c)); }, '_');
  return n;
});

}  // namespace
}  // namespace screwmesh::test
