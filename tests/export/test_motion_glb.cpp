// write_motion_glb: parts and their keyed motion as one animated glb — laid out as write_mesh's
// glb (metres, a root node turning +Z up to +Y up and placing the cycle on the ground over the
// origin, one node per part), one animation whose
// channels share their key times, quaternions that never flip sign from key to key, the same bytes
// from the same input, and nothing the Khronos validator reports.
#include <cmath>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "export_fixture.h"
#include "glb_file.h"
#include "gltf_validator.h"
#include "screwmesh/core/error.h"
#include "screwmesh/export/import_mesh.h"
#include "screwmesh/export/write_mesh.h"
#include "screwmesh/export/write_motion_glb.h"

namespace screwmesh::test {
namespace {

namespace fs = std::filesystem;
using geom::RigidTransform;

constexpr double kPi = 3.14159265358979323846;

// Over θ = 0…360° in 1° steps, 60° a second: the cube turns a full turn about a skew line, the
// icosphere slides and turns a quarter turn about x, the torus stays. Key 0 is the stored pose.
export_::PartsMotion three_part_motion() {
  export_::PartsMotion m;
  const geom::Line skew = geom::Line::from_point_direction(Vec3(1, 2, 3), Vec3(0, 0.6, 0.8));
  const geom::Line x_axis = geom::Line::from_point_direction(Vec3(20, 3, -1), Vec3(1, 0, 0));
  for (int deg = 0; deg <= 360; ++deg) {
    const double theta = deg * kPi / 180;
    m.times_s.push_back(deg / 60.0);
    m.poses.push_back({RigidTransform::rotation_about(skew, theta),
                       RigidTransform::translation_along(Vec3(1, 0, 0), deg / 10.0) *
                           RigidTransform::rotation_about(x_axis, theta / 4),
                       RigidTransform::identity()});
  }
  return m;
}

class MotionGlb : public ScratchDir {
 protected:
  fs::path write(const export_::PartsMotion& m, const std::string& name = "motion.glb") {
    core::AtomicOutput out;
    triangles = export_::write_motion_glb(parts, m, "cycle", dir / name, out);
    out.commit();
    return dir / name;
  }
  std::vector<core::Part> parts = three_parts();
  std::size_t triangles = 0;
};

TEST_F(MotionGlb, TheValidatorFindsNothing) { expect_gltf_valid({write(three_part_motion())}); }

TEST_F(MotionGlb, ARootTurnsZUpToYUpOverOneNodeMeshAndColourPerPart) {
  const GlbFile g = read_glb_file(write(three_part_motion()));
  std::size_t expected = 0;
  for (const auto& p : parts) expected += p.mesh.triangle_count();
  EXPECT_EQ(triangles, expected);
  const int root = g.node("motion");  // the file's stem
  ASSERT_GE(root, 0);
  EXPECT_EQ(g.doc["scenes"][0]["nodes"], nlohmann::json::array({root}));
  const auto& r = g.doc["nodes"][root]["rotation"];
  EXPECT_DOUBLE_EQ(r[0].get<double>(), -std::sqrt(0.5));
  EXPECT_DOUBLE_EQ(r[3].get<double>(), std::sqrt(0.5));
  EXPECT_EQ(r[1], 0);
  EXPECT_EQ(r[2], 0);
  ASSERT_EQ(g.doc["nodes"][root]["children"].size(), parts.size());
  for (std::size_t i = 0; i < parts.size(); ++i) {
    SCOPED_TRACE(parts[i].name);
    const int n = g.node(parts[i].name);
    ASSERT_GE(n, 0);
    EXPECT_EQ(g.doc["nodes"][root]["children"][i], n);
    const auto& mesh = g.doc["meshes"][g.doc["nodes"][n]["mesh"].get<std::size_t>()];
    const auto& material = g.doc["materials"][mesh["primitives"][0]["material"].get<std::size_t>()];
    for (int k = 0; k < 3; ++k)
      EXPECT_EQ(material["pbrMetallicRoughness"]["baseColorFactor"][k].get<double>(), parts[i].color[k]);
  }
  EXPECT_FALSE(g.doc.contains("extensionsUsed"));
}

// The root's translation (glTF axes, metres) as the shift it makes in the model's axes, in mm:
// (x, y, z) ↦ (x, z, −y) undone.
Vec3 root_shift_mm(const GlbFile& g) {
  const auto& t = g.doc["nodes"][g.node("motion")]["translation"];
  return 1000.0 * Vec3(t[0].get<double>(), -t[2].get<double>(), t[1].get<double>());
}

// With key 0 at the stored pose, a part of motion.glb reads back as its own glb does, moved by the
// root's translation (the placement of the cycle).
TEST_F(MotionGlb, AtAnIdentityKeyZeroEveryPartLiesOnItsOwnGlbMovedByTheRoot) {
  const fs::path motion = write(three_part_motion());
  const fs::path own = dir / "parts.glb";
  export_::write_mesh(parts, own, export_::MeshFormat::glb);
  const Vec3 shift = root_shift_mm(read_glb_file(motion));
  const auto a = export_::import_parts(motion), b = export_::import_parts(own);
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].name, b[i].name);
    ASSERT_EQ(a[i].mesh.vertices.size(), b[i].mesh.vertices.size()) << a[i].name;
    for (std::size_t v = 0; v < a[i].mesh.vertices.size(); ++v)
      ASSERT_LT((a[i].mesh.vertices[v] - b[i].mesh.vertices[v] - shift).norm(), 1e-3) << a[i].name;  // float metres
    EXPECT_EQ(a[i].mesh.triangles, b[i].mesh.triangles) << a[i].name;
  }
}

