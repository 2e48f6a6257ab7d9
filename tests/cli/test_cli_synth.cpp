// screwmesh synth through the executable: both samples of ch. 5, the positions form, the
// contract's output shape, and refused tasks (exit 2, one line naming the field).
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <fstream>
#include <sstream>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "cli_runner.h"

namespace screwmesh::test {
namespace {

using nlohmann::json;
using V = Eigen::Vector3d;

V vec(const json& j) { return {j[0].get<double>(), j[1].get<double>(), j[2].get<double>()}; }

std::string sample(const std::string& name) {
  std::ifstream in(std::string(SCREWMESH_SOURCE_DIR) + "/samples/" + name);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// The dyad whose Modified Yu c is positive comes first (rr_synthesis.h).
TEST(CliSynth, TsaiRothSample) {
  const auto r = run_cli("synth " + std::string(SCREWMESH_SOURCE_DIR) + "/samples/tsai_roth.json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const json j = json::parse(r.out);
  ASSERT_EQ(j["dyads"].size(), 2u);
  const json& d = j["dyads"][0];
  EXPECT_NEAR(d["modified_yu"]["a"].get<double>(), -1.220134870, 5e-10);
  EXPECT_NEAR(d["modified_yu"]["b"].get<double>(), .9271547677, 5e-10);
  EXPECT_NEAR(d["modified_yu"]["c"].get<double>(), .6453985164, 5e-10);
  EXPECT_NEAR(d["modified_yu"]["kappa_deg"].get<double>(), 3.412931041 * 180 / M_PI, 5e-8);
  // G_numer in the principal frame (docs/conventions.md: to 2.5e-9)
  EXPECT_LE((vec(d["principal"]["fixed_axis"]["direction"]) - V(.8838278702, -.1206493541, .4519867580)).cwiseAbs().maxCoeff(), 2.5e-9);
  EXPECT_LE((vec(d["principal"]["fixed_axis"]["moment"]) - V(-.5853506912, -.3598007854, 1.048569486)).cwiseAbs().maxCoeff(), 2.5e-9);
  // world axes: unit directions, moments orthogonal; the principal transform maps one onto the other
  for (const char* axis : {"fixed_axis", "moving_axis"}) {
    EXPECT_NEAR(vec(d[axis]["direction"]).norm(), 1.0, 1e-15);
    EXPECT_NEAR(vec(d[axis]["direction"]).dot(vec(d[axis]["moment"])), 0.0, 1e-15);
  }
  Eigen::Matrix4d f;
  for (int a = 0; a < 4; ++a)
    for (int b = 0; b < 4; ++b) f(a, b) = j["principal_frame"]["transform"][a][b].get<double>();
  const V g = f.topLeftCorner<3, 3>() * vec(d["principal"]["fixed_axis"]["direction"]);
  EXPECT_LE((g - vec(d["fixed_axis"]["direction"])).norm(), 1e-15);
  // the proof: position 1 is no motion, 2 and 3 are reached
  ASSERT_EQ(d["positions"].size(), 3u);
  EXPECT_EQ(d["positions"][0]["theta_deg"].get<double>(), 0.0);
  for (const auto& dy : j["dyads"])
    for (const auto& p : dy["positions"]) EXPECT_LE(p["residual"].get<double>(), 1e-14);
  EXPECT_LE(j["relative_residual"].get<double>(), 1e-14);
  for (const auto& x : d["design_residuals"]["rotation"]) EXPECT_LE(std::abs(x.get<double>()), 1e-14);
  EXPECT_NEAR(j["bennett"]["r"].get<double>(), 0.7649541536, 1e-10);
  EXPECT_NEAR(j["bennett"]["p"].get<double>(), 2.2236487496, 1e-10);
  EXPECT_NEAR(j["bennett"]["rho_deg"].get<double>(), 0.2676285290 * 180 / M_PI, 1e-8);
  EXPECT_NEAR(j["bennett"]["xi_deg"].get<double>(), 0.8768324025 * 180 / M_PI, 1e-8);
  EXPECT_NEAR(j["bennett"]["sin_rho_over_r"].get<double>(), 0.345700632, 1e-9);
  EXPECT_NEAR(j["principal_frame"]["z0"].get<double>(), 1.0807103604, 1e-10);
  EXPECT_NEAR(j["principal_frame"]["sigma_deg"].get<double>(), 1.1142826553 * 180 / M_PI, 1e-8);
}

TEST(CliSynth, SecondExampleSample) {
  const auto r = run_cli("synth -", sample("perez_gracia_example2.json"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const json j = json::parse(r.out);
  const json& d = j["dyads"][1];  // docs/conventions.md's (G, W) has c < 0
  EXPECT_LE((vec(d["principal"]["fixed_axis"]["direction"]) - V(0.9467972934, 0.3162573988, -0.0596334039)).cwiseAbs().maxCoeff(), 1e-9);
  EXPECT_LE((vec(d["principal"]["moving_axis"]["moment"]) - V(-0.3303638747, -0.8751477804, -0.295119822)).cwiseAbs().maxCoeff(), 1e-9);
  EXPECT_NEAR(j["bennett"]["r"].get<double>(), 1.845951180, 1e-9);
  EXPECT_NEAR(j["bennett"]["p"].get<double>(), 1.903605856, 1e-9);
  EXPECT_NEAR(j["bennett"]["rho_deg"].get<double>(), 0.644888867 * 180 / M_PI, 1e-7);
  EXPECT_NEAR(j["bennett"]["xi_deg"].get<double>(), 0.668595009 * 180 / M_PI, 1e-7);
}

// Three positions of a body: P1 anywhere, P_i = D_1i P1 with Tsai-Roth's D12, D13.
json tsai_roth_positions() {
  auto screw = [](const V& dir, const V& at, double deg, double t) {
    Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
    const Eigen::Matrix3d r = Eigen::AngleAxisd(deg * M_PI / 180, dir.normalized()).toRotationMatrix();
    m.topLeftCorner<3, 3>() = r;
    m.topRightCorner<3, 1>() = (Eigen::Matrix3d::Identity() - r) * at + t * dir.normalized();
    return m;
  };
  Eigen::Matrix4d p1 = Eigen::Matrix4d::Identity();
  p1.topLeftCorner<3, 3>() = Eigen::AngleAxisd(0.4, V(0, 1, 1).normalized()).toRotationMatrix();
  p1.topRightCorner<3, 1>() = V(3, -1, 2);
  const Eigen::Matrix4d p2 = screw(V(0, 0, 1), V(0, 0, 0), 40, 0.8) * p1;
  const Eigen::Matrix4d p3 = screw(V(0.5, 0, std::sqrt(0.75)), V(0, 1, 0), 70, 0.6) * p1;
  json positions = json::array();
  for (const Eigen::Matrix4d& m : {p1, p2, p3}) {
    json rows = json::array();
    for (int a = 0; a < 4; ++a) rows.push_back({m(a, 0), m(a, 1), m(a, 2), m(a, 3)});
    positions.push_back(rows);
  }
  return {{"positions", positions}};
}

TEST(CliSynth, PositionsFormGivesTheSameDyads) {
  const auto a = run_cli("synth -", tsai_roth_positions().dump());
  const auto b = run_cli("synth -", sample("tsai_roth.json"));
  ASSERT_EQ(a.exit_code, 0) << a.err;
  ASSERT_EQ(b.exit_code, 0) << b.err;
  const json ja = json::parse(a.out), jb = json::parse(b.out);
  for (int k = 0; k < 2; ++k)
    for (const char* axis : {"fixed_axis", "moving_axis"})
      for (const char* part : {"direction", "moment"})
        EXPECT_LE((vec(ja["dyads"][k][axis][part]) - vec(jb["dyads"][k][axis][part])).norm(), 1e-13);
}

struct BadCase { std::string input; const char* expect; };

class CliSynthBad : public ::testing::TestWithParam<BadCase> {};

TEST_P(CliSynthBad, ExitsTwoNamingTheField) {
  const auto r = run_cli("synth -", GetParam().input);
  expect_input_error(r, GetParam().expect);
}

json screws(double t12, const V& dir13, double angle13 = 70) {
  return {{"relative_screws",
           {{{"direction", {0, 0, 1}}, {"point", {0, 0, 0}}, {"angle_deg", 40}, {"translation", t12}},
            {{"direction", {dir13.x(), dir13.y(), dir13.z()}}, {"point", {0, 1, 0}}, {"angle_deg", angle13}, {"translation", 0.6}}}}};
}

std::string equal_positions() {
  json j = tsai_roth_positions();
  j["positions"][2] = j["positions"][0];
  return j.dump();
}

INSTANTIATE_TEST_SUITE_P(
    Inputs, CliSynthBad,
    ::testing::Values(
        BadCase{screws(0.0, V(0.5, 0, std::sqrt(0.75))).dump(), "relative_screws[0]: zero slide between positions 1 and 2"},
        BadCase{screws(0.8, V(0, 0, 1)).dump(), "relative_screws[1]: S12 and S13 are parallel"},
        BadCase{screws(0.8, V(0.5, 0, std::sqrt(0.75)), 0).dump(), "relative_screws[1]: positions 1 and 3 differ by a pure translation"},
        BadCase{equal_positions(), "positions[2]: positions 1 and 3 are the same position"},
        BadCase{R"({"relative_screws": [{"direction": [0,0,1], "point": [0,0,0], "angle_deg": 40, "translation": 0.8}]})",
                "relative_screws: expected an array of 2"},
        BadCase{R"({"positions": [[[1,0,0,0],[0,1,0,0],[0,0,1,0],[0,0,0,1]]]})", "positions: expected an array of 3"},
        BadCase{R"({"description": 3, "positions": []})", "description: expected a string"},
        BadCase{R"({"postions": []})", "postions: unknown key (did you mean \"positions\"?)"},
        BadCase{R"({})", "input: missing: give \"positions\" or \"relative_screws\""},
        BadCase{R"({"positions": [], "relative_screws": []})", "relative_screws: give \"positions\" or \"relative_screws\", not both"},
        BadCase{R"({"relative_screws": [{"direction": [0,0,2], "point": [0,0,0], "angle_deg": 40, "translation": 0.8},
                                        {"direction": [0,1,0], "point": [0,0,0], "angle_deg": 40, "translation": 0.8}]})",
                "relative_screws[0].direction: direction is not unit"}),
    [](const ::testing::TestParamInfo<BadCase>& info) { return "case" + std::to_string(info.index); });

}  // namespace
}  // namespace screwmesh::test
