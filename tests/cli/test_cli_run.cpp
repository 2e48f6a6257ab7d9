// screwmesh run: spec validation, all-or-nothing outputs, batches.
#include <algorithm>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <filesystem>
#include <fstream>
#include <set>

#include "cli_runner.h"
#include "scratch_dir.h"

namespace screwmesh::test {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

class CliRun : public ScratchDir {
 protected:
  fs::path write(const std::string& name, const std::string& text) {
    std::ofstream(dir / name) << text;
    return dir / name;
  }
  // Every file under p (staging leftovers included), relative.
  std::vector<std::string> files_under(const fs::path& p) {
    std::vector<std::string> v;
    if (!fs::exists(p)) return v;
    for (const auto& e : fs::recursive_directory_iterator(p)) v.push_back(fs::relative(e.path(), p).string());
    return v;
  }
};

const char* kScrewsTask = R"({"formats": ["stl"], "solids": ["tetrahedron", "links"], "task": {"relative_screws": [
  {"direction": [0, 0, 1], "point": [0, 0, 0], "angle_deg": 40, "translation": 0.8},
  {"direction": [0.5, 0, 0.8660254037844386], "point": [0, 1, 0], "angle_deg": 70, "translation": 0.6}]}})";

TEST_F(CliRun, WritesManifestAndReport) {
  const auto spec = write("a.json", kScrewsTask);
  const auto r = run_cli("run " + spec.string() + " --out " + (dir / "out").string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const json manifest = json::parse(slurp(dir / "out" / "manifest.json"));
  ASSERT_TRUE(manifest["outputs"].is_array());
  ASSERT_TRUE(manifest["figures"].is_array());
  // The solids the spec asks for, in its one format, and the links' motion; no figure asked, none.
  std::set<std::string> paths;
  for (const auto& o : manifest["outputs"]) {
    paths.insert(o["path"].get<std::string>());
    EXPECT_TRUE(fs::exists(dir / "out" / o["path"].get<std::string>()));
  }
  EXPECT_EQ(paths, (std::set<std::string>{"tetrahedron.stl", "link-1.stl", "link-2.stl", "link-3.stl", "link-4.stl",
                                          "motion.glb"}));
  EXPECT_EQ(manifest["outputs"].size(), paths.size());
  EXPECT_TRUE(manifest["figures"].empty());
  const json report = json::parse(slurp(dir / "out" / "report.json"));
  // Tsai-Roth: the Bennett linkage of docs/conventions.md "Verified numbers"
  EXPECT_NEAR(report["synthesis"]["bennett"]["r"].get<double>(), 0.7649541536, 1e-9);
  EXPECT_NEAR(report["synthesis"]["bennett"]["p"].get<double>(), 2.2236487496, 1e-9);
  for (const auto& o : manifest["outputs"]) EXPECT_TRUE(o["valid"].get<bool>());
  // nothing but the outputs beside the out folder: the staging folder is gone
  EXPECT_EQ(files_under(dir).size(), files_under(dir / "out").size() + 2 /* a.json, out */);
}

TEST_F(CliRun, UnknownKeyIsRefusedWithSuggestionAndNoOutput) {
  const auto spec = write("bad.json", R"({"task": {"relative_screws": []}, "formts": ["stl"]})");
  const auto r = run_cli("run " + spec.string() + " --out " + (dir / "out").string());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("formts: unknown key (did you mean \"formats\"?)"), std::string::npos) << r.err;
  EXPECT_TRUE(files_under(dir / "out").empty());
  EXPECT_EQ(files_under(dir).size(), 1u);  // only bad.json: no staging leftovers
}

