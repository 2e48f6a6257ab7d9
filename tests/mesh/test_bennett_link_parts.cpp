// Bennett link parts: valid solids, pins in holes with the clearance, posing, and collisions.
#include <gtest/gtest.h>

#include "bennett_fixture.h"
#include "random_geometry.h"
#include "refused_argument.h"
#include "screwmesh/core/error.h"
#include "screwmesh/geom/link_design_search.h"
#include "screwmesh/mesh/bennett_link_parts.h"
#include "screwmesh/mesh/link_collisions.h"
#include "screwmesh/mesh/mesh_validity.h"
#include "screwmesh/mesh/transform_mesh.h"
#include "screwmesh/geom/vec.h"

namespace screwmesh::mesh {
namespace {

using geom::Vec3;

double line_distance(const geom::Line& a, const geom::Line& b) {
  return std::max((a.direction - b.direction).norm(), (a.moment - b.moment).norm());
}

TEST(BennettFixture, LoopCloses) {
  const auto l = test::DhBennett::from(60, 50 * M_PI / 180, 40);
  for (double t = 0.05; t < 2 * M_PI; t += 0.3) ASSERT_LT(l.closure_residual(t), 1e-13);
}

TEST(BennettLinkParts, DefaultPartsAreValidAndAssembleWithTheClearance) {
  test::RandomGeometry rnd(41);
  const auto linkage = test::DhBennett::from(80, 50 * M_PI / 180, 40 * 80.0 / 60.0, rnd.transform(30));
  const double theta = 1.1;
  const BennettLinkParts parts = bennett_link_parts(linkage.axes(theta));
  const geom::LinkSizes& d = parts.layout.sizes;
  EXPECT_NEAR(d.link_lengths[0], 80, 1e-9);
  EXPECT_NEAR(d.link_lengths[1], 40 * 80.0 / 60.0, 1e-9);
  EXPECT_NEAR(d.hole_radius - d.pin_radius, 0.3, 1e-15);
  // Captive: the head overhangs the hole, and every wall and feature prints (≥ 0.8 mm).
  EXPECT_GE(d.head_radius - d.hole_radius, 0.8);
  EXPECT_GE(2 * d.pin_radius, 0.8);
  EXPECT_GE(2 * d.bar_radius, 0.8);
  EXPECT_GE(d.boss_radius - d.hole_radius, 0.8);
  EXPECT_GE(d.head_length, 0.8);
  for (int i = 0; i < 4; ++i) {
    const MeshValidity v = check_mesh(parts.links[i]);
    EXPECT_TRUE(v.valid) << "link " << i;
    EXPECT_EQ(v.components, 1u);
    EXPECT_EQ(v.genus, 1) << "the hole";
  }
  EXPECT_TRUE(colliding_links(parts.links).empty());

  // Shifting one link across its pin's axis by less than the clearance keeps it free; by more
  // than the clearance (plus the polygons' chordal error) it hits a neighbour.
  for (int i = 0; i < 4; ++i) {
    const Vec3 across = geom::any_perpendicular(parts.layout.axes[i].direction);
    for (const double shift : {0.2, 0.45}) {
      auto moved = parts.links;
      moved[i] = transform_mesh(moved[i], geom::RigidTransform::translation_along(across, shift));
      const auto hits = colliding_links(moved);
      EXPECT_EQ(hits.empty(), shift < 0.3) << "link " << i << " shifted " << shift;
      for (const auto& p : hits) EXPECT_TRUE(p[0] == i || p[1] == i);
    }
  }
}

TEST(BennettLinkParts, PosedLinksFollowTheirJointAxes) {
  const auto linkage = test::DhBennett::from(50, 70 * M_PI / 180, 45);
  const BennettLinkParts parts = bennett_link_parts(linkage.axes(0.7), {}, 0.2);
  for (double theta : {0.2, 2.0, 3.9, 5.5}) {
    const auto axes = linkage.axes(theta);
    for (int i = 0; i < 4; ++i) {
      const geom::RigidTransform m = link_motion(parts, i, axes);
      // m carries the link's two build-pose axes onto the axes at θ.
      for (int k : {i, (i + 1) % 4}) ASSERT_LT(line_distance(m.apply(parts.layout.axes[k]), axes[k]), 1e-9 * 50);
    }
    const auto posed = posed_links(parts, axes);
    for (int i = 0; i < 4; ++i)
      ASSERT_NEAR(check_mesh(posed[i]).volume, check_mesh(parts.links[i]).volume, 1e-9 * check_mesh(parts.links[i]).volume);
  }
}

TEST(BennettLinkParts, ThetaSweepReportsTheFreeRange) {
  const auto linkage = test::DhBennett::from(60, 50 * M_PI / 180, 40);
  const BennettLinkParts parts = bennett_link_parts(linkage.axes(1.0), {}, 0.2);
  const ThetaSweep sweep = collision_free_theta(parts, [&](double t) { return linkage.axes(t); }, 36);
  ASSERT_EQ(sweep.theta.size(), 36u);
  ASSERT_FALSE(sweep.free_ranges.empty());
  int free = 0;
  for (char f : sweep.collision_free) free += f;
  // Each range is a maximal run of free samples: every sample in it free, the samples just
  // outside it not (across the seam of a full turn, the run wraps past 2π).
  const double step = 2 * M_PI / 36;
  const auto sample_at = [&](double t) { return int(std::lround(std::fmod(t + 4 * M_PI, 2 * M_PI) / step)) % 36; };
  int in_ranges = 0;
  for (const auto& r : sweep.free_ranges) {
    ASSERT_LE(r[0], r[1]);
    for (double t = r[0]; t <= r[1] + 1e-9; t += step, ++in_ranges) EXPECT_TRUE(sweep.collision_free[sample_at(t)]) << t;
    if (!sweep.full_turn) {
      EXPECT_FALSE(sweep.collision_free[sample_at(r[0] - step)]) << "range starts at " << r[0];
      EXPECT_FALSE(sweep.collision_free[sample_at(r[1] + step)]) << "range ends at " << r[1];
    }
  }
  EXPECT_EQ(in_ranges, free) << "the ranges hold every free sample once";
  EXPECT_GT(free, 0);
  EXPECT_EQ(sweep.full_turn, free == 36);
}

TEST(BennettLinkParts, ThetaSweepRefusesTooFewSamplesOrAnEmptyRange) {
  const auto linkage = test::DhBennett::from(60, 0.9, 40);
  const auto axes_at = [&](double t) { return linkage.axes(t); };
  const BennettLinkParts parts;  // refused before any link is posed
  EXPECT_EQ(test::refused_argument([&] { collision_free_theta(parts, axes_at, 1); }), "samples");
  EXPECT_EQ(test::refused_argument([&] { collision_free_theta(parts, axes_at, 8, 1.0, 1.0); }), "end");
}

TEST(BennettLinkParts, RandomBennettDesignsGiveValidPartsAndAFreeRange) {
  test::RandomGeometry rnd(42);
  for (int k = 0; k < 20; ++k) {
    const double a = rnd.uniform(20, 100), alpha = rnd.uniform(0.3, 2.8);
    // b close to a makes β close to α: a linkage folded flat over most of its turn.
    const double b = a * rnd.uniform(0.4, 0.85);
    const auto linkage = test::DhBennett::from(a, alpha, b, rnd.transform(100));
    const BennettLinkParts parts = bennett_link_parts(linkage.axes(rnd.uniform(0, 2 * M_PI)), {}, 0.25);
    for (int i = 0; i < 4; ++i) ASSERT_TRUE(check_mesh(parts.links[i]).valid) << k << " link " << i;
    // Somewhere on the turn the four parts clear one another.
    const ThetaSweep sweep = collision_free_theta(parts, [&](double t) { return linkage.axes(t); }, 8);
    ASSERT_FALSE(sweep.free_ranges.empty()) << k;
  }
}

TEST(BennettLinkParts, RandomAxesGiveValidParts) {
  test::RandomGeometry rnd(43);
  int built = 0;
  while (built < 50) {
    std::array<geom::Line, 4> axes;
    for (auto& l : axes) l = rnd.line(40);
    BennettLinkParts parts;
    try {
      parts = bennett_link_parts(axes, {}, 0.6);
    } catch (const core::InputError&) {
      continue;  // consecutive axes too close for bosses at this size
    }
    for (int i = 0; i < 4; ++i) ASSERT_TRUE(check_mesh(parts.links[i]).valid) << built << " link " << i;
    ++built;
  }
}

TEST(BennettLinkParts, RefusesParallelOrMeetingAxesAndTightHoles) {
  const auto x = geom::Line::from_point_direction(Vec3::Zero(), Vec3::UnitX());
  std::array<geom::Line, 4> axes{x, geom::Line::from_point_direction(Vec3(0, 0, 10), Vec3::UnitX()),
                                 geom::Line::from_point_direction(Vec3(10, 0, 10), Vec3::UnitY()),
                                 geom::Line::from_point_direction(Vec3(0, 10, 0), Vec3::UnitZ())};
  try {
    bennett_link_parts(axes);
    FAIL();
  } catch (const core::InputError& e) {
    EXPECT_EQ(e.field_path, "joint_axes[0]");
  }
  axes[1] = geom::Line::from_point_direction(Vec3(5, 0, 0), Vec3::UnitY());  // meets axis 0
  EXPECT_THROW(bennett_link_parts(axes), core::InputError);
  const auto linkage = test::DhBennett::from(60, 0.9, 40);
  geom::LinkSizeOptions o;
  o.clearance = 4.0;
  EXPECT_THROW(bennett_link_parts(linkage.axes(1.0), o), core::InputError);
  EXPECT_EQ(test::refused_argument([&] { bennett_link_parts(linkage.axes(1.0), o); }), "clearance");
  o.clearance = -0.1;
  EXPECT_EQ(test::refused_argument([&] { bennett_link_parts(linkage.axes(1.0), o); }), "clearance");
}

// The certified design of docs/link_design.md's linkage, checked on the meshes themselves with exact
// predicates: no two links meet at 120 angles of the full turn, and each pin is captive (its
// link slid along the joint axis by more than the axial clearance hits the mate's ring, by less
// it does not).
TEST(BennettLinkParts, CertifiedDesignClearsOnTheMeshesAndHoldsItsPins) {
  geom::BennettLinkage l = geom::BennettLinkage::from_parameters(60, 45 * M_PI / 180, 60 * std::sin(80 * M_PI / 180) / std::sin(45 * M_PI / 180), 80 * M_PI / 180);
  l.reference_angle = 1.0;
  const auto axes = l.at(l.reference_angle).axes;
  const geom::LinkDesignResult found = geom::search_link_design(l, geom::size_links(geom::link_lengths(axes)));
  ASSERT_TRUE(found.clearance.full_turn);
  const BennettLinkParts parts = bennett_link_parts(found.layout, 0.2);
  for (int i = 0; i < 4; ++i) ASSERT_TRUE(check_mesh(parts.links[i]).valid) << i;
  for (int k = 0; k < 120; ++k) {
    const double theta = 2 * M_PI * k / 120;
    ASSERT_TRUE(colliding_links(posed_links(parts, l.at(l.reference_angle + theta).axes)).empty()) << k;
  }
  const double g = found.layout.sizes.axial_clearance;
  for (int i = 0; i < 4; ++i) {
    const Vec3 u = axes[i].direction;
    for (const double sign : {1.0, -1.0}) {
      for (const double slide : {g - 0.1, g + 0.1}) {
        auto moved = parts.links;
        moved[i] = transform_mesh(moved[i], geom::RigidTransform::translation_along(u, sign * slide));
        bool meets_mate = false;
        for (const auto& p : colliding_links(moved)) meets_mate |= (p[0] == (i + 3) % 4 || p[1] == (i + 3) % 4);
        EXPECT_EQ(meets_mate, slide > g) << "link " << i << " slid " << sign * slide;
      }
    }
  }
}

}  // namespace
}  // namespace screwmesh::mesh