// Issue 27: the linkage straddled the ground (z −27 … +31 mm) off the origin. Over every key, the
// lowest point is on the ground and the middle of the extent in x and y over the origin.
TEST_F(MotionGlb, TheCyclesLowestPointIsOnTheGroundAndItsMiddleOverTheOrigin) {
  const export_::PartsMotion m = three_part_motion();
  const Vec3 shift = root_shift_mm(read_glb_file(write(m)));
  EXPECT_GT(shift.norm(), 10.0);  // the fixture's parts are far from placed
  Vec3 lo = Vec3::Constant(INFINITY), hi = Vec3::Constant(-INFINITY);
  for (const auto& key : m.poses)
    for (std::size_t i = 0; i < parts.size(); ++i)
      for (const Vec3& v : parts[i].mesh.vertices) {
        const Vec3 p = key[i].apply_point(v) + shift;
        lo = lo.cwiseMin(p);
        hi = hi.cwiseMax(p);
      }
  EXPECT_NEAR(lo.z(), 0.0, 1e-4);
  EXPECT_NEAR(lo.x() + hi.x(), 0.0, 1e-4);
  EXPECT_NEAR(lo.y() + hi.y(), 0.0, 1e-4);
}

// A reader that does not play the animation shows key 0 (the nodes' own translation and rotation).
TEST_F(MotionGlb, ThePartNodesStandAtKeyZero) {
  export_::PartsMotion m = three_part_motion();
  m.poses.erase(m.poses.begin(), m.poses.begin() + 100);
  m.times_s.erase(m.times_s.begin(), m.times_s.begin() + 100);
  const fs::path file = write(m);
  const Vec3 shift = root_shift_mm(read_glb_file(file));
  const auto read = export_::import_parts(file);
  ASSERT_EQ(read.size(), parts.size());
  for (std::size_t i = 0; i < parts.size(); ++i) {
    ASSERT_EQ(read[i].mesh.vertices.size(), parts[i].mesh.vertices.size()) << parts[i].name;
    // The reader may reorder vertices (it welds): each read vertex is some posed vertex.
    for (const Vec3& r : read[i].mesh.vertices) {
      double nearest = INFINITY;
      for (const Vec3& v : parts[i].mesh.vertices) nearest = std::min(nearest, (r - m.poses[0][i].apply_point(v) - shift).norm());
      ASSERT_LT(nearest, 1e-4) << parts[i].name;  // mm: float rounding of metres
    }
  }
}

