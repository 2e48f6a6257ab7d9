// Property tests of the three-position synthesis on seeded random Bennett linkages built from their
// tetrahedron (random_bennett.h): the synthesis of three coupler positions recovers both dyads, and
// reaches the positions to machine precision — also for small rotations, nearly planar linkages,
// nearly parallel relative screws and tasks far from the origin.
#include <gtest/gtest.h>

#include <algorithm>

#include "random_bennett.h"
#include "screwmesh/geom/rr_synthesis.h"
#include "screwmesh/geom/three_pose_motion.h"

namespace screwmesh::geom {
namespace {

using test::RandomGeometry;
using test::TestBennett;

double line_gap(const Line& a, const Line& b) {
  const double same = std::max((a.direction - b.direction).norm(), (a.moment - b.moment).norm());
  const double flip = std::max((a.direction + b.direction).norm(), (a.moment + b.moment).norm());
  return std::min(same, flip);
}

struct Case {
  double twist = 1.0;      // scales the tetrahedron height c: small c, nearly planar linkage
  double distance = 5.0;   // size of the random world placement
  double spread = 0.0;     // > 0: the three input angles lie within this (radians)
};

struct Stats {
  double residual = 0.0;   // worst relative reach residual
  double recovery = 0.0;   // worst distance of a synthesized dyad from the generating one / scale
  double design = 0.0;     // worst design-equation residual / scale
};

Stats run(std::uint64_t seed, int n, const Case& c) {
  RandomGeometry rnd(seed);
  Stats s;
  for (int it = 0; it < n; ++it) {
    auto sign = [&] { return rnd.uniform(0, 1) < 0.5 ? -1.0 : 1.0; };
    const double a = sign() * rnd.uniform(0.3, 2), b = sign() * rnd.uniform(0.3, 2);
    const double h = sign() * rnd.uniform(0.2, 2) * c.twist;
    const double kappa = rnd.uniform(0.2, M_PI - 0.2) + (rnd.uniform(0, 1) < 0.5 ? 0.0 : M_PI);
    const TestBennett bennett = TestBennett::from_tetrahedron(a, b, h, kappa);
    const RigidTransform world = rnd.transform(c.distance), body = rnd.transform(2);
    std::array<double, 3> th;
    if (c.spread > 0) {
      th[0] = rnd.uniform(-3, 3);
      th[1] = th[0] + c.spread * rnd.uniform(0.3, 1);
      th[2] = th[0] - c.spread * rnd.uniform(0.3, 1);
    } else {
      do {
        for (double& t : th) t = rnd.uniform(-M_PI, M_PI);
      } while (std::min({std::abs(th[0] - th[1]), std::abs(th[0] - th[2]), std::abs(th[1] - th[2])}) < 0.2);
    }
    std::array<RigidTransform, 3> positions;
    for (int i = 0; i < 3; ++i) positions[i] = world * bennett.coupler(th[i]) * body;
    const RigidTransform at1 = world * bennett.coupler(th[0]);
    const RRDyad gw{world.apply(bennett.g), at1.apply(bennett.w)};
    const RRDyad hv{world.apply(bennett.h), at1.apply(bennett.v)};

    const RRSynthesis r = synthesize_rr(positions);
    auto gap = [](const RRDyad& x, const RRDyad& y) {
      return std::max(line_gap(x.fixed_axis, y.fixed_axis), line_gap(x.moving_axis, y.moving_axis));
    };
    const double straight = std::max(gap(r.dyads[0].world, gw), gap(r.dyads[1].world, hv));
    const double crossed = std::max(gap(r.dyads[1].world, gw), gap(r.dyads[0].world, hv));
    s.residual = std::max(s.residual, r.relative_residual);
    s.recovery = std::max(s.recovery, std::min(straight, crossed) / r.scale);
    s.design = std::max({s.design, r.dyads[0].design.max_abs() / r.scale, r.dyads[1].design.max_abs() / r.scale});
  }
  return s;
}

TEST(RRSynthesisProperty, ThousandRandomBennettLinkages) {
  const Stats s = run(20261213, 1000, {});
  EXPECT_LE(s.residual, 1e-14);
  EXPECT_LE(s.recovery, 1e-10);  // the generator's own loop closure is good to ~1e-12
  EXPECT_LE(s.design, 1e-12);
}

TEST(RRSynthesisProperty, SmallRotations) {
  const Stats s = run(11, 200, {.spread = 1e-2});
  EXPECT_LE(s.residual, 1e-14);
  // positions 1e-2 apart fix the dyads through second differences: ~eps / 1e-4 and more
  EXPECT_LE(s.recovery, 1e-5);
}

TEST(RRSynthesisProperty, NearlyPlanarLinkages) {
  const Stats s = run(12, 200, {.twist = 1e-2});
  EXPECT_LE(s.residual, 1e-13);
  EXPECT_LE(s.recovery, 1e-3);  // the planar limit has a 2-parameter family: ill-conditioned by nature
}

TEST(RRSynthesisProperty, FarFromTheOrigin) {
  const Stats s = run(13, 200, {.distance = 1e6});
  EXPECT_LE(s.residual, 5e-14);
  EXPECT_LE(s.recovery, 1e-6);  // the input itself carries eps · 1e6
}

// Arbitrary (not Bennett-generated) tasks with S13 a small turn away from parallel to S12.
TEST(RRSynthesisProperty, NearlyParallelRelativeScrews) {
  RandomGeometry rnd(14);
  for (double eps : {1e-2, 1e-4, 1e-6}) {
    double worst = 0.0;
    for (int it = 0; it < 100; ++it) {
      const Vec3 n = rnd.unit();
      const Vec3 m = Eigen::AngleAxisd(eps, any_perpendicular(n)).toRotationMatrix() * n;
      const FiniteScrew s12 = FiniteScrew::from_axis(Line::from_point_direction(rnd.vec(1), n),
                                                     rnd.uniform(0.3, 2.5), rnd.uniform(0.2, 1) * (rnd.uniform(0, 1) < 0.5 ? -1 : 1));
      const FiniteScrew s13 = FiniteScrew::from_axis(Line::from_point_direction(rnd.vec(1), m),
                                                     rnd.uniform(0.3, 2.5), rnd.uniform(0.2, 1) * (rnd.uniform(0, 1) < 0.5 ? -1 : 1));
      worst = std::max(worst, synthesize_rr(s12, s13).relative_residual);
    }
    EXPECT_LE(worst, 1e-13) << "eps " << eps;
  }
}

// The closed form alone (no Newton polish): the base points lie on both forms, the axes annihilate
// them as the derivation says, and the two dyads reach both poses to rounding.
TEST(ThreePoseMotion, ClosedFormDyadsReachThePoses) {
  RandomGeometry rnd(15);
  double worst = 0.0;
  for (int it = 0; it < 500; ++it) {
    const RigidTransform d12 = rnd.transform(1), d13 = rnd.transform(1);
    const ThreePoseMotion m = three_pose_motion(DualQuaternion::from_transform(d12), DualQuaternion::from_transform(d13));
    ASSERT_EQ(m.degeneracy, Degeneracy::none);
    const Eigen::Vector3d p = m.eigenvectors.col(1);
    for (const Eigen::Vector3d& q : m.chord) {
      // X = P + iQ: Ω(X, X) = Ω(P,P) − Ω(Q,Q) + 2i Ω(P,Q) = 0, and B(X, X) likewise
      EXPECT_NEAR(p.dot(m.norm_form * p) - q.dot(m.norm_form * q), 0.0, 1e-13);
      EXPECT_NEAR(p.dot(m.norm_form * q), 0.0, 1e-13);
      const double b = m.study_form.cwiseAbs().maxCoeff();
      EXPECT_NEAR(p.dot(m.study_form * p) - q.dot(m.study_form * q), 0.0, 1e-12 * b);
      EXPECT_NEAR(p.dot(m.study_form * q), 0.0, 1e-12 * b);
    }
    for (const RRDyad& d : m.dyads)
      for (const RigidTransform& t : {d12, d13}) worst = std::max(worst, reach(d, t).residual);
  }
  EXPECT_LE(worst, 1e-13);
}

}  // namespace
}  // namespace screwmesh::geom
