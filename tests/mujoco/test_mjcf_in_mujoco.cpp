// Solid mjcf in MuJoCo 2.2 itself (issue 30): the default sample's linkage.xml loads with no
// warning; driven one turn of joint-1 in 2 s (4000 steps) the loop holds within 0.01 mm and
// 0.01°, joints 2 and 3 follow eq. 2.4 within 0.1° and no two links touch; released under gravity
// it moves as one degree of freedom with the loop held; its masses are the meshes' volumes at
// PLA's 1.24 g/cm³; and its contacts are on: pieces grown by 1 mm meet, neighbours' too.
#include <algorithm>
#include <cstdio>
#include <set>

#include <gtest/gtest.h>
#include <unistd.h>

#include "mujoco_model.h"
#include "screwmesh/export/import_mesh.h"
#include "screwmesh/mesh/mesh_validity.h"

namespace screwmesh::test {
namespace {

namespace fs = std::filesystem;
constexpr double kDeg = M_PI / 180;

void record_warning(const char* text) { mujoco_warnings().emplace_back(text); }

class MjcfInMujoco : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    written = new WrittenModel;
    written->dir = fs::temp_directory_path() / ("screwmesh-mjcf-" + std::to_string(::getpid()));
    fs::remove_all(written->dir);
    fs::create_directories(written->dir);
    pipeline::Job job;
    job.task = default_task();
    job.model.solids = {pipeline::Solid::mjcf};
    written->files = output::write_job_files(job, written->dir);
    const auto& dyads = written->files.model.report.synthesis->dyads;
    written->linkage = geom::BennettLinkage::from_dyads(dyads[0].world.fixed_axis, dyads[0].world.moving_axis,
                                                        dyads[1].world.fixed_axis, dyads[1].world.moving_axis, 1e-7);
    mju_user_warning = record_warning;
  }
  static void TearDownTestSuite() {
    fs::remove_all(written->dir);
    delete written;
  }

  // linkage.xml loaded; the error text MuJoCo gave in `error`.
  static ModelPtr load(std::string* error = nullptr) {
    char text[1000] = "";
    ModelPtr m(mj_loadXML((written->dir / "mujoco" / "linkage.xml").c_str(), nullptr, text, sizeof text));
    if (error) *error = text;
    return m;
  }
  static const export_::MjcfLinkage& mjcf() { return *written->files.model.mjcf; }
  static geom::Vec3 anchor_m() { return 1e-3 * mjcf().joint_centre[3]; }
  static geom::Vec3 axis4() { return mjcf().axes[3].direction; }
  static double qpos(const mjModel* m, const mjData* d, const char* joint) {
    return d->qpos[m->jnt_qposadr[mj_name2id(m, mjOBJ_JOINT, joint)]];
  }

  // Worst deviations over a simulation: loop residual, followers from eq. 2.4, contacts.
  struct Worst {
    double distance_m = 0, angle_rad = 0, follower_rad = 0;
    int contacts = 0;
    double q1_min = INFINITY, q1_max = -INFINITY;
  };
  static void observe(const mjModel* m, const mjData* d, Worst& w) {
    const LoopResidual r = loop_residual(m, d, anchor_m(), axis4());
    w.distance_m = std::max(w.distance_m, r.distance_m);
    w.angle_rad = std::max(w.angle_rad, r.angle_rad);
    const double q1 = qpos(m, d, "joint-1");
    const auto want = bennett_followers(written->linkage, q1);
    w.follower_rad = std::max({w.follower_rad, std::abs(std::remainder(qpos(m, d, "joint-2") - want[0], 2 * M_PI)),
                               std::abs(std::remainder(qpos(m, d, "joint-3") - want[1], 2 * M_PI))});
    w.contacts += d->ncon;
    w.q1_min = std::min(w.q1_min, q1);
    w.q1_max = std::max(w.q1_max, q1);
  }

  static WrittenModel* written;
};
WrittenModel* MjcfInMujoco::written = nullptr;

