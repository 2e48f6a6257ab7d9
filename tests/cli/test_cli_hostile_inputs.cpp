// Hostile inputs answered rightly (issue 27): each class of input refused with exit 2 and one
// line naming what the user gave — the field, the option, the limit — and no output left.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include <nlohmann/json.hpp>

#include "cli_runner.h"
#include "screwmesh/spec/json_io.h"
#include "screwmesh/spec/run_spec.h"
#include "scratch_dir.h"

namespace screwmesh::test {
namespace {

namespace fs = std::filesystem;

// The default sample's task (Tsai and Roth's relative screws), as a member of a spec.
const std::string kTask =
    "\"task\": " + nlohmann::json::parse(slurp(fs::path(SCREWMESH_SOURCE_DIR) / "samples" / "default.json"))["task"].dump();
const std::string kIdentity = R"({"transform": [[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]]})";

class CliHostileInputs : public ScratchDir {
 protected:
  fs::path write(const std::string& name, const std::string& text) {
    const fs::path p = dir / name;
    std::ofstream(p, std::ios::binary) << text;
    return p;
  }
  CliResult run_spec(const std::string& body) {
    const fs::path spec = write("spec.json", "{" + body + "}");
    return run_cli("run '" + spec.string() + "' --out '" + (dir / "out").string() + "'");
  }
  // The run's refusal: exit 2, one line naming `names`, no output folder.
  void expect_run_refused(const CliResult& r, const std::string& names) {
    EXPECT_EQ(r.exit_code, 2);
    EXPECT_EQ(r.err.rfind("screwmesh: error: ", 0), 0u) << r.err;
    EXPECT_NE(r.err.find(names), std::string::npos) << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    EXPECT_FALSE(fs::exists(dir / "out"));
  }
};

// A spec is read whole before it is parsed, and parsing costs ~17 bytes of memory a byte: the
// size is bounded first, from the file's size or while reading standard input.
TEST_F(CliHostileInputs, AnInputBeyondTheSizeLimitIsRefusedNamingTheLimit) {
  const std::size_t limit = spec::kMaxJsonInputBytes;
  EXPECT_EQ(limit, 4u << 20);
  const std::string over = kIdentity + std::string(limit + 1 - kIdentity.size(), ' ');
  const fs::path big = write("big.json", over);
  expect_input_error(run_cli("screw '" + big.string() + "'"),
                     "big.json: is 4194305 bytes; a JSON input may be at most 4194304 bytes (4 MiB)");
  expect_input_error(run_cli("screw -", over), "<stdin>: holds more than 4194304 bytes (4 MiB), the most a JSON input may hold");
  expect_run_refused(run_cli("run '" + big.string() + "' --out '" + (dir / "out").string() + "'"),
                     "at most 4194304 bytes (4 MiB)");
  // At the limit itself the input is read.
  const fs::path at = write("at.json", kIdentity + std::string(limit - kIdentity.size(), ' '));
  ASSERT_EQ(fs::file_size(at), limit);
  const auto ok = run_cli("screw '" + at.string() + "'");
  EXPECT_EQ(ok.exit_code, 0) << ok.err;
  EXPECT_NE(ok.out.find("\"kind\": \"identity\""), std::string::npos) << ok.out;
}

// nlohmann refuses a number beyond a double while lexing, before any reader sees it: the refusal
// names the number's JSON path all the same, in read_number's words.
TEST_F(CliHostileInputs, ANumberBeyondADoublesRangeIsRefusedNamingItsField) {
  const fs::path t = write("t.json", R"({"transform": [[1, 0, 0, 1e400], [0, 1, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]]})");
  expect_input_error(run_cli("screw '" + t.string() + "'"),
                     "error: transform[0][3]: 1e400 is out of range (every number must be at most 1e15 in magnitude)");
  const fs::path s = write("s.json", R"({"relative_screws": [
      {"direction": [0, 0, 1], "point": [0, 0, 0], "angle_deg": 40, "translation": -1e400},
      {"direction": [0, 0, 1], "point": [0, 0, 0], "angle_deg": 40, "translation": 1}]})");
  expect_input_error(run_cli("synth '" + s.string() + "'"), "error: relative_screws[0].translation: -1e400 is out of range");
  expect_run_refused(run_spec(kTask + R"(, "assembly_angle_deg": 1e400)"), "error: assembly_angle_deg: 1e400 is out of range");
  // An integer of 400 digits is a double out of range too; its text is not repeated whole.
  const auto r = run_spec(kTask + R"(, "figures": [{"preset": "parts", "width": )" + std::string(400, '9') + "}]");
  expect_run_refused(r, "error: figures[0].width: a number of 400 characters is out of range");
  expect_input_error(run_cli("screw -", "1e999"), "error: <stdin>: 1e999 is out of range");
}

