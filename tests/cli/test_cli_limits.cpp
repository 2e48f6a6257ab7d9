// Work bounded before it starts, finite input or a named refusal, and messages that name what
// is wrong (issue 19): each case exits 2 with one line on stderr naming the field and the limit,
// and leaves no output folder.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include <nlohmann/json.hpp>

#include "cli_runner.h"
#include "scratch_dir.h"

namespace screwmesh::test {
namespace {

namespace fs = std::filesystem;

const std::string kTask = R"("task": {"relative_screws": [
  {"direction": [0, 0, 1], "point": [0, 0, 0], "angle_deg": 40, "translation": 0.8},
  {"direction": [0.5, 0, 0.8660254037844386], "point": [0, 1, 0], "angle_deg": 70, "translation": 0.6}]})";

class CliLimits : public ScratchDir {
 protected:
  // Runs a spec made of the task and `rest`; expects the refusal `names` (field and reason).
  void expect_refused(const std::string& rest, const std::string& names) {
    const fs::path spec = dir / "spec.json";
    std::ofstream(spec) << "{" << kTask << (rest.empty() ? "" : ", " + rest) << "}";
    const auto r = run_cli("run '" + spec.string() + "' --out '" + (dir / "out").string() + "'");
    EXPECT_EQ(r.exit_code, 2) << rest;
    EXPECT_EQ(r.err.rfind("screwmesh: error: ", 0), 0u) << r.err;
    EXPECT_NE(r.err.find(names), std::string::npos) << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    EXPECT_FALSE(fs::exists(dir / "out")) << rest;
  }
};

TEST_F(CliLimits, TessellationBeyondTheTriangleLimitIsRefusedNamingTheField) {
  expect_refused(R"("chordal_error_mm": 1e-9)", "chordal_error_mm: a model 88.9 mm across at a chordal error of 1e-09 mm");
  expect_refused(R"("chordal_error_mm": 0.002)", "the limit is 2e+06 (chordal error at least size / 40000 = 0.00222 mm)");
  expect_refused(R"("scale_mm": 1e9)", "scale_mm: a model 4.45e+09 mm across");
  expect_refused(R"("scale_mm": 1e9, "chordal_error_mm": 0.5)", "chordal_error_mm: a model 4.45e+09 mm across");
}

TEST_F(CliLimits, WallsAndClearancesBeyondTheModelAreRefused) {
  expect_refused(R"("thickness_mm": 1e9)", "thickness_mm: 1e+09 mm on a model 88.9 mm across: at most a quarter of its size, 22.2 mm");
  expect_refused(R"("thickness_mm": 23)", "thickness_mm: 23 mm on a model 88.9 mm across");
  expect_refused(R"("clearance_mm": 9)", "clearance_mm: 9 mm on a model 88.9 mm across: at most a tenth of its size, 8.89 mm");
  // The user set the scale, not the wall: the scale is named (issue 27).
  expect_refused(R"("scale_mm": 0.01)", "scale_mm: 0.01 mm a unit makes the model 0.0445 mm across, too small for thickness_mm");
}

TEST_F(CliLimits, RenderingBeyondThePixelSampleLimitIsRefusedAtTheFigureThatCrossesIt) {
  expect_refused(R"("figures": [{"preset": "parts", "width": 16384, "height": 16384, "samples": 4096}])",
                 "figures[0]: the figures up to this one need 1.1e+12 pixel samples");
  // Each alone is within the limit (2^30), the two together are not.
  expect_refused(R"("figures": [{"preset": "parts", "width": 16384, "height": 16384, "samples": 3},
                                {"preset": "parts", "width": 16384, "height": 16384, "samples": 2}])",
                 "figures[1]: the figures up to this one need 1.34e+09 pixel samples (width × height × samples × frames); the limit is 1.07e+09 a run");
  expect_refused(R"("figures": [{"preset": "bennett-motion", "width": 4096, "height": 4096, "samples": 64, "frames": 2}])",
                 "figures[0]: the figures up to this one need 2.15e+09 pixel samples");
}

