// DIR/motion.glb of the default sample's run (docs/cli.md): the Khronos validator reports
// nothing; four link nodes and one animation "cycle" whose channels share their times, one key a
// degree over a full turn or the widest collision-free range of report.json; read back by the
// test itself, each pair of neighbouring links turns about one fixed axis with no slide along it,
// the input joint turns 60° a second from the range's start, no two links meet at any key, and two
// runs write the same bytes.
#include <array>
#include <cmath>
#include <fstream>
#include <set>
#include <unistd.h>

#include <Eigen/Geometry>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "cli_runner.h"
#include "glb_file.h"
#include "gltf_validator.h"
#include "screwmesh/geom/finite_screw.h"
#include "screwmesh/geom/rigid_transform.h"
#include "screwmesh/mesh/link_collisions.h"

namespace screwmesh::test {
namespace {

namespace fs = std::filesystem;
using geom::RigidTransform;
using nlohmann::json;

constexpr double kDeg = 3.14159265358979323846 / 180;

// The links' keys as the file holds them, back in the model's millimetres.
struct Keys {
  std::vector<double> times;                       // s
  std::vector<std::array<RigidTransform, 4>> pose;  // [key][link]
};

class RunMotionGlb : public ::testing::Test {
 protected:
  // The default sample without its figures (the files do not depend on them), run once for the
  // suite (ctest runs each test in a process of its own).
  static void SetUpTestSuite() {
    root = fs::temp_directory_path() / ("screwmesh-motion-glb-" + std::to_string(::getpid()));
    fs::remove_all(root);
    fs::create_directories(root);
    std::ifstream in(fs::path(SCREWMESH_SOURCE_DIR) / "samples" / "default.json");
    json spec = json::parse(in);
    spec.erase("figures");
    std::ofstream(root / "spec.json") << spec.dump();
    failure = run("a");
  }
  // Runs the spec into root/out; its standard error when it fails, else "".
  static std::string run(const std::string& out) {
    const CliResult r = run_cli("run '" + (root / "spec.json").string() + "' --out '" + (root / out).string() + "'");
    return r.exit_code == 0 ? "" : r.err + " ";
  }
  static void TearDownTestSuite() { fs::remove_all(root); }
  void SetUp() override { ASSERT_EQ(failure, "") << "screwmesh run failed"; }

  static fs::path motion_file() { return root / "a" / "motion.glb"; }
  static json report() { return json::parse(slurp(root / "a" / "report.json")); }

  // The range the keys must cover (degrees from the build pose): a full turn, or the widest free range.
  static std::array<double, 2> expected_range() {
    const json a = report()["assembly"];
    if (a["full_turn"].get<bool>()) return {0.0, 360.0};
    std::array<double, 2> widest{0, -1};
    for (const auto& r : a["collision_free_ranges_deg"])
      if (r[1].get<double>() - r[0].get<double>() > widest[1] - widest[0]) widest = {r[0], r[1]};
    return widest;
  }

  // The node of link-i+1 (fails the test when there is none).
  static int link_node(const GlbFile& g, int i) {
    const int n = g.node("link-" + std::to_string(i + 1));
    EXPECT_GE(n, 0) << "no node link-" << i + 1;
    return n;
  }

  static Keys keys(const GlbFile& g) {
    Keys k;
    const json& a = g.doc["animations"][0];
    for (const float t : g.floats(a["samplers"][0]["input"])) k.times.push_back(t);
    k.pose.resize(k.times.size());
    for (const auto& c : a["channels"]) {
      const int node = c["target"]["node"];
      int link = 0;
      while (link < 4 && link_node(g, link) != node) ++link;
      if (link == 4) continue;
      const std::vector<float> v = g.floats(a["samplers"][c["sampler"].get<std::size_t>()]["output"]);
      for (std::size_t j = 0; j < k.times.size(); ++j) {
        RigidTransform& p = k.pose[j][link];
        if (c["target"]["path"] == "translation")
          p.translation = 1000.0 * geom::Vec3(v[3 * j], v[3 * j + 1], v[3 * j + 2]);
        else
          p.rotation = Eigen::Quaterniond(v[4 * j + 3], v[4 * j], v[4 * j + 1], v[4 * j + 2]).normalized().toRotationMatrix();
      }
    }
    return k;
  }

  // Link i's mesh as stored (the build pose), in millimetres and the model's axes.
  static core::TriangleMesh link_mesh(const GlbFile& g, int i) {
    const json& primitive = g.doc["meshes"][g.doc["nodes"][link_node(g, i)]["mesh"].get<std::size_t>()]["primitives"][0];
    const std::vector<float> p = g.floats(primitive["attributes"]["POSITION"]);
    const std::vector<std::uint32_t> idx = g.indices(primitive["indices"]);
    core::TriangleMesh m;
    for (std::size_t v = 0; v + 2 < p.size(); v += 3) m.vertices.push_back(1000.0 * geom::Vec3(p[v], p[v + 1], p[v + 2]));
    for (std::size_t t = 0; t + 2 < idx.size(); t += 3) m.triangles.push_back({idx[t], idx[t + 1], idx[t + 2]});
    return m;
  }