TEST_F(CliHostileInputs, AFolderGivenAsTheInputIsCalledAFolder) {
  fs::create_directories(dir / "spec.json");
  expect_input_error(run_cli("screw '" + (dir / "spec.json").string() + "'"), "spec.json: is a folder, not a JSON file");
  expect_run_refused(run_cli("run '" + (dir / "spec.json").string() + "' --out '" + (dir / "out").string() + "'"),
                     "spec.json: is a folder, not a JSON file");
}

TEST_F(CliHostileInputs, AnEmptyOutputFolderIsBadInputNamingTheOption) {
  const fs::path spec = write("spec.json", "{" + kTask + "}");
  const auto r = run_cli("run '" + spec.string() + "' --out ''");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.err, "screwmesh: error: --out: is empty: name the output folder\n");
}

// Two figures writing one file wrote it twice and listed it twice in the manifest.
TEST_F(CliHostileInputs, TwoFiguresThatWouldWriteOneFileAreRefusedAtTheLaterName) {
  expect_run_refused(run_spec(kTask + R"(, "figures": [{"name": "a", "preset": "parts"}, {"name": "a", "preset": "tetrahedron"}])"),
                     "error: figures[1].name: \"a\" writes a file of figures[0] (\"a\"); give each figure a name of its own");
  // A default name (PRESET-i) taken by an earlier figure's name.
  expect_run_refused(run_spec(kTask + R"(, "figures": [{"name": "parts-2", "preset": "parts"}, {"preset": "parts"}])"),
                     "error: figures[1].name: the default name \"parts-2\" writes a file of figures[0]");
  // A still named as a frame of a sequence (bennett-motion moves: 24 frames unless `frames` says).
  expect_run_refused(run_spec(kTask + R"(, "figures": [{"name": "m", "preset": "bennett-motion"}, {"name": "m-0023", "preset": "parts"}])"),
                     "error: figures[1].name: \"m-0023\" writes a file of figures[0] (\"m\")");
}

TEST(RunSpecFigureNames, FiguresThatWriteDistinctFilesAreAccepted) {
  const auto spec = [](const std::string& figures) {
    return spec::parse_json("{" + kTask + R"(, "figures": [)" + figures + "]}", "spec");
  };
  // The same stem in two formats, and a still named past a sequence's last frame.
  EXPECT_EQ(spec::parse_run_spec(spec(R"({"name": "a", "preset": "parts"}, {"name": "a", "preset": "parts", "format": "svg"})"))
                .job.figures.size(), 2u);
  EXPECT_EQ(spec::parse_run_spec(spec(R"({"name": "m", "preset": "bennett-motion", "frames": 2}, {"name": "m-0002", "preset": "parts"})"))
                .job.figures.size(), 2u);
  EXPECT_THROW(spec::parse_run_spec(spec(R"({"name": "m", "preset": "bennett-motion", "frames": 3}, {"name": "m-0002", "preset": "parts"})")),
               core::InputError);
}

// A tiny scale makes the model too small for the default wall: the key the user set is named.
TEST_F(CliHostileInputs, ATinyScaleIsBlamedOnScaleNotOnTheDefaultItDefeats) {
  expect_run_refused(run_spec(kTask + R"(, "scale_mm": 1e-9)"),
                     "error: scale_mm: 1e-09 mm a unit makes the model 4.45e-09 mm across, too small for thickness_mm "
                     "(1.2 mm by default): at most a quarter of its size");
  // Set by the user, the wall itself is named.
  expect_run_refused(run_spec(kTask + R"(, "scale_mm": 1e-9, "thickness_mm": 1e-3)"), "error: thickness_mm: 0.001 mm on a model");
  expect_run_refused(run_spec(kTask + R"(, "scale_mm": 0.01, "thickness_mm": 0.005)"),
                     "error: scale_mm: 0.01 mm a unit makes the model 0.0445 mm across, too small for clearance_mm (0.3 mm by default)");
}

}  // namespace
}  // namespace screwmesh::test
