// The default sample with "mjcf" among its solids (issue 30's "done when"): `screwmesh run` writes
// mujoco/linkage.xml and the meshes it names, every file of mujoco/ is in manifest.json, MuJoCo
// loads the model with no warning, and a second run replaces the first (the folder is its own).
#include <fstream>
#include <set>

#include <gtest/gtest.h>
#include <mujoco/mujoco.h>
#include <nlohmann/json.hpp>

#include "cli_runner.h"
#include "scratch_dir.h"

namespace screwmesh::test {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

class DefaultSampleMjcf : public ScratchDir {};

TEST_F(DefaultSampleMjcf, WritesTheModelItsMeshesAndTheirRowsAndMujocoLoadsIt) {
  std::ifstream in(fs::path(SCREWMESH_SOURCE_DIR) / "samples" / "default.json");
  json spec = json::parse(in);
  spec["solids"] = {"cylindroid", "tetrahedron", "links", "assembly", "print", "clearance-coupon", "mjcf"};
  spec.erase("figures");  // the model does not depend on them; rendering would only take time
  const fs::path spec_path = dir / "spec.json", out = dir / "out";
  std::ofstream(spec_path) << spec.dump();
  for (int run = 0; run < 2; ++run) {  // the second replaces the first, mujoco/ included
    const CliResult r = run_cli("run " + spec_path.string() + " --out " + out.string());
    ASSERT_EQ(r.exit_code, 0) << r.err;
  }
  std::ifstream manifest_file(out / "manifest.json");
  const json manifest = json::parse(manifest_file);
  std::set<std::string> listed;
  std::string xml_format;
  for (const json& row : manifest["outputs"]) {
    listed.insert(row["path"].get<std::string>());
    if (row["path"] == "mujoco/linkage.xml") xml_format = row["format"].get<std::string>() + " " + row["part"].get<std::string>();
  }
  EXPECT_EQ(xml_format, "mjcf mjcf");
  std::set<std::string> written;
  for (const auto& e : fs::directory_iterator(out / "mujoco")) written.insert("mujoco/" + e.path().filename().string());
  EXPECT_EQ(written, (std::set<std::string>{"mujoco/link-1.stl", "mujoco/link-2.stl", "mujoco/link-3.stl",
                                            "mujoco/link-4.stl", "mujoco/linkage.xml"}));
  for (const std::string& w : written) EXPECT_TRUE(listed.count(w)) << w << " is not in manifest.json";
  char error[1000] = "";
  mjModel* m = mj_loadXML((out / "mujoco" / "linkage.xml").c_str(), nullptr, error, sizeof error);
  ASSERT_TRUE(m) << error;
  EXPECT_STREQ(error, "");
  EXPECT_EQ(m->nq, 3);
  EXPECT_EQ(m->neq, 1);
  EXPECT_EQ(m->nu, 1);
  mj_deleteModel(m);
}

TEST_F(DefaultSampleMjcf, IsNotADefaultSolidAndNeedsALinkage) {
  const CliResult r = run_cli("run --out " + (dir / "plain").string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_FALSE(fs::exists(dir / "plain" / "mujoco"));
  std::ifstream in(fs::path(SCREWMESH_SOURCE_DIR) / "samples" / "run_two_screw_cylindroid.json");
  json spec = json::parse(in);
  spec["solids"] = {"mjcf"};
  spec.erase("figures");
  std::ofstream(dir / "cylindroid.json") << spec.dump();
  const CliResult refused = run_cli("run " + (dir / "cylindroid.json").string() + " --out " + (dir / "c").string());
  EXPECT_EQ(refused.exit_code, 2);
  EXPECT_NE(refused.err.find("solids: \"mjcf\" needs a three-position task"), std::string::npos) << refused.err;
  EXPECT_FALSE(fs::exists(dir / "c" / "mujoco"));
}

}  // namespace
}  // namespace screwmesh::test