TEST_F(CliRun, BadValuesNameTheirPath) {
  struct Case { std::string spec, expect; };
  const std::vector<Case> cases = {
      {R"({"task": {"relative_screws": [{"direction": [0,0,2], "point": [0,0,0], "angle_deg": 1, "translation": 0},
                                          {"direction": [0,1,0], "point": [1,0,0], "angle_deg": 30, "translation": 0}]}})",
       "task.relative_screws[0].direction: direction is not unit"},
      {R"({"task": {"gears": 1}})", "task: \"gears\" is not one of"},
      {R"({"task": {"relative_screws": []}, "formats": ["fbx"]})", "formats[0]: \"fbx\" is not one of"},
      {R"({"task": {"relative_screws": []}, "figures": [{"preset": "x", "width": 0}]})", "figures[0].width"},
      {R"({"task": {"relative_screws": []}, "thickness_mm": -1})", "thickness_mm: must be positive"},
  };
  for (const auto& c : cases) {
    const auto spec = write("s.json", c.spec);
    const auto r = run_cli("run " + spec.string() + " --out " + (dir / "out").string());
    EXPECT_EQ(r.exit_code, 2) << c.spec;
    EXPECT_NE(r.err.find(c.expect), std::string::npos) << r.err;
  }
}

TEST_F(CliRun, BatchRunsEverySpecAndReportsFailures) {
  const auto good = write("good.json", kScrewsTask);
  const auto bad = write("bad.json", "{ not json");
  const auto r = run_cli("run " + good.string() + " " + bad.string() + " --jobs 2 --out " + (dir / "out").string());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_TRUE(fs::exists(dir / "out" / "good" / "manifest.json"));
  EXPECT_FALSE(fs::exists(dir / "out" / "bad"));
  const json summary = json::parse(r.out);
  ASSERT_EQ(summary["jobs"].size(), 2u);
  EXPECT_TRUE(summary["jobs"][0]["ok"].get<bool>());
  EXPECT_FALSE(summary["jobs"][1]["ok"].get<bool>());
  EXPECT_NE(r.err.find("malformed JSON"), std::string::npos);
}

TEST_F(CliRun, DefaultSampleSpecIsValid) {
  const auto r = run_cli("run " + std::string(SCREWMESH_SOURCE_DIR) + "/samples/default.json --out " + (dir / "out").string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  // stderr is not a terminal here: no progress bar; only the refusal of the print that would fuse.
  EXPECT_EQ(r.err.rfind("screwmesh: warning: print: no print-in-place layout prints: ", 0), 0u) << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  const json report = json::parse(slurp(dir / "out" / "report.json"));
  EXPECT_NE(report["description"].get<std::string>().find("Tsai"), std::string::npos);
  // Perez Gracia 5.3.1 on docs/conventions.md's reading: the Bennett linkage of the Tsai-Roth task.
  EXPECT_NEAR(report["synthesis"]["bennett"]["r"].get<double>(), 0.7649541536, 5e-11);
  EXPECT_NEAR(report["synthesis"]["bennett"]["p"].get<double>(), 2.2236487496, 5e-11);
  // Every kind of solid in every default format, each valid, and Figs. 6.1-6.3 and 4.5.
  const json manifest = json::parse(slurp(dir / "out" / "manifest.json"));
  std::set<std::string> kinds, formats;
  for (const auto& o : manifest["outputs"]) {
    EXPECT_TRUE(o["valid"].get<bool>()) << o.dump();
    EXPECT_TRUE(std::filesystem::is_regular_file(dir / "out" / o["path"].get<std::string>())) << o.dump();
    const std::string part = o["part"];
    kinds.insert(part.substr(0, part.find('-')));
    formats.insert(o["format"].get<std::string>());
  }
  EXPECT_EQ(kinds, (std::set<std::string>{"assembly", "clearance", "cylindroid", "link", "motion", "tetrahedron"}));
  // The print that would fuse is not written, and report.json says why.
  EXPECT_FALSE(report["print"]["written"].get<bool>());
  EXPECT_EQ(report["print"]["verdict"], "fused");
  EXPECT_NE(report["print"]["refusal"].get<std::string>().find("would fuse"), std::string::npos);
  EXPECT_EQ(formats, (std::set<std::string>{"stl", "3mf", "glb", "obj"}));
  EXPECT_EQ(manifest["figures"].size(), 4u);
  for (const auto& f : manifest["figures"])
    EXPECT_TRUE(std::filesystem::is_regular_file(dir / "out" / f["path"].get<std::string>())) << f.dump();
}

}  // namespace
}  // namespace screwmesh::test