  static fs::path root;
  static std::string failure;
};

fs::path RunMotionGlb::root;
std::string RunMotionGlb::failure;

TEST_F(RunMotionGlb, TheValidatorFindsNothing) { expect_gltf_valid({motion_file()}); }

TEST_F(RunMotionGlb, FourLinkNodesAndOneCycleKeyedOnceADegreeOverTheExpectedRange) {
  const GlbFile g = read_glb_file(motion_file());
  int with_mesh = 0;
  for (const auto& n : g.doc["nodes"]) with_mesh += n.contains("mesh");
  EXPECT_EQ(with_mesh, 4);
  for (int i = 0; i < 4; ++i) EXPECT_TRUE(g.doc["nodes"][link_node(g, i)].contains("mesh"));
  ASSERT_EQ(g.doc["animations"].size(), 1u);
  const json& a = g.doc["animations"][0];
  EXPECT_EQ(a["name"], "cycle");
  // Every link node's translation and rotation, all over one input accessor: the same times.
  std::set<std::pair<int, std::string>> targets;
  for (const auto& c : a["channels"]) {
    targets.insert({c["target"]["node"].get<int>(), c["target"]["path"].get<std::string>()});
    EXPECT_EQ(a["samplers"][c["sampler"].get<std::size_t>()]["input"], a["samplers"][0]["input"]);
  }
  for (int i = 0; i < 4; ++i)
    for (const char* path : {"translation", "rotation"}) EXPECT_TRUE(targets.count({link_node(g, i), path})) << i << path;
  EXPECT_EQ(a["channels"].size(), 8u);
  const Keys k = keys(g);
  const std::array<double, 2> range = expected_range();
  ASSERT_GT(range[1], range[0]);
  const double span_deg = 60.0 * (k.times.back() - k.times.front());  // 60° of input a second
  EXPECT_EQ(k.times.front(), 0.0);
  EXPECT_NEAR(span_deg, range[1] - range[0], 1e-4);
  EXPECT_GE(double(k.times.size() - 1), range[1] - range[0] - 1e-6);  // at least one key a degree
  for (std::size_t j = 1; j < k.times.size(); ++j) EXPECT_LE(60.0 * (k.times[j] - k.times[j - 1]), 1.0 + 1e-4);
}

// T_i⁻¹ T_{i+1} is link i+1 in link i's build-pose frame; relative to key 0 it must be a turn about
// the joint the two share: one Plücker line for every key, no slide along it.
TEST_F(RunMotionGlb, NeighbouringLinksTurnAboutOneFixedAxis) {
  const Keys k = keys(read_glb_file(motion_file()));
  ASSERT_GT(k.times.size(), 10u);
  for (int i = 0; i < 4; ++i) {
    const int j = (i + 1) % 4;
    SCOPED_TRACE("links " + std::to_string(i + 1) + " and " + std::to_string(j + 1));
    const auto relative = [&](std::size_t key) { return k.pose[key][i].inverse() * k.pose[key][j]; };
    const RigidTransform q0 = relative(0);
    // The reference axis: the key of the largest turn (best conditioned).
    std::size_t ref = 0;
    double largest = 0;
    for (std::size_t key = 1; key < k.times.size(); ++key) {
      const double angle = geom::FiniteScrew::from_transform(relative(key) * q0.inverse()).angle;
      if (angle > largest) largest = angle, ref = key;
    }
    ASSERT_GT(largest, 5 * kDeg);
    const geom::Line axis = geom::FiniteScrew::from_transform(relative(ref) * q0.inverse()).axis_line();
    double worst_direction = 0, worst_moment = 0, worst_slide = 0, worst_fixed = 0;
    for (std::size_t key = 1; key < k.times.size(); ++key) {
      const geom::FiniteScrew s = geom::FiniteScrew::from_transform(relative(key) * q0.inverse());
      // Every key leaves the axis where it is (points 100 mm apart on it)...
      const geom::Vec3 foot = axis.direction.cross(axis.moment);
      for (const double along : {-50.0, 50.0}) {
        const geom::Vec3 p = foot + along * axis.direction;
        worst_fixed = std::max(worst_fixed, ((relative(key) * q0.inverse()).apply_point(p) - p).norm());
      }
      // ...and, where it turns enough for floats to place its own axis (the joint may come back
      // to its key-0 angle), that axis is the reference one.
      if (s.angle < 0.5 * kDeg) continue;
      geom::Line l = s.axis_line();
      if (l.direction.dot(axis.direction) < 0) l = {-l.direction, -l.moment};
      worst_direction = std::max(worst_direction, (l.direction - axis.direction).norm());
      worst_moment = std::max(worst_moment, (l.moment - axis.moment).norm());
      worst_slide = std::max(worst_slide, std::abs(s.translation));
    }
    EXPECT_LT(worst_direction, 2e-5);  // measured 2-7e-6 (floats; worst at the 1° keys)
    EXPECT_LT(worst_moment, 1e-3);     // mm; measured 0.7-1.1e-4
    EXPECT_LT(worst_slide, 1e-4);      // mm; measured 2-4e-6
    EXPECT_LT(worst_fixed, 1e-4);      // mm; measured 6-9e-6
  }
}

// The input joint's angle from the build pose is θ = θ_0 + 60°·t, θ_0 the range's start: one pair
// of neighbours turns by ±θ relative to the build pose at every key.
TEST_F(RunMotionGlb, TheInputJointTurnsSixtyDegreesASecondFromTheRangesStart) {
  const Keys k = keys(read_glb_file(motion_file()));
  const double theta0 = expected_range()[0];
  int matching = 0;
  for (int i = 0; i < 4; ++i) {
    const int j = (i + 1) % 4;
    const auto relative = [&](std::size_t key) { return k.pose[key][i].inverse() * k.pose[key][j]; };
    const geom::Vec3 d = geom::FiniteScrew::from_transform(relative(k.times.size() / 2)).axis;
    for (const double sign : {1.0, -1.0}) {
      double worst = 0;
      for (std::size_t key = 0; key < k.times.size(); ++key) {
        const Eigen::Quaterniond q(relative(key).rotation);
        const double phi = 2 * std::atan2(q.vec().dot(d), q.w()) / kDeg;
        worst = std::max(worst, std::abs(std::remainder(phi - sign * (theta0 + 60.0 * k.times[key]), 360.0)));
      }
      matching += worst < 1e-3;
    }
  }
  EXPECT_GE(matching, 1);  // θ1 at J1; a Bennett linkage also turns J3 by −θ1
}

TEST_F(RunMotionGlb, NoTwoLinksMeetAtAnyKey) {
  const GlbFile g = read_glb_file(motion_file());
  const Keys k = keys(g);
  std::array<core::TriangleMesh, 4> built;
  for (int i = 0; i < 4; ++i) built[i] = link_mesh(g, i);
  for (std::size_t key = 0; key < k.times.size(); ++key) {
    std::array<core::TriangleMesh, 4> posed = built;
    for (int i = 0; i < 4; ++i)
      for (geom::Vec3& v : posed[i].vertices) v = k.pose[key][i].apply_point(v);
    const auto pairs = mesh::colliding_links(posed);
    EXPECT_TRUE(pairs.empty()) << "key " << key << " (t = " << k.times[key] << " s): links " << pairs.front()[0] + 1
                               << " and " << pairs.front()[1] + 1 << " meet";
  }
}

TEST_F(RunMotionGlb, TwoRunsWriteTheSameBytes) {
  ASSERT_EQ(run("b"), "");
  const std::string a = slurp(motion_file()), b = slurp(root / "b" / "motion.glb");
  ASSERT_FALSE(a.empty());
  EXPECT_TRUE(a == b);
}

// The manifest lists it as part "motion"; read as a mesh file, it is the four links at key 0,
// apart from each other, so `check` finds it valid.
TEST_F(RunMotionGlb, TheManifestListsItAndCheckFindsItValid) {
  const json manifest = json::parse(slurp(root / "a" / "manifest.json"));
  int rows = 0;
  std::size_t link_triangles = 0;
  json row;
  for (const auto& o : manifest["outputs"]) {
    if (o["path"] == "motion.glb") rows++, row = o;
    if (o["part"].get<std::string>().starts_with("link-") && o["format"] == "glb") link_triangles += o["triangles"].get<std::size_t>();
  }
  ASSERT_EQ(rows, 1);
  EXPECT_EQ(row["part"], "motion");
  EXPECT_EQ(row["format"], "glb");
  EXPECT_EQ(row["triangles"], link_triangles);
  const CliResult r = run_cli("check '" + motion_file().string() + "'");
  EXPECT_EQ(r.exit_code, 0) << r.out << r.err;
  const json checked = json::parse(r.out);
  EXPECT_TRUE(checked["files"][0]["valid"].get<bool>()) << r.out;
  EXPECT_EQ(checked["files"][0]["triangles"], link_triangles);
}

}  // namespace
}  // namespace screwmesh::test