TEST_F(CliLimits, SamplesAreRefusedAboveTheRenderersLimitUnderTheirOwnName) {
  for (const char* n : {"4097", "16384", "0", "2.5"})
    expect_refused(std::string(R"("figures": [{"preset": "parts", "width": 8, "height": 8, "samples": )") + n + "}]",
                   "figures[0].samples: expected an integer in [1, 4096]");
}

TEST_F(CliLimits, TheLimitsThemselvesAreAccepted) {
  const fs::path spec = dir / "spec.json";
  std::ofstream(spec) << "{" << kTask << R"(, "solids": ["tetrahedron"], "formats": ["stl"], "thickness_mm": 22,
      "figures": [{"preset": "parts", "width": 4, "height": 4, "samples": 4096}]})";
  const auto r = run_cli("run '" + spec.string() + "' --out '" + (dir / "out").string() + "'");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(fs::exists(dir / "out" / "figures"));
}

TEST_F(CliLimits, NumbersBeyondTheirRangeAreRefusedNotComputedToNothing) {
  const fs::path t = dir / "t.json";
  std::ofstream(t) << R"({"transform": [[1, 0, 0, 1e300], [0, 1, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]]})";
  expect_input_error(run_cli("screw '" + t.string() + "'"),
                     "transform[0][3]: 1e+300 is out of range (every number must be at most 1e15 in magnitude)");
  std::ofstream(t) << R"({"transform": [[1, 0, 0, 1e15], [0, 1, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]]})";
  const auto ok = run_cli("screw '" + t.string() + "'");
  EXPECT_EQ(ok.exit_code, 0) << ok.err;
  EXPECT_NE(ok.out.find("\"translation\": 1e+15"), std::string::npos) << ok.out;
  expect_refused(R"("scale_mm": 2e15)", "scale_mm: 2e+15 is out of range");
}

TEST_F(CliLimits, CommandLineMistakesAreNamed) {
  const auto unknown = run_cli("chek x.stl");
  EXPECT_EQ(unknown.exit_code, 2);
  EXPECT_EQ(unknown.err, "screwmesh: error: unknown subcommand \"chek\" (did you mean \"check\"?); the subcommands are "
                         "check, screw, run, cylindroid, synth, sweep\n");
  const auto far = run_cli("frobnicate");
  EXPECT_NE(far.err.find("unknown subcommand \"frobnicate\"; the subcommands are"), std::string::npos) << far.err;
  for (const char* jobs : {"0", "-3", "1e400", "99999999999999999999"}) {
    const auto r = run_cli(std::string("run --jobs ") + jobs + " --out '" + (dir / "out").string() + "'");
    EXPECT_EQ(r.exit_code, 2) << jobs;
    EXPECT_NE(r.err.find("--jobs"), std::string::npos) << r.err;
    EXPECT_LT(r.err.size(), 120u) << r.err;  // no 309-digit number
  }
}

// A path that is not UTF-8 is still a path: the run writes there, and its JSON summary stays
// valid JSON (the bytes shown as U+FFFD).
TEST_F(CliLimits, PathsThatAreNotUtf8AreWrittenAndShown) {
  const fs::path spec = dir / "sp\xff" "ec.json", out = dir / "o\xfe" "ut";
  std::ofstream(spec) << "{" << kTask << R"(, "solids": ["tetrahedron"], "formats": ["stl"]})";
  const auto r = run_cli("run '" + spec.string() + "' --out '" + out.string() + "'");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(fs::exists(out / "manifest.json"));
  const auto summary = nlohmann::json::parse(r.out, nullptr, false);
  ASSERT_FALSE(summary.is_discarded()) << r.out;
  EXPECT_NE(summary["jobs"][0]["spec"].get<std::string>().find("\xef\xbf\xbd"), std::string::npos);
}

}  // namespace
}  // namespace screwmesh::test
