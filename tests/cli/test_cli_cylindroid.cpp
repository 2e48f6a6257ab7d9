// screwmesh cylindroid {"screws": [...]}: the Tsai-Roth cylindroid through the executable, output
// shape of docs/cli.md, and refused inputs.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cmath>

#include <Eigen/Core>

#include "cli_runner.h"

namespace screwmesh::test {
namespace {

using nlohmann::json;
constexpr double kDeg = M_PI / 180.0;

Eigen::Vector3d vec(const json& j) { return {j[0].get<double>(), j[1].get<double>(), j[2].get<double>()}; }

// Perez Gracia ch. 5, Tsai-Roth: rows of the table with Parkin's pitch t / (2 tan(θ/2)).
json tsai_roth_input() {
  json s12 = {{"direction", {0, 0, 1}}, {"point", {0, 0, 0}}, {"pitch", 0.8 / (2 * std::tan(20 * kDeg))}};
  json s13 = {{"direction", {std::sin(30 * kDeg), 0, std::cos(30 * kDeg)}}, {"point", {0, 1, 0}},
              {"pitch", 0.6 / (2 * std::tan(35 * kDeg))}};
  return {{"screws", {s12, s13}}};
}

TEST(CliCylindroid, TsaiRothScrews) {
  json in = tsai_roth_input();
  in["samples"] = 6;
  const auto r = run_cli("cylindroid -", in.dump());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const json j = json::parse(r.out);
  EXPECT_NEAR(j["z0"].get<double>(), 1.0807103604, 1e-10);
  EXPECT_NEAR(j["sigma_deg"].get<double>() * kDeg, 1.1142826553, 1e-10);
  EXPECT_NEAR(j["pitch_min"].get<double>(), 0.425736, 5e-7);
  EXPECT_NEAR(j["pitch_max"].get<double>(), 2.833750, 5e-7);
  EXPECT_EQ(j["kind"], "cylindroid");
  // the nodal line: along unit(s12 × s13) = +y, centre at z0 on it
  const Eigen::Vector3d centre = vec(j["nodal_line"]["point"]), z = vec(j["nodal_line"]["direction"]);
  EXPECT_LE((z - Eigen::Vector3d(0, 1, 0)).norm(), 1e-15);
  EXPECT_LE((centre - 1.0807103604 * z).norm(), 1e-10);
  // principal axes: largest pitch first, through the centre at right angles, contract `screw`s
  const json& ax = j["principal_axes"];
  EXPECT_DOUBLE_EQ(ax[0]["pitch"].get<double>(), j["pitch_max"].get<double>());
  EXPECT_DOUBLE_EQ(ax[1]["pitch"].get<double>(), j["pitch_min"].get<double>());
  const Eigen::Vector3d y = vec(ax[0]["direction"]), x = vec(ax[1]["direction"]);
  EXPECT_NEAR(x.dot(y), 0.0, 1e-15);
  EXPECT_LE((vec(ax[0]["point"]) - centre).norm(), 1e-14);  // the foot from the origin is the centre here
  // ends: centre ∓ (P_max − P_min)/2 along the nodal line
  const double a = 0.5 * (j["pitch_max"].get<double>() - j["pitch_min"].get<double>());
  EXPECT_LE((vec(j["ends"][0]) - (centre - a * z)).norm(), 1e-14);
  EXPECT_LE((vec(j["ends"][1]) - (centre + a * z)).norm(), 1e-14);
  // principal_frame maps principal coordinates to the world: columns X (min), Y (max), Z, centre
  const json& f = j["principal_frame"];
  for (int i = 0; i < 3; ++i) {
    EXPECT_NEAR(f[i][0].get<double>(), x[i], 1e-15);
    EXPECT_NEAR(f[i][1].get<double>(), y[i], 1e-15);
    EXPECT_NEAR(f[i][2].get<double>(), z[i], 1e-15);
    EXPECT_NEAR(f[i][3].get<double>(), centre[i], 1e-15);
  }
  EXPECT_EQ(f[3], json::array({0.0, 0.0, 0.0, 1.0}));
  // sampled generators start at the minimum-pitch axis and meet the nodal line at right angles
  ASSERT_EQ(j["generators"].size(), 6u);
  EXPECT_NEAR(j["generators"][0]["pitch"].get<double>(), j["pitch_min"].get<double>(), 1e-15);
  EXPECT_NEAR(j["generators"][3]["pitch"].get<double>(), j["pitch_max"].get<double>(), 1e-14);
  for (const json& g : j["generators"]) EXPECT_NEAR(vec(g["direction"]).dot(z), 0.0, 1e-15);
}

TEST(CliCylindroid, PencilSaysSo) {
  const auto r = run_cli("cylindroid -", R"({"screws": [
      {"direction": [1,0,0], "point": [0,0,1], "pitch": 0.3},
      {"direction": [0,1,0], "point": [0,0,1], "pitch": 0.3}]})");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const json j = json::parse(r.out);
  EXPECT_EQ(j["kind"], "pencil");
  EXPECT_EQ(j["pitch_max"].get<double>(), 0.3);
  EXPECT_EQ(j["ends"][0], j["ends"][1]);
  EXPECT_TRUE(j.contains("note"));
}