TEST_F(MotionGlb, EveryChannelKeysThePosesOverTheSameTimesWithoutASignFlip) {
  const export_::PartsMotion m = three_part_motion();
  const GlbFile g = read_glb_file(write(m));
  ASSERT_EQ(g.doc["animations"].size(), 1u);
  const auto& a = g.doc["animations"][0];
  EXPECT_EQ(a["name"], "cycle");
  ASSERT_EQ(a["channels"].size(), 2 * parts.size());
  const std::size_t input = a["samplers"][0]["input"];
  const std::vector<float> times = g.floats(input);
  ASSERT_EQ(times.size(), m.times_s.size());
  for (std::size_t k = 0; k < times.size(); ++k) EXPECT_EQ(times[k], float(m.times_s[k]));
  for (const auto& channel : a["channels"]) {
    const auto& sampler = a["samplers"][channel["sampler"].get<std::size_t>()];
    EXPECT_EQ(sampler["input"], input);
    EXPECT_EQ(sampler["interpolation"], "LINEAR");
    const std::size_t i = channel["target"]["node"].get<std::size_t>() - 1;  // nodes: root, then the parts
    ASSERT_LT(i, parts.size());
    EXPECT_EQ(g.doc["nodes"][i + 1]["name"], parts[i].name);
    const std::vector<float> v = g.floats(sampler["output"]);
    if (channel["target"]["path"] == "translation") {
      ASSERT_EQ(v.size(), 3 * times.size());
      for (std::size_t k = 0; k < times.size(); ++k)
        for (int c = 0; c < 3; ++c) EXPECT_NEAR(v[3 * k + c], 1e-3 * m.poses[k][i].translation[c], 1e-8);  // m, as a float
      continue;
    }
    ASSERT_EQ(channel["target"]["path"], "rotation");
    ASSERT_EQ(v.size(), 4 * times.size());
    for (std::size_t k = 0; k < times.size(); ++k) {
      const Eigen::Quaterniond q(v[4 * k + 3], v[4 * k], v[4 * k + 1], v[4 * k + 2]);
      EXPECT_NEAR(q.norm(), 1.0, 1e-6);
      EXPECT_LT((q.toRotationMatrix() - m.poses[k][i].rotation).cwiseAbs().maxCoeff(), 1e-6) << "key " << k;
      if (k == 0) continue;
      const Eigen::Quaterniond p(v[4 * k - 1], v[4 * k - 4], v[4 * k - 3], v[4 * k - 2]);
      EXPECT_GT(q.dot(p), 0.0) << parts[i].name << " key " << k;  // no flip: interpolation turns 1°, not 359°
    }
    // The cube's full turn ends on the other sign of its first quaternion: the sign was carried.
    if (i == 0) {
      EXPECT_NEAR(v[4 * (times.size() - 1) + 3], -v[3], 1e-6);
    }
  }
}

TEST_F(MotionGlb, TheSameInputWritesTheSameBytes) {
  fs::create_directories(dir / "a");
  fs::create_directories(dir / "b");
  const std::string a = slurp(write(three_part_motion(), "a/motion.glb"));
  const std::string b = slurp(write(three_part_motion(), "b/motion.glb"));
  ASSERT_FALSE(a.empty());
  EXPECT_TRUE(a == b);
}

TEST_F(MotionGlb, RefusesKeysThatDoNotMatchAndLeavesNoFile) {
  struct Case {
    std::string expect;
    std::function<void(export_::PartsMotion&)> spoil;
  };
  const std::vector<Case> cases = {
      {"no key", [](auto& m) { m.times_s.clear(), m.poses.clear(); }},
      {"361 key times but 360 keys of poses", [](auto& m) { m.poses.pop_back(); }},
      {"key 3 has 2 poses for 3 parts", [](auto& m) { m.poses[3].pop_back(); }},
      {"key 5: time does not increase", [](auto& m) { m.times_s[5] = m.times_s[4]; }},
      {"key 7: time is not finite", [](auto& m) { m.times_s[7] = NAN; }},
      {"key 9, part 'torus': pose is not a rotation", [](auto& m) { m.poses[9][2].rotation(0, 0) = 2; }},
      {"key 2, part 'cube-1': pose is not finite", [](auto& m) { m.poses[2][0].translation.x() = INFINITY; }},
  };
  for (const Case& c : cases) {
    export_::PartsMotion m = three_part_motion();
    c.spoil(m);
    try {
      core::AtomicOutput out;
      export_::write_motion_glb(parts, m, "cycle", dir / "motion.glb", out);
      ADD_FAILURE() << "accepted: " << c.expect;
    } catch (const core::OutputError& e) {
      EXPECT_NE(std::string(e.what()).find(c.expect), std::string::npos) << e.what();
    }
    EXPECT_TRUE(listing().empty()) << c.expect;
  }
}

}  // namespace
}  // namespace screwmesh::test
