#pragma once
// The default sample's MJCF model (solid mjcf, written once by output::write_job_files), loaded in
// MuJoCo 2.2, with the Bennett relation the simulation must follow and the loop's residual.
#include <cmath>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include <mujoco/mujoco.h>

#include "screwmesh/geom/bennett_linkage.h"
#include "screwmesh/output/write_job_files.h"

namespace screwmesh::test {

// Tsai and Roth's task, samples/default.json, as the pipeline's typed task.
inline pipeline::RelativeScrewsTask default_task() {
  const auto screw = [](geom::Vec3 dir, geom::Vec3 point, double deg, double slide) {
    return geom::FiniteScrew::from_axis(geom::Line::from_point_direction(point, dir), deg * M_PI / 180, slide);
  };
  return {screw({0, 0, 1}, {0, 0, 0}, 40, 0.8), screw({0.5, 0, std::sqrt(0.75)}, {0, 1, 0}, 70, 0.6)};
}

// Warnings MuJoCo printed since the last clear (mju_user_warning).
inline std::vector<std::string>& mujoco_warnings() {
  static std::vector<std::string> w;
  return w;
}

struct MujocoDeleter {
  void operator()(mjModel* m) const { mj_deleteModel(m); }
  void operator()(mjData* d) const { mj_deleteData(d); }
};
using ModelPtr = std::unique_ptr<mjModel, MujocoDeleter>;
using DataPtr = std::unique_ptr<mjData, MujocoDeleter>;

// The written model and what it claims.
struct WrittenModel {
  std::filesystem::path dir;      // the run's output folder
  output::JobFiles files;        // its model (the links, mjcf) and manifest rows
  geom::BennettLinkage linkage;   // the synthesis' linkage (angles do not depend on the scale)
};

// The joint angles joint-2 and joint-3 must have for joint-1 at q1 (radians from the build
// pose): eq. 2.4, tan(θ1/2) tan(θ2/2) = sin((β+α)/2) / sin((β−α)/2), and θ3 = −θ1.
inline std::array<double, 2> bennett_followers(const geom::BennettLinkage& l, double q1) {
  const double t0 = l.reference_angle;
  return {std::remainder(l.coupler_angle(t0 + q1) - l.coupler_angle(t0), 2 * M_PI), std::remainder(-q1, 2 * M_PI)};
}

// The loop at joint 4: how far link 3's anchor is from link 4's (m), and the angle (rad) between
// joint 4's axis carried by link 3 and by link 4. Body frames are the world's at qpos0.
struct LoopResidual {
  double distance_m = 0.0, angle_rad = 0.0;
};
inline LoopResidual loop_residual(const mjModel* m, const mjData* d, const geom::Vec3& anchor_m, const geom::Vec3& axis) {
  const int b3 = mj_name2id(m, mjOBJ_BODY, "link-3"), b4 = mj_name2id(m, mjOBJ_BODY, "link-4");
  const auto world = [&](int b, const geom::Vec3& p, bool point) {
    Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>> r(d->xmat + 9 * b);
    return geom::Vec3(r * p + (point ? geom::Vec3(Eigen::Map<const geom::Vec3>(d->xpos + 3 * b)) : geom::Vec3::Zero()));
  };
  const geom::Vec3 u3 = world(b3, axis, false), u4 = world(b4, axis, false);
  return {(world(b3, anchor_m, true) - world(b4, anchor_m, true)).norm(), std::atan2(u3.cross(u4).norm(), u3.dot(u4))};
}

}  // namespace screwmesh::test