struct BadCase { const char* input; const char* expect; };
class CliCylindroidBad : public ::testing::TestWithParam<BadCase> {};

TEST_P(CliCylindroidBad, ExitsTwoNamingTheField) {
  const auto r = run_cli("cylindroid -", GetParam().input);
  expect_input_error(r, GetParam().expect);
}

#define SCREW(d, p, h) "{\"direction\": " d ", \"point\": " p ", \"pitch\": " h "}"
INSTANTIATE_TEST_SUITE_P(
    Inputs, CliCylindroidBad,
    ::testing::Values(
        BadCase{"{\"screws\": [" SCREW("[0,0,1]", "[0,0,0]", "1") "," SCREW("[0,0,-1]", "[1,0,0]", "2") "]}",
                "screws[1]: axis parallel to screws[0]"},
        BadCase{"{\"screws\": [" SCREW("[0,0,1]", "[0,0,0]", "1") "," SCREW("[0,0,1]", "[0,0,5]", "1") "]}",
                "screws[1]: the same screw as screws[0]"},
        BadCase{"{\"screws\": [" SCREW("[0,0,1]", "[0,0,0]", "1") "," SCREW("[0,0,1]", "[0,0,0]", "2") "]}",
                "screws[1]: coaxial with screws[0]"},
        BadCase{"{\"screws\": [" SCREW("[0,0,2]", "[0,0,0]", "1") "," SCREW("[0,1,0]", "[0,0,0]", "2") "]}",
                "screws[0].direction: direction is not unit"},
        BadCase{"{\"screws\": [" SCREW("[0,0,0]", "[0,0,0]", "1") "," SCREW("[0,1,0]", "[0,0,0]", "2") "]}",
                "screws[0].direction: zero vector"},
        BadCase{"{\"screws\": [" SCREW("[0,0,1]", "[0,0,0]", "\"x\"") "," SCREW("[0,1,0]", "[0,0,0]", "2") "]}",
                "screws[0].pitch: expected a number"},
        BadCase{"{\"screws\": [" SCREW("[0,0,1]", "[0,0,0]", "1") "]}", "screws: expected an array of two"},
        BadCase{"{\"screws\": [" SCREW("[0,0,1]", "[0,0,0]", "1") "," SCREW("[0,1,0]", "[0,0,0]", "2") "],"
                " \"samples\": 0}", "samples: expected an integer"},
        BadCase{"{\"screws\": [" SCREW("[0,0,1]", "[0,0,0]", "1") "," SCREW("[0,1,0]", "[0,0,0]", "2") "],"
                " \"sample\": 3}", "sample: unknown key (did you mean \"samples\"?)"},
        BadCase{"{\"screws\": [{\"direction\": [0,0,1], \"point\": [0,0,0]}, {}]}", "screws[0].pitch: missing"},
        BadCase{R"({"screwz": []})", "screwz: unknown key (did you mean \"screws\"?)"},
        BadCase{R"({})", "input: missing: give \"line_displacement\" or \"screws\""},
        BadCase{R"([1, 2])", "input: expected a JSON object"}),
    [](const ::testing::TestParamInfo<BadCase>& info) { return "case" + std::to_string(info.index); });
#undef SCREW

}  // namespace
}  // namespace screwmesh::test