TEST_F(MjcfInMujoco, LoadsWithNoWarningAsTheContractSays) {
  mujoco_warnings().clear();
  std::string error;
  const ModelPtr m = load(&error);
  ASSERT_TRUE(m) << error;
  EXPECT_EQ(error, "");
  EXPECT_TRUE(mujoco_warnings().empty()) << mujoco_warnings().front();
  ASSERT_EQ(m->njnt, 3);
  for (int k = 0; k < 3; ++k) {
    const int j = mj_name2id(m.get(), mjOBJ_JOINT, ("joint-" + std::to_string(k + 1)).c_str());
    ASSERT_GE(j, 0);
    EXPECT_EQ(m->jnt_type[j], mjJNT_HINGE);
    EXPECT_EQ(m->jnt_bodyid[j], mj_name2id(m.get(), mjOBJ_BODY, ("link-" + std::to_string(k + 1)).c_str()));
    const geom::Vec3 axis(m->jnt_axis[3 * j], m->jnt_axis[3 * j + 1], m->jnt_axis[3 * j + 2]);
    EXPECT_LT((axis - mjcf().axes[k].direction).norm(), 1e-12);
  }
  const int ground = mj_name2id(m.get(), mjOBJ_BODY, "link-4");
  ASSERT_GE(ground, 0);
  EXPECT_EQ(m->body_jntnum[ground], 0);  // fixed to the world
  EXPECT_EQ(m->body_parentid[ground], 0);
  const int loop = mj_name2id(m.get(), mjOBJ_EQUALITY, "loop");
  ASSERT_GE(loop, 0);
  EXPECT_EQ(m->eq_type[loop], mjEQ_CONNECT);
  EXPECT_EQ(m->eq_obj1id[loop], mj_name2id(m.get(), mjOBJ_BODY, "link-3"));
  EXPECT_EQ(m->eq_obj2id[loop], ground);
  const int drive = mj_name2id(m.get(), mjOBJ_ACTUATOR, "drive");
  ASSERT_GE(drive, 0);
  EXPECT_EQ(m->actuator_trntype[drive], mjTRN_JOINT);
  EXPECT_EQ(m->actuator_trnid[2 * drive], mj_name2id(m.get(), mjOBJ_JOINT, "joint-1"));
  EXPECT_GT(m->actuator_gainprm[drive * mjNGAIN], 0.0);  // a position servo: force kp (ctrl − q)
  EXPECT_EQ(m->actuator_biasprm[drive * mjNBIAS + 1], -m->actuator_gainprm[drive * mjNGAIN]);
}

TEST_F(MjcfInMujoco, MassesAreTheMeshVolumesAtPlaDensity) {
  const ModelPtr m = load();
  ASSERT_TRUE(m);
  double total = 0.0, volume = 0.0;
  for (int k = 0; k < 4; ++k) {
    const std::string name = "link-" + std::to_string(k + 1);
    const double v = mesh::check_mesh(export_::import_mesh(written->dir / "mujoco" / (name + ".stl"))).volume;  // mm³
    EXPECT_GT(v, 100.0) << name;
    EXPECT_NEAR(m->body_mass[mj_name2id(m.get(), mjOBJ_BODY, name.c_str())], v * 1.24e-6, 1e-6 * v * 1.24e-6) << name;
    total += m->body_mass[mj_name2id(m.get(), mjOBJ_BODY, name.c_str())];
    volume += v;
  }
  EXPECT_NEAR(total, volume * 1.24e-6, 1e-6 * total);
  std::printf("links' mass %.4g g (volume %.5g mm³)\n", 1e3 * total, volume);
}

TEST_F(MjcfInMujoco, TheVisualMeshesLieWhereTheLinksAre) {
  const ModelPtr m = load();
  ASSERT_TRUE(m);
  DataPtr d(mj_makeData(m.get()));
  mj_forward(m.get(), d.get());
  for (int k = 0; k < 4; ++k) {
    const std::string name = "link-" + std::to_string(k + 1);
    const int g = mj_name2id(m.get(), mjOBJ_GEOM, name.c_str());
    ASSERT_GE(g, 0);
    const int mesh_id = m->geom_dataid[g];
    Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>> r(d->geom_xmat + 9 * g);
    const geom::Vec3 p(d->geom_xpos[3 * g], d->geom_xpos[3 * g + 1], d->geom_xpos[3 * g + 2]);
    Eigen::AlignedBox3d seen, built;
    for (int v = 0; v < m->mesh_vertnum[mesh_id]; ++v) {
      const float* x = m->mesh_vert + 3 * (m->mesh_vertadr[mesh_id] + v);
      seen.extend(geom::Vec3(r * geom::Vec3(x[0], x[1], x[2]) + p));
    }
    for (const geom::Vec3& v : mjcf().links[k].part.mesh.vertices) built.extend(1e-3 * v);
    EXPECT_LT((seen.min() - built.min()).norm(), 1e-6) << name;
    EXPECT_LT((seen.max() - built.max()).norm(), 1e-6) << name;
  }
}

