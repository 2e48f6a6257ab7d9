// The link design search: full turns certified, or the widest range with a reason.
#include <gtest/gtest.h>

#include "random_geometry.h"
#include "screwmesh/core/error.h"
#include "screwmesh/geom/link_design_search.h"

namespace screwmesh::geom {
namespace {

constexpr double kDeg = M_PI / 180;

BennettLinkage linkage(double a, double alpha, double beta, double ref) {
  BennettLinkage l = BennettLinkage::from_parameters(a, alpha, a * std::sin(beta) / std::sin(alpha), beta);
  l.reference_angle = ref;
  return l;
}

// The least piece distance over 720 angles of the free ranges, independently of the certificate.
double sampled_least(const BennettLinkage& l, const LinkDesignResult& r) {
  const LinkPairDistances distances(r.layout);
  double least = INFINITY;
  for (const auto& f : r.clearance.free_ranges)
    for (int s = 0; s <= 720; ++s) {
      const auto axes = l.at(l.reference_angle + f[0] + (f[1] - f[0]) * s / 720).axes;
      std::array<RigidTransform, 4> m;
      for (int i = 0; i < 4; ++i) m[i] = link_motion(r.layout.axes, i, axes);
      for (const double d : distances(m)) least = std::min(least, d);
    }
  return least;
}

TEST(LinkDesignSearch, TheLinkDesignCardsLinkageTurnsFully) {
  // docs/link_design.md's linkage: straight bars hit a joint twice a turn; the search turns it fully.
  const BennettLinkage l = linkage(60, 45 * kDeg, 80 * kDeg, 1.0);
  const auto axes = l.at(l.reference_angle).axes;
  const LinkDesignResult r = search_link_design(l, size_links(link_lengths(axes)));
  ASSERT_TRUE(r.clearance.full_turn) << r.reason;
  EXPECT_TRUE(r.reason.empty());
  EXPECT_GE(sampled_least(l, r), 0.3);
  EXPECT_GE(r.clearance.least.gap, 0.3);
}

// Seeded random Bennett linkages (lengths 30-90 mm, twists 15-165°, |α − β| ≥ 10°): each gets a
// certified full turn or a stated reason; every free range holds at 720 angles. At the 400-design
// budget the README quotes (lighter than the default's, to keep the test short), 40 of 50 turn fully.
TEST(LinkDesignSearch, FiftyRandomLinkagesTurnFullyOrSayWhy) {
  test::RandomGeometry rnd(2026);
  LinkDesignSearchOptions o;
  o.max_designs = 400;
  int full = 0, done = 0;
  while (done < 50) {
    const double alpha = rnd.uniform(15, 165) * kDeg, beta = rnd.uniform(15, 165) * kDeg;
    if (std::abs(alpha - beta) < 10 * kDeg) continue;
    const BennettLinkage l = linkage(rnd.uniform(30, 90), alpha, beta, rnd.uniform(0, 2 * M_PI));
    const auto axes = l.at(l.reference_angle).axes;
    LinkSizes sizes;
    try {
      sizes = size_links(link_lengths(axes));
    } catch (const core::InputError&) {
      continue;  // a link too short for bosses that print
    }
    const LinkDesignResult r = search_link_design(l, sizes, o);
    ++done;
    if (r.clearance.full_turn) {
      ++full;
      EXPECT_TRUE(r.reason.empty()) << done;
    } else {
      EXPECT_FALSE(r.reason.empty()) << done;
    }
    if (!r.clearance.free_ranges.empty()) {
      EXPECT_GE(sampled_least(l, r), 0.3) << done;
    }
  }
  EXPECT_EQ(full, 40) << "README: 40 of 50 seeded random linkages turn fully at a 400-design budget";
}

}  // namespace
}  // namespace screwmesh::geom
