#pragma once
// OutputFolderTest: a scratch directory with small run specs, for the tests of docs/cli.md, "The
// output folder" (tests/cli/test_output_folder*.cpp).
#include <filesystem>
#include <fstream>
#include <string>

#include "cli_runner.h"
#include "run_process.h"
#include "scratch_dir.h"

namespace screwmesh::test {

// A tetrahedron as STL from a two-screw task: the smallest run there is (well under a second).
inline std::string small_spec(const std::string& formats = R"("stl")", const std::string& figures = "[]") {
  return R"({"formats": [)" + formats + R"(], "solids": ["tetrahedron"], "figures": )" + figures +
         R"(, "task": {"relative_screws": [
  {"direction": [0, 0, 1], "point": [0, 0, 0], "angle_deg": 40, "translation": 0.8},
  {"direction": [0.5, 0, 0.8660254037844386], "point": [0, 1, 0], "angle_deg": 70, "translation": 0.6}]}})";
}
// One figure of the parts: 120×90 is quick; the medium one takes a second or two (a run that
// something happens beside), the slow one several (to be signalled).
inline const std::string kSmallFigure = R"([{"name": "parts", "preset": "parts", "width": 120, "height": 90}])";
inline const std::string kMediumFigure =
    R"([{"name": "m", "preset": "parts", "width": 1280, "height": 960, "samples": 40}])";
inline const std::string kSlowFigure =
    R"([{"name": "slow", "preset": "parts", "width": 1600, "height": 1200, "samples": 64}])";
// A spec refused at once (exit 2), after DIR was locked and put right.
inline const std::string kBadSpec = R"({"task": {"relative_screws": []}, "formts": ["stl"]})";

class OutputFolderTest : public ScratchDir {
 protected:
  std::filesystem::path write(const std::string& name, const std::string& text) {
    const std::filesystem::path p = dir / name;
    std::filesystem::create_directories(p.parent_path());
    std::ofstream(p) << text;
    return p;
  }
  static std::string q(const std::filesystem::path& p) { return std::string("'").append(p.string()).append("'"); }
  // `screwmesh run SPECS --out OUT` (paths quoted for the shell), prefixed by `pre` (e.g. ulimit).
  CliResult run(const std::string& specs, const std::filesystem::path& out, const std::string& pre = "") {
    return run_cli_prefixed(pre, "run " + specs + " --out " + q(out));
  }
  // As run_cli, with a shell prefix before the executable (`ulimit -f 8;`, `VAR=1`, `setpriv …`).
  static CliResult run_cli_prefixed(const std::string& pre, const std::string& args) {
    if (pre.empty()) return run_cli(args);
    const auto logs = std::filesystem::temp_directory_path() / ("screwmesh-pre-" + std::to_string(::getpid()));
    const std::string cmd = "(" + pre + " " + SCREWMESH_EXE + " " + args + ") < /dev/null > " + logs.string() +
                            ".out 2> " + logs.string() + ".err";
    const int status = std::system(cmd.c_str());
    CliResult r{WIFEXITED(status) ? WEXITSTATUS(status) : -1, slurp(logs.string() + ".out"), slurp(logs.string() + ".err")};
    std::filesystem::remove(logs.string() + ".out");
    std::filesystem::remove(logs.string() + ".err");
    return r;
  }
  // A finished earlier output of `spec` in out (asserts that it was written).
  void earlier_output(const std::filesystem::path& out, const std::string& spec) {
    const auto r = run(q(write("earlier.json", spec)), out);
    ASSERT_EQ(r.exit_code, 0) << r.err;
  }
};

// Expects a one-line fault (exit `code`) whose message contains `names`.
inline void expect_fault(const CliResult& r, int code, const std::string& names) {
  EXPECT_EQ(r.exit_code, code) << r.err;
  EXPECT_EQ(r.err.rfind("screwmesh: error: ", 0), 0u) << r.err;
  EXPECT_NE(r.err.find(names), std::string::npos) << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
}

}  // namespace screwmesh::test
