// screwmesh screw through the executable: output shape, exit codes and error messages.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "cli_runner.h"

namespace screwmesh::test {
namespace {

using nlohmann::json;

TEST(CliScrew, QuarterTurnWithSlide) {
  const auto r = run_cli("screw -", R"({"transform": [[0,-1,0,1],[1,0,0,-1],[0,0,1,3],[0,0,0,1]]})");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const json j = json::parse(r.out);
  EXPECT_NEAR(j["angle_deg"].get<double>(), 90.0, 1e-12);
  EXPECT_NEAR(j["translation"].get<double>(), 3.0, 1e-15);
  EXPECT_NEAR(j["pitch"].get<double>(), 3.0 / (M_PI / 2), 1e-14);
  EXPECT_NEAR(j["parkin_pitch"].get<double>(), 1.5, 1e-14);
  EXPECT_EQ(j["kind"], "screw");
  // rotating (1,-1,.) ... the axis passes through (1, 0): R c + t = c
  EXPECT_NEAR(j["point"][0].get<double>(), 1.0, 1e-14);
  EXPECT_NEAR(j["point"][1].get<double>(), 0.0, 1e-14);
}

TEST(CliScrew, FromToIsRelativeDisplacement) {
  const auto r = run_cli("screw -", R"({"from": [[1,0,0,1],[0,1,0,0],[0,0,1,0],[0,0,0,1]],
                                        "to":   [[1,0,0,1],[0,1,0,0],[0,0,1,2],[0,0,0,1]]})");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const json j = json::parse(r.out);
  EXPECT_EQ(j["kind"], "translation");
  EXPECT_TRUE(j["pitch"].is_null());
  EXPECT_NEAR(j["translation"].get<double>(), 2.0, 1e-15);
  EXPECT_NEAR(j["direction"][2].get<double>(), 1.0, 1e-15);
}

TEST(CliScrew, IdentitySaysSo) {
  const auto r = run_cli("screw -", R"({"transform": [[1,0,0,0],[0,1,0,0],[0,0,1,0],[0,0,0,1]]})");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const json j = json::parse(r.out);
  EXPECT_EQ(j["kind"], "identity");
  EXPECT_TRUE(j["direction"].is_null());
}

struct BadCase { const char* input; const char* expect; };

class CliScrewBad : public ::testing::TestWithParam<BadCase> {};

TEST_P(CliScrewBad, ExitsTwoNamingTheField) {
  const auto r = run_cli("screw -", GetParam().input);
  expect_input_error(r, GetParam().expect);
}

INSTANTIATE_TEST_SUITE_P(
    Inputs, CliScrewBad,
    ::testing::Values(
        BadCase{R"({"transform": [[1,0.1,0,0],[0,1,0,0],[0,0,1,0],[0,0,0,1]]})", "transform: rotation part is not orthonormal"},
        BadCase{R"({"transform": [[-1,0,0,0],[0,1,0,0],[0,0,1,0],[0,0,0,1]]})", "transform: rotation part has determinant"},
        BadCase{R"({"transform": [[1,0,0,0],[0,1,0,0],[0,0,1,0],[0,0,1,1]]})", "transform: last row"},
        BadCase{R"({"transform": [[1,0,0,0],[0,1,0,0],[0,0,1,1e999],[0,0,0,1]]})", "transform[2][3]: 1e999 is out of range"},
        BadCase{R"({"transform": [[1,0,0,0],[0,1,0,0],[0,0,1,"x"],[0,0,0,1]]})", "transform[2][3]: expected a number"},
        BadCase{R"({"transform": [[1,0,0],[0,1,0],[0,0,1]]})", "transform: expected a 4×4"},
        BadCase{R"({"transfrom": []})", "transfrom: unknown key (did you mean \"transform\"?)"},
        BadCase{R"({"from": [[1,0,0,0],[0,1,0,0],[0,0,1,0],[0,0,0,1]]})", "to: missing"},
        BadCase{R"({"transform": [[1,0,0,0],)", "malformed JSON"},
        BadCase{R"({"transform": [[1,0,0,NaN],[0,1,0,0],[0,0,1,0],[0,0,0,1]]})", "malformed JSON"},
        // Inf has no JSON literal; an overflowing literal of either sign is refused by range
        BadCase{R"({"transform": [[1,0,0,Infinity],[0,1,0,0],[0,0,1,0],[0,0,0,1]]})", "malformed JSON"},
        BadCase{R"({"transform": [[1,0,0,0],[0,1,0,-1e400],[0,0,1,0],[0,0,0,1]]})", "transform[1][3]: -1e400 is out of range"},
        // zero entries: a zero rotation part, a zero row, the all-zero matrix
        BadCase{R"({"transform": [[0,0,0,1],[0,0,0,2],[0,0,0,3],[0,0,0,1]]})", "transform: rotation part is not orthonormal"},
        BadCase{R"({"transform": [[1,0,0,0],[0,0,0,0],[0,0,1,0],[0,0,0,1]]})", "transform: rotation part is not orthonormal"},
        BadCase{R"({"transform": [[0,0,0,0],[0,0,0,0],[0,0,0,0],[0,0,0,0]]})", "transform: last row is not [0, 0, 0, 1]"},
        BadCase{R"({"transform": [[1,0,0,0],[0,1,0,0],[0,0,1,0],[0,0,0,0]]})", "transform: last row is not [0, 0, 0, 1]"},
        // wrong shapes, named down to the row
        BadCase{R"({"transform": [[1,0,0,0],[0,1,0],[0,0,1,0],[0,0,0,1]]})", "transform[1]: expected a row of 4 numbers"},
        BadCase{R"({"transform": [[1,0,0,0],[0,1,0,0],[0,0,1,0,0],[0,0,0,1]]})", "transform[2]: expected a row of 4 numbers"},
        BadCase{R"({"transform": [[1,0,0,0],[0,1,0,0],[0,0,1,0],[0,0,0,1],[0,0,0,1]]})", "transform: expected a 4×4"},
        BadCase{R"({"transform": [1,0,0,0, 0,1,0,0, 0,0,1,0, 0,0,0,1]})", "transform: expected a 4×4"},
        BadCase{R"({"transform": [[1,0,0,0],[0,1,0,0],[0,0,1,0],5]})", "transform[3]: expected a row of 4 numbers"},
        BadCase{R"({"transform": [[[1],0,0,0],[0,1,0,0],[0,0,1,0],[0,0,0,1]]})", "transform[0][0]: expected a number"},
        BadCase{R"({"transform": [[1,0,0,0],[0,1,0,0],[0,0,1,null],[0,0,0,1]]})", "transform[2][3]: expected a number"},
        BadCase{R"({"transform": []})", "transform: expected a 4×4"},
        BadCase{R"({"transform": 1})", "transform: expected a 4×4"},
        BadCase{R"([])", "expected a JSON object"},
        // from/to: each named, and not together with transform
        BadCase{R"({"from": [[1,0,0,0],[0,1,0,0],[0,0,1,0],[0,0,0,1]], "to": [[2,0,0,0],[0,1,0,0],[0,0,1,0],[0,0,0,1]]})", "to: rotation part is not orthonormal"},
        BadCase{R"({"from": [[1,0,0],[0,1,0],[0,0,1]], "to": [[1,0,0,0],[0,1,0,0],[0,0,1,0],[0,0,0,1]]})", "from: expected a 4×4"},
        BadCase{R"({"to": [[1,0,0,0],[0,1,0,0],[0,0,1,0],[0,0,0,1]]})", "from: missing"},
        BadCase{R"({"transform": [[1,0,0,0],[0,1,0,0],[0,0,1,0],[0,0,0,1]], "to": [[1,0,0,0],[0,1,0,0],[0,0,1,0],[0,0,0,1]]})", "transform: give either"}),
    [](const ::testing::TestParamInfo<BadCase>& info) { return "case" + std::to_string(info.index); });

TEST(CliScrew, MissingFileIsBadInput) {
  const auto r = run_cli("screw /nonexistent/input.json");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("/nonexistent/input.json"), std::string::npos);
}

TEST(Cli, VersionAndHelp) {
  EXPECT_EQ(run_cli("--version").exit_code, 0);
  const auto h = run_cli("--help");
  EXPECT_EQ(h.exit_code, 0);
  EXPECT_NE(h.out.find("screw"), std::string::npos);
}

}  // namespace
}  // namespace screwmesh::test