TEST_F(MjcfInMujoco, DrivenOneTurnTheLoopHoldsJointsFollowEq24AndNoLinksTouch) {
  const ModelPtr m = load();
  ASSERT_TRUE(m);
  DataPtr d(mj_makeData(m.get()));
  const int drive = mj_name2id(m.get(), mjOBJ_ACTUATOR, "drive");
  const double turn_s = 2.0, hold_s = 0.5;
  Worst w;
  int steps = 0;
  while (d->time < turn_s + hold_s) {
    d->ctrl[drive] = 2 * M_PI * std::min(d->time / turn_s, 1.0);
    mj_step(m.get(), d.get());
    observe(m.get(), d.get(), w);
    ++steps;
  }
  std::printf("%d steps: loop residual %.3g mm, %.3g deg; followers off eq. 2.4 by %.3g deg; joint-1 %.1f … %.1f deg\n",
              steps, 1e3 * w.distance_m, w.angle_rad / kDeg, w.follower_rad / kDeg, w.q1_min / kDeg, w.q1_max / kDeg);
  EXPECT_GE(steps, 4000);
  EXPECT_LT(w.distance_m, 1e-5);          // 0.01 mm
  EXPECT_LT(w.angle_rad, 0.01 * kDeg);
  EXPECT_LT(w.follower_rad, 0.1 * kDeg);
  EXPECT_EQ(w.contacts, 0);
  EXPECT_NEAR(qpos(m.get(), d.get(), "joint-1"), 2 * M_PI, 1 * kDeg);  // the whole turn was made
  EXPECT_LT(w.q1_min, 1 * kDeg);
}

TEST_F(MjcfInMujoco, UnderGravityWithTheDriveOffItMovesAsOneDegreeOfFreedom) {
  const ModelPtr m = load();
  ASSERT_TRUE(m);
  m->opt.disableflags |= mjDSBL_ACTUATION;
  DataPtr d(mj_makeData(m.get()));
  Worst w;
  while (d->time < 2.0) {
    mj_step(m.get(), d.get());
    observe(m.get(), d.get(), w);
  }
  std::printf("under gravity: joint-1 over %.1f … %.1f deg; loop residual %.3g mm, %.3g deg; followers off by %.3g deg\n",
              w.q1_min / kDeg, w.q1_max / kDeg, 1e3 * w.distance_m, w.angle_rad / kDeg, w.follower_rad / kDeg);
  EXPECT_GT(w.q1_max - w.q1_min, 5 * kDeg);  // it moved
  EXPECT_LT(w.distance_m, 1e-5);
  EXPECT_LT(w.angle_rad, 0.01 * kDeg);
  EXPECT_LT(w.follower_rad, 0.1 * kDeg);
}

TEST_F(MjcfInMujoco, ContactsAreOnPiecesGrownByAMillimetreMeet) {
  const ModelPtr m = load();
  ASSERT_TRUE(m);
  DataPtr d(mj_makeData(m.get()));
  std::set<std::pair<int, int>> pairs;  // bodies that touched
  const auto contacts_over_cycle = [&] {
    int n = 0;
    for (int k = 0; k < 72; ++k) {
      const double q1 = 2 * M_PI * k / 72;
      const auto f = bennett_followers(written->linkage, q1);
      d->qpos[m->jnt_qposadr[mj_name2id(m.get(), mjOBJ_JOINT, "joint-1")]] = q1;
      d->qpos[m->jnt_qposadr[mj_name2id(m.get(), mjOBJ_JOINT, "joint-2")]] = f[0];
      d->qpos[m->jnt_qposadr[mj_name2id(m.get(), mjOBJ_JOINT, "joint-3")]] = f[1];
      mj_forward(m.get(), d.get());
      n += d->ncon;
      for (int c = 0; c < d->ncon; ++c) {
        const int b1 = m->geom_bodyid[d->contact[c].geom1], b2 = m->geom_bodyid[d->contact[c].geom2];
        pairs.insert({std::min(b1, b2), std::max(b1, b2)});
      }
    }
    return n;
  };
  EXPECT_EQ(contacts_over_cycle(), 0);
  for (int g = 0; g < m->ngeom; ++g)
    if (m->geom_contype[g] != 0) {
      m->geom_size[3 * g] += 1e-3;
      m->geom_rbound[g] += 1e-3;
    }
  EXPECT_GT(contacts_over_cycle(), 0);
  // Neighbours too, away from their joint: parent and child in the chain (filterparent off), and
  // links 3 and 4 at the loop; only their coaxial pieces at the joint are kept apart.
  const auto body = [&](int link) { return mj_name2id(m.get(), mjOBJ_BODY, ("link-" + std::to_string(link)).c_str()); };
  for (const auto& [a, b] : {std::pair{1, 2}, {2, 3}, {3, 4}, {1, 4}})
    EXPECT_TRUE(pairs.count({std::min(body(a), body(b)), std::max(body(a), body(b))})) << "links " << a << " and " << b;
}

}  // namespace
}  // namespace screwmesh::test
