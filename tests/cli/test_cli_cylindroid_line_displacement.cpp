// screwmesh cylindroid {"line_displacement": ...}: Ramahi-Tokad Example 1 through the executable,
// the contract's output shape, sampled generators, and refused inputs.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cmath>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "cli_runner.h"

namespace screwmesh::test {
namespace {

using nlohmann::json;
using V = Eigen::Vector3d;

V vec(const json& j) { return {j[0].get<double>(), j[1].get<double>(), j[2].get<double>()}; }

const double kS = std::sqrt(3.0) / 2.0;

json example1() {
  return {{"line_displacement",
           {{"g1", {0, kS, 0.5}}, {"v1", {8, 2 * kS, 1}}, {"g2", {0, -kS, 0.5}}, {"v2", {-8, -4 * kS, 2}}}}};
}

TEST(CliCylindroidLineDisplacement, Example1) {
  const auto r = run_cli("cylindroid -", example1().dump());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const json j = json::parse(r.out);
  EXPECT_EQ(j["kind"], "cylindroid");
  EXPECT_NEAR(j["d"].get<double>(), 8.0, 1e-13);
  EXPECT_NEAR(j["h"].get<double>(), 2.0, 1e-13);
  EXPECT_NEAR(j["beta_deg"].get<double>(), 60.0, 1e-12);
  // Example 1 is in Sticher's frame: the nodal line is the y axis, the ends at Y1, Y2.
  EXPECT_LE((vec(j["nodal_line"]["direction"]) - V(0, 1, 0)).norm(), 1e-15);
  EXPECT_LE((vec(j["nodal_line"]["point"]) - V(0, -1.010363, 0)).norm(), 5e-7);
  EXPECT_LE((vec(j["ends"][0]) - V(0, -3.324270200567649, 0)).norm(), 1e-13);
  EXPECT_LE((vec(j["ends"][1]) - V(0, 1.303544258403959, 0)).norm(), 1e-13);
  EXPECT_NEAR(j["ends_y"][0].get<double>(), -3.324270200567649, 1e-13);
  // Principal axes: the central generators, largest Parkin pitch first, perpendicular, through
  // the centre, with slopes 32.031220 and −0.031220 in the x-z plane.
  const json& ax = j["principal_axes"];
  EXPECT_DOUBLE_EQ(ax[0]["pitch"].get<double>(), j["pitch_max"].get<double>());
  EXPECT_DOUBLE_EQ(ax[1]["pitch"].get<double>(), j["pitch_min"].get<double>());
  EXPECT_GT(j["pitch_max"].get<double>(), j["pitch_min"].get<double>());
  const V n0 = vec(ax[0]["direction"]), n1 = vec(ax[1]["direction"]);
  EXPECT_NEAR(n0.dot(n1), 0.0, 1e-15);
  EXPECT_NEAR(n0.z() / n0.x(), 32.031220, 5e-6);
  EXPECT_NEAR(n1.z() / n1.x(), -0.031220, 5e-7);
  EXPECT_LE((vec(ax[0]["point"]) - vec(j["nodal_line"]["point"])).norm(), 1e-13);
  // pitch_max − pitch_min is the length of the cylindroid, Y2 − Y1.
  EXPECT_NEAR(j["pitch_max"].get<double>() - j["pitch_min"].get<double>(),
              1.303544258403959 + 3.324270200567649, 1e-12);
  // Basis screws of eq. (34), Parkin pitch with R4 = 0.
  const json& a0 = j["basis"]["alpha_0"];
  const json& api = j["basis"]["alpha_pi"];
  EXPECT_LE((vec(a0["direction"]) - V(1, 0, 0)).norm(), 1e-15);
  EXPECT_LE((vec(a0["point"]) - V(0, -1.154701, 0)).norm(), 5e-7);
  EXPECT_NEAR(a0["pitch"].get<double>(), -4.618802, 5e-7);
  EXPECT_LE((vec(api["direction"]) - V(0, 0, 1)).norm(), 1e-15);
  EXPECT_LE((vec(api["point"]) - V(0, -0.866025, 0)).norm(), 5e-7);
  EXPECT_NEAR(api["pitch"].get<double>(), 0.0, 1e-15);
  EXPECT_FALSE(j.contains("generators"));
}

TEST(CliCylindroidLineDisplacement, RequestedGenerators) {
  json in = example1();
  in["alphas"] = {0, 180, -90, 2.061057 * 180 / M_PI};  // α3 of Example 2
  const auto r = run_cli("cylindroid -", in.dump());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const json g = json::parse(r.out)["generators"];
  ASSERT_EQ(g.size(), 4u);
  EXPECT_NEAR(g[0]["alpha_deg"].get<double>(), 0.0, 0);
  EXPECT_NEAR(g[0]["angle_deg"].get<double>(), 120.0, 1e-12);   // θ(α=0) = 2β
  EXPECT_NEAR(g[0]["translation"].get<double>(), -16.0, 1e-13);  // λ = −2d
  EXPECT_NEAR(g[0]["pitch"].get<double>(), -4.618802, 5e-7);
  EXPECT_NEAR(g[1]["angle_deg"].get<double>(), 180.0, 1e-12);   // the limiting half turn
  EXPECT_NEAR(g[1]["pitch"].get<double>(), 0.0, 1e-15);
  EXPECT_LE((vec(g[1]["direction"]) - V(0, 0, 1)).norm(), 1e-15);
  EXPECT_LE((vec(g[1]["nodal_point"]) - V(0, -0.866025, 0)).norm(), 5e-7);
  EXPECT_NEAR(g[3]["translation"].get<double>(), -6.487926, 1e-5);
  EXPECT_NEAR(g[3]["angle_deg"].get<double>(), 2.621381 * 180 / M_PI, 1e-3);
  EXPECT_LE((vec(g[3]["point"]) - V(0, -2.816754, 0)).norm(), 1e-5);
}

TEST(CliCylindroidLineDisplacement, SampledGeneratorsInAWorldFrame) {
  // Example 1 moved by a rotation about z and a translation: the numbers move with it.
  const double c = std::cos(0.7), s = std::sin(0.7);
  Eigen::Matrix3d rot;
  rot << c, -s, 0, s, c, 0, 0, 0, 1;
  const V t(1, -2, 3);
  auto mv = [&](const V& p) { return rot * p + t; };
  auto arr = [](const V& v) { return json::array({v.x(), v.y(), v.z()}); };
  json in = {{"line_displacement",
              {{"g1", arr(rot * V(0, kS, 0.5))}, {"v1", arr(mv(V(8, 2 * kS, 1)))},
               {"g2", arr(rot * V(0, -kS, 0.5))}, {"v2", arr(mv(V(-8, -4 * kS, 2)))}}},
             {"samples", 8}};
  const auto r = run_cli("cylindroid -", in.dump());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const json j = json::parse(r.out);
  EXPECT_LE((vec(j["ends"][0]) - mv(V(0, -3.324270200567649, 0))).norm(), 1e-12);
  EXPECT_LE((vec(j["nodal_line"]["direction"]) - rot * V(0, 1, 0)).norm(), 1e-15);
  EXPECT_LE((vec(j["basis"]["alpha_0"]["direction"]) - rot * V(1, 0, 0)).norm(), 1e-15);
  EXPECT_NEAR(j["sticher_frame"][0][3].get<double>(), 1.0, 1e-13);
  const json& g = j["generators"];
  ASSERT_EQ(g.size(), 8u);
  for (std::size_t k = 0; k < 8; ++k) {
    EXPECT_NEAR(g[k]["alpha_deg"].get<double>(), -180.0 + 45.0 * k, 1e-12);
    // the point is the foot from the origin, the nodal point on the nodal line
    const V n = vec(g[k]["direction"]), p = vec(g[k]["point"]), q = vec(g[k]["nodal_point"]);
    EXPECT_NEAR(p.dot(n), 0.0, 1e-12);
    EXPECT_LE((q - p).cross(n).norm(), 1e-12);
    EXPECT_NEAR((q - vec(j["nodal_line"]["point"])).cross(vec(j["nodal_line"]["direction"])).norm(), 0.0, 1e-12);
  }
}

TEST(CliCylindroidLineDisplacement, AntiparallelIsAPencil) {
  const auto r = run_cli("cylindroid -", R"({"line_displacement": {"g1": [0,0,1], "v1": [1,0,0],
                                              "g2": [0,0,-1], "v2": [-1,0,2]}})");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const json j = json::parse(r.out);
  EXPECT_EQ(j["kind"], "pencil");
  EXPECT_NEAR(j["beta_deg"].get<double>(), 90.0, 1e-13);
  EXPECT_LE((vec(j["nodal_line"]["point"]) - V(0, 0, 1)).norm(), 1e-15);  // the midpoint of v1 v2
  EXPECT_NEAR(j["pitch_max"].get<double>(), 0.0, 1e-15);
  EXPECT_TRUE(j.contains("note"));
}

