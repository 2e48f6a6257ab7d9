// The pipeline on typed tasks, without JSON: the numbers it reports, the solids it makes, and
// the arguments its refusals name.
#include <gtest/gtest.h>

#include <algorithm>

#include <cmath>
#include <string>

#include "screwmesh/core/error.h"
#include "screwmesh/geom/bennett_linkage.h"
#include "screwmesh/geom/line.h"
#include "screwmesh/pipeline/build_model.h"
#include "screwmesh/pipeline/job.h"

namespace screwmesh::pipeline {
namespace {

constexpr double kDeg = M_PI / 180.0;

// A row of Perez Gracia's ch. 5 tables: direction, location, rotation (degrees), translation.
geom::FiniteScrew table_row(const geom::Vec3& direction, const geom::Vec3& location, double angle_deg, double t) {
  return geom::FiniteScrew::from_axis(geom::Line::from_point_direction(location, direction), angle_deg * kDeg, t);
}

// Tsai and Roth's task (Perez Gracia §5.3.1), the default sample's.
RelativeScrewsTask tsai_roth() {
  return {table_row({0, 0, 1}, {0, 0, 0}, 40, 0.8),
          table_row({std::sin(30 * kDeg), 0, std::cos(30 * kDeg)}, {0, 1, 0}, 70, 0.6)};
}

// Quick options: few solids, coarse tessellation.
ModelOptions coarse(std::vector<Solid> solids) {
  ModelOptions o;
  o.solids = std::move(solids);
  o.chordal_error_mm = 0.5;
  return o;
}

std::string refused_argument(const Task& task, const ModelOptions& options) {
  try {
    build_model(task, options);
  } catch (const core::InputError& e) {
    return e.field_path;
  }
  return "";
}

TEST(BuildModel, TsaiRothGivesPerezGraciasBennettLinkage) {
  const Model m = build_model(tsai_roth(), coarse({Solid::tetrahedron}));
  ASSERT_TRUE(m.report.synthesis.has_value());
  // Perez Gracia §5.3.1: r = 0.7649541536, p = 2.2236487496 (docs/conventions.md's verified digits)
  EXPECT_NEAR(m.report.synthesis->bennett.r, 0.7649541536, 5e-11);
  EXPECT_NEAR(m.report.synthesis->bennett.p, 2.2236487496, 5e-11);
  EXPECT_EQ(m.report.task_kind, "relative_screws");
  EXPECT_FALSE(m.report.line_displacement || m.report.screws || m.report.assembly);
  ASSERT_EQ(m.parts.size(), 1u);
  EXPECT_EQ(m.parts[0].name, "tetrahedron");
  EXPECT_GT(m.parts[0].mesh.triangle_count(), 0u);
}

TEST(BuildModel, ScaleMakesTheModelAbout120MillimetresUnlessGiven) {
  const double longest = 2.0 * 2.2236487496;  // the extent sized: twice the longest link
  const Model sized = build_model(tsai_roth(), coarse({Solid::tetrahedron}));
  // a round 1, 2 or 5 × 10^k at most 120 mm / extent
  EXPECT_LE(sized.report.scale_mm * longest, 120.0);
  EXPECT_GT(sized.report.scale_mm * longest, 120.0 / 2.5);
  ModelOptions o = coarse({Solid::tetrahedron});
  o.scale_mm = 7.0;
  EXPECT_EQ(build_model(tsai_roth(), o).report.scale_mm, 7.0);
}

TEST(BuildModel, TheSameTaskAsPositionsGivesTheSameLinkage) {
  const RelativeScrewsTask r = tsai_roth();
  const geom::RigidTransform p1 = geom::RigidTransform::identity();
  const PositionsTask p{{p1, r.s12.to_transform() * p1, r.s13.to_transform() * p1}};
  const Model a = build_model(r, coarse({Solid::tetrahedron})), b = build_model(p, coarse({Solid::tetrahedron}));
  EXPECT_EQ(b.report.task_kind, "positions");
  EXPECT_NEAR(a.report.synthesis->bennett.r, b.report.synthesis->bennett.r, 1e-9);
  EXPECT_NEAR(a.report.synthesis->bennett.xi, b.report.synthesis->bennett.xi, 1e-9);
}

TEST(BuildModel, RefusalsNameTheArgument) {
  RelativeScrewsTask parallel = tsai_roth();
  parallel.s13 = table_row({0, 0, 1}, {0, 1, 0}, 70, 0.6);  // axis parallel to S12
  EXPECT_EQ(refused_argument(parallel, coarse({Solid::tetrahedron})), "task.s13");
  const geom::Vec3 g(0, 0, 1);
  EXPECT_EQ(refused_argument(LineDisplacementTask{g, {1, 0, 0}, g, {0, 5, -1}}, coarse({Solid::cylindroid})), "task.g2");
  const geom::Screw z{geom::Line::from_point_direction({0, 0, 0}, g), 0.5};
  EXPECT_EQ(refused_argument(ScrewsTask{{z, z}}, coarse({Solid::cylindroid})), "task.screws[1]");
  EXPECT_EQ(refused_argument(tsai_roth(), coarse({Solid::cylindroid_strings})), "solids");
  ModelOptions fine = coarse({Solid::tetrahedron});
  fine.chordal_error_mm = 1e-6;  // millions of triangles: beyond the limits of docs/spec.md
  EXPECT_EQ(refused_argument(tsai_roth(), fine), "chordal_error_mm");
}

TEST(BuildModel, AssemblyReportsItsSweepAndPose) {
  ModelOptions o = coarse({Solid::assembly});
  o.assembly_angle_deg = 200.0;
  const Model m = build_model(tsai_roth(), o);
  ASSERT_TRUE(m.report.assembly.has_value());
  EXPECT_EQ(m.report.assembly->input_angle_deg, 200.0);
  EXPECT_GE(m.report.assembly->min_clearance_mm, o.clearance_mm);
  EXPECT_EQ(m.report.assembly->joint_clearance_mm, o.clearance_mm);
  EXPECT_EQ(m.assembly.size(), 4u);
  EXPECT_TRUE(m.parts.empty());
  for (const auto& r : m.report.assembly->collision_free_ranges_deg) EXPECT_LT(r[0], r[1]);
  // The keys of the motion run through the widest free range (or the full turn), one a degree.
  ASSERT_TRUE(m.motion.has_value());
  EXPECT_EQ(m.motion->full_turn, m.report.assembly->full_turn);
  for (std::size_t k = 1; k < m.motion->theta_deg.size(); ++k) EXPECT_LE(m.motion->theta_deg[k] - m.motion->theta_deg[k - 1], 1.0 + 1e-9);
  // The pose measured: each assembled link is its build-pose link carried by the motion's key at
  // 200°, vertex for vertex, and that key is not the build pose.
  const auto& keys = m.motion->theta_deg;
  const std::size_t k = std::size_t(std::find(keys.begin(), keys.end(), 200.0) - keys.begin());
  ASSERT_LT(k, keys.size());
  double moved = 0;
  for (int i = 0; i < 4; ++i) {
    const auto& a = m.assembly[std::size_t(i)].mesh.vertices;
    const auto& link = m.motion->links[std::size_t(i)].mesh.vertices;
    ASSERT_EQ(a.size(), link.size());
    for (std::size_t v = 0; v < a.size(); ++v) {
      ASSERT_LT((a[v] - m.motion->poses[k][std::size_t(i)].apply_point(link[v])).norm(), 1e-9);
      moved = std::max(moved, (a[v] - link[v]).norm());
    }
  }
  EXPECT_GT(moved, 1.0) << "200° from the build pose, the links have moved";
}

// Tsai and Roth's linkage (the default sample) turns fully by design, and a larger clearance is
// kept all through the motion; at an angle the certificate leaves out, links that meet are refused.
TEST(BuildModel, TheDefaultLinkageTurnsFullyWithTheClearance) {
  for (const double clearance : {0.3, 0.6}) {
    ModelOptions o = coarse({Solid::assembly});
    o.clearance_mm = clearance;
    const Model m = build_model(tsai_roth(), o);
    ASSERT_TRUE(m.report.assembly.has_value());
    EXPECT_TRUE(m.report.assembly->full_turn) << clearance << ": " << m.report.assembly->why_not_full_turn;
    EXPECT_GE(m.report.assembly->min_clearance_mm, clearance);
    EXPECT_EQ(m.motion->theta_deg.back() - m.motion->theta_deg.front(), 360.0);
  }
}

// A nearly folded linkage (a ≈ b, α ≈ β: opposite axes meet at the flat poses) turns only part
// of the way: its report says why; the assembly is built in its widest free range; at an angle
// outside its free ranges the assembly is refused, naming the links that meet.
TEST(BuildModel, AnAssemblyWhoseLinksMeetIsRefused) {
  const double alpha = 80 * kDeg, beta = 85 * kDeg;
  const geom::BennettLinkage l = geom::BennettLinkage::from_parameters(3, alpha, 3 * std::sin(beta) / std::sin(alpha), beta);
  const PositionsTask task{{l.at(0.3).coupler, l.at(1.0).coupler, l.at(1.8).coupler}};
  ModelOptions o = coarse({Solid::assembly});
  const Model m = build_model(task, o);
  ASSERT_TRUE(m.report.assembly.has_value());
  const AssemblyReport& a = *m.report.assembly;
  ASSERT_FALSE(a.full_turn);
  EXPECT_NE(a.why_not_full_turn.find("flat pose"), std::string::npos) << a.why_not_full_turn;
  ASSERT_FALSE(a.collision_free_ranges_deg.empty());
  // An angle in no free range (the ranges are sorted, the gap before the first is blocked).
  double blocked = NAN;
  for (double deg = 0; deg < 360 && std::isnan(blocked); deg += 1) {
    bool free = false;
    for (const auto& r : a.collision_free_ranges_deg)
      for (const double turn : {-360.0, 0.0, 360.0}) free |= deg + turn >= r[0] - 1 && deg + turn <= r[1] + 1;
    if (!free) blocked = deg;
  }
  ASSERT_FALSE(std::isnan(blocked));
  o.assembly_angle_deg = blocked;
  try {
    build_model(task, o);
    ADD_FAILURE() << "no refusal at " << blocked;
  } catch (const core::InvalidMeshError& e) {
    EXPECT_NE(std::string(e.what()).find("link-"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("interpenetrate"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace screwmesh::pipeline
