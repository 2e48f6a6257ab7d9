// The certified sweep: joint rate bounds, and free ranges that hold at every angle in them.
#include <gtest/gtest.h>

#include "random_geometry.h"
#include "screwmesh/geom/link_clearance.h"

namespace screwmesh::geom {
namespace {

constexpr double kDeg = M_PI / 180;

BennettLinkage linkage(double alpha_deg, double beta_deg, double ref) {
  const double a = 60, alpha = alpha_deg * kDeg, beta = beta_deg * kDeg;
  BennettLinkage l = BennettLinkage::from_parameters(a, alpha, a * std::sin(beta) / std::sin(alpha), beta);
  l.reference_angle = ref;
  return l;
}

std::array<RigidTransform, 4> motions(const BennettLinkage& l, const LinkLayout& layout, double theta) {
  const auto axes = l.at(l.reference_angle + theta).axes;
  std::array<RigidTransform, 4> m;
  for (int i = 0; i < 4; ++i) m[i] = link_motion(layout.axes, i, axes);
  return m;
}

TEST(JointRateBound, BoundsTheCouplerRateTightly) {
  test::RandomGeometry rnd(11);
  for (int k = 0; k < 200; ++k) {
    const BennettLinkage l = linkage(rnd.uniform(10, 170), rnd.uniform(10, 170), 0);
    if (std::abs(l.alpha - l.beta) < 0.05) continue;
    const double a = rnd.uniform(-7, 7), b = a + rnd.uniform(0.01, 3);
    double sampled = 0;
    for (int s = 0; s <= 400; ++s) {
      const double t = a + (b - a) * s / 400, h = 1e-6;
      double d = l.coupler_angle(t + h) - l.coupler_angle(t - h);
      d = std::remainder(d, 2 * M_PI);
      sampled = std::max(sampled, std::abs(d / (2 * h)));
    }
    const double bound = joint_rate_bound(l, 1, a, b);
    ASSERT_GE(bound, sampled * (1 - 1e-6)) << k;
    ASSERT_LE(bound, sampled * 1.02 + 1e-9) << k << ": the bound is the rate's maximum";
    ASSERT_EQ(joint_rate_bound(l, 0, a, b), 1.0);
  }
}

// The straight-bar design collides over part of the turn: every free range holds at 3000 angles
// (each piece pair at least the gap apart), and each blocking pair is nearer than the gap where
// the sweep says.
TEST(LinkClearance, FreeRangesHoldBetweenSamplesAndBlocksAreReal) {
  const BennettLinkage l = linkage(45, 80, 1.0);
  const auto axes = l.at(l.reference_angle).axes;
  const LinkLayout layout = link_layout(axes, size_links(link_lengths(axes)), LinkDesign{});
  const LinkClearance c = link_clearance(l, layout);
  ASSERT_FALSE(c.full_turn);
  ASSERT_FALSE(c.free_ranges.empty());
  ASSERT_FALSE(c.blocking_links.empty());
  const LinkPairDistances distances(layout);
  double least = INFINITY;
  for (const auto& r : c.free_ranges)
    for (int s = 0; s <= 1500; ++s)
      for (const double d : distances(motions(l, layout, r[0] + (r[1] - r[0]) * s / 1500))) least = std::min(least, d);
  EXPECT_GE(least, 0.3);
  EXPECT_GE(least, c.least.gap - 1e-9) << "the certified least gap is a lower bound";
  EXPECT_LE(least, c.least.gap + 0.05) << "and within the refinement of the sampled least";
  for (std::size_t k = 0; k < c.blocking_links.size(); ++k) {
    const auto d = distances(motions(l, layout, c.blocking_theta[k]));
    double pair = INFINITY;
    for (std::size_t p = 0; p < 6; ++p) pair = std::min(pair, d[p]);
    EXPECT_LT(pair, 0.3) << k;
  }
  EXPECT_GT(c.distance_queries, 0u);
}

TEST(LinkClearance, ALargerGapShrinksTheFreeRanges) {
  const BennettLinkage l = linkage(45, 80, 1.0);
  const auto axes = l.at(l.reference_angle).axes;
  const LinkLayout layout = link_layout(axes, size_links(link_lengths(axes)), LinkDesign{});
  auto width = [&](double gap) {
    LinkClearanceOptions o;
    o.gap = gap;
    double w = 0;
    for (const auto& r : link_clearance(l, layout, o).free_ranges) w += r[1] - r[0];
    return w;
  };
  EXPECT_GT(width(0.3), width(1.0));
  EXPECT_GE(width(1.0), width(2.0));
}

}  // namespace
}  // namespace screwmesh::geom