TEST(CliCylindroidLineDisplacement, SampleFileRuns) {
  const auto r = run_cli(std::string("cylindroid ") + SCREWMESH_SOURCE_DIR + "/samples/cylindroid_ramahi_tokad_example1.json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const json j = json::parse(r.out);
  EXPECT_NEAR(j["ends_y"][1].get<double>(), 1.303544258403959, 1e-13);
  EXPECT_EQ(j["generators"].size(), 5u);
}

// Ramahi-Tokad Example 2 (eqs. 36-37): e1 = 1, e2 = 4, μ1 = 5, μ2 = 6.5 on Example 1's cylindroid;
// the digits are docs/conventions.md's verified ones (the paper prints five or six of them).
TEST(CliCylindroidLineDisplacement, Example2SampleCombinesTwoGenerators) {
  const auto r = run_cli(std::string("cylindroid ") + SCREWMESH_SOURCE_DIR + "/samples/cylindroid_ramahi_tokad_example2.json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const json c = json::parse(r.out)["combination"];
  EXPECT_NEAR(c["alphas_deg"][0].get<double>() * M_PI / 180, 1.427449, 5e-7);
  EXPECT_NEAR(c["alphas_deg"][1].get<double>() * M_PI / 180, 2.579523, 5e-7);
  EXPECT_NEAR(c["slope"].get<double>(), 1.925162, 5e-7);
  EXPECT_NEAR(c["alpha_deg"].get<double>() * M_PI / 180, 2.061057, 5e-7);
  EXPECT_NEAR(c["normalising_factor"].get<double>(), 0.460959, 5e-7);
  EXPECT_LE((vec(c["direction"]) - 0.460959 * V(1, 0, 1.925162)).norm(), 1e-6);
  EXPECT_LE((vec(c["point"]) - V(0, -2.816754, 0)).norm(), 5e-7);
  EXPECT_NEAR(c["translation"].get<double>(), -6.487926, 5e-7);
  EXPECT_NEAR(c["pitch"].get<double>(), -0.863332, 5e-7);
  EXPECT_NEAR(c["angle_deg"].get<double>() * M_PI / 180, 2.621381, 5e-7);
  EXPECT_NEAR(c["angle_from_pitch_deg"].get<double>(), c["angle_deg"].get<double>(), 1e-9);
  // The same generators by their α, and independent of R4 (eq. 33 with pitch Parkin + R4).
  json in = json::parse(slurp(std::string(SCREWMESH_SOURCE_DIR) + "/samples/cylindroid_ramahi_tokad_example2.json"));
  in["combine"] = {{"alphas", c["alphas_deg"]}, {"mu", {5, 6.5}}, {"r4", 3.0}};
  const auto r4 = run_cli("cylindroid -", in.dump());
  ASSERT_EQ(r4.exit_code, 0) << r4.err;
  const json d = json::parse(r4.out)["combination"];
  EXPECT_NEAR(d["translation"].get<double>(), -6.487926, 5e-7);
  EXPECT_NEAR(d["angle_deg"].get<double>(), c["angle_deg"].get<double>(), 1e-9);
  EXPECT_NEAR(d["pitch"].get<double>(), -0.863332 + 3.0, 5e-7);
}

struct BadCase { const char* input; const char* expect; };

class CliCylindroidLineDisplacementBad : public ::testing::TestWithParam<BadCase> {};

TEST_P(CliCylindroidLineDisplacementBad, ExitsTwoNamingTheField) {
  const auto r = run_cli("cylindroid -", GetParam().input);
  expect_input_error(r, GetParam().expect);
}

#define LD(G1, V1, G2, V2) R"({"line_displacement": {"g1": )" G1 R"(, "v1": )" V1 R"(, "g2": )" G2 R"(, "v2": )" V2 "}"
INSTANTIATE_TEST_SUITE_P(
    Inputs, CliCylindroidLineDisplacementBad,
    ::testing::Values(
        BadCase{LD("[0,0,2]", "[0,0,0]", "[0,1,0]", "[1,0,0]") "}", "line_displacement.g1: direction is not unit"},
        BadCase{LD("[0,0,1]", "[0,0,0]", "[0,0,0]", "[1,0,0]") "}", "line_displacement.g2: zero vector"},
        BadCase{LD("[0,0,1]", "[0,0,0]", "[0,0,1]", "[1,0,0]") "}", "line_displacement.g2: g2 is parallel to g1"},
        BadCase{LD("[0,0,1]", "[0,0,0]", "[0,0,1]", "[0,0,3]") "}", "line_displacement.g2: g2 is parallel to g1"},
        BadCase{LD("[0,0,1]", "[1,2,3]", "[0,0,1]", "[1,2,3]") "}", "line_displacement.v2: v2 = v1 and g2 = g1"},
        BadCase{LD("[0,0,1]", "[0,\"a\",0]", "[0,1,0]", "[1,0,0]") "}", "line_displacement.v1[1]: expected a number"},
        BadCase{LD("[0,0,1]", "[0,0]", "[0,1,0]", "[1,0,0]") "}", "line_displacement.v1: expected [x, y, z]"},
        BadCase{R"({"line_displacement": {"g1": [0,0,1], "v1": [0,0,0], "g2": [0,1,0]}})", "line_displacement.v2: missing"},
        BadCase{R"({"line_displacement": {"g1": [0,0,1], "v1": [0,0,0], "g2": [0,1,0], "v2": [1,0,0], "vv2": 1}})",
                "line_displacement.vv2: unknown key (did you mean \"v2\"?)"},
        BadCase{R"({"line_displacment": {}})", "did you mean \"line_displacement\"?"},
        BadCase{LD("[0,0,1]", "[0,0,0]", "[0,1,0]", "[1,0,0]") R"(, "alphas": [0, 181]})", "alphas[1]: outside"},
        BadCase{LD("[0,0,1]", "[0,0,0]", "[0,1,0]", "[1,0,0]") R"(, "samples": 0})", "samples: expected an integer"},
        BadCase{LD("[0,0,1]", "[0,0,0]", "[0,1,0]", "[1,0,0]") R"(, "samples": 2.5})", "samples: expected an integer"},
        BadCase{LD("[0,0,1]", "[0,0,0]", "[0,1,0]", "[1,0,0]") R"(, "samples": 4, "alphas": [1]})", "samples: give either"},
        BadCase{LD("[0,0,1]", "[0,0,0]", "[0,1,0]", "[1,0,0]") R"(, "combine": {"mu": [1, 2]}})", "combine: give the two generators"},
        BadCase{LD("[0,0,1]", "[0,0,0]", "[0,1,0]", "[1,0,0]") R"(, "combine": {"slopes": [1, 2]}})", "combine.mu: missing"},
        BadCase{LD("[0,0,1]", "[0,0,0]", "[0,1,0]", "[1,0,0]") R"(, "combine": {"slopes": [1], "mu": [1, 2]}})", "combine.slopes: expected an array of two"},
        BadCase{LD("[0,0,1]", "[0,0,0]", "[0,1,0]", "[1,0,0]") R"(, "combine": {"alphas": [0, 190], "mu": [1, 2]}})", "combine.alphas[1]: outside"},
        BadCase{LD("[0,0,1]", "[0,0,0]", "[0,1,0]", "[1,0,0]") R"(, "combine": {"slopes": [1, 2], "mu": [0, 0]}})", "combine.mu: "},
        BadCase{LD("[0,0,1]", "[0,0,0]", "[0,1,0]", "[1,0,0]") R"(, "combine": {"slopes": [1, 2], "mu": [1, 2], "r5": 0}})", "did you mean \"r4\"?"}),
    [](const ::testing::TestParamInfo<BadCase>& info) { return "case" + std::to_string(info.index); });
#undef LD

}  // namespace
}  // namespace screwmesh::test
