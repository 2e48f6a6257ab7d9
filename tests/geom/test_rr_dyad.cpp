// The RR dyad's inverse problem (reach), the Newton polish, and Modified Yu's coordinates against an
// independent construction of the Bennett tetrahedron.
#include <gtest/gtest.h>

#include "random_bennett.h"
#include "screwmesh/geom/dyad_polish.h"
#include "screwmesh/geom/modified_yu.h"

namespace screwmesh::geom {
namespace {

using test::RandomGeometry;

double line_gap(const Line& a, const Line& b) {
  const double same = std::max((a.direction - b.direction).norm(), (a.moment - b.moment).norm());
  const double flip = std::max((a.direction + b.direction).norm(), (a.moment + b.moment).norm());
  return std::min(same, flip);
}

TEST(RRDyadReach, RecoversTheAnglesOfRandomDyads) {
  RandomGeometry rnd(21);
  for (int it = 0; it < 500; ++it) {
    const RRDyad d{rnd.line(3), rnd.line(3)};
    const double th = rnd.uniform(-3.1, 3.1), ph = rnd.uniform(-3.1, 3.1);
    const DyadReach r = reach(d, d.displacement(th, ph));
    EXPECT_NEAR(r.theta, th, 1e-12);
    EXPECT_NEAR(r.phi, ph, 1e-12);
    EXPECT_LE(r.residual, 1e-14);
  }
}

// Parallel axes (a planar dyad): the rotation part only fixes θ + φ; the translation rows fix both.
TEST(RRDyadReach, NearlyParallelAxesKeepTheirDigits) {
  RandomGeometry rnd(22);
  for (double tilt : {0.0, 1e-9, 1e-5}) {
    const Vec3 n = rnd.unit();
    const Vec3 m = Eigen::AngleAxisd(tilt, any_perpendicular(n)).toRotationMatrix() * n;
    const RRDyad d{Line::from_point_direction(rnd.vec(1), n), Line::from_point_direction(rnd.vec(1) + 2 * any_perpendicular(n), m)};
    const DyadReach r = reach(d, d.displacement(0.7, -1.9));
    EXPECT_NEAR(r.theta, 0.7, 1e-12) << tilt;
    EXPECT_NEAR(r.phi, -1.9, 1e-12) << tilt;
    EXPECT_LE(r.residual, 1e-14) << tilt;
  }
}

TEST(DyadPolish, ConvergesFromAPerturbedDyad) {
  const auto b = test::TestBennett::from_tetrahedron(1.1, -0.7, 0.9, 2.2);
  const std::array<RigidTransform, 2> d = {b.coupler(0.6), b.coupler(-1.3)};
  const std::array<double, 2> th = {0.6, -1.3};
  const RigidTransform x1 = b.coupler(0.6), x2 = b.coupler(-1.3);
  // φ at each position from the exact coupler
  const RRDyad exact{b.g, b.w};
  std::array<double, 2> ph = {reach(exact, x1).phi, reach(exact, x2).phi};
  const RigidTransform nudge{Eigen::AngleAxisd(1e-6, Vec3(1, 2, 3).normalized()).toRotationMatrix(), Vec3(1e-6, -2e-6, 0)};
  const RRDyad start{nudge.apply(b.g), nudge.inverse().apply(b.w)};
  const PolishedDyad p = polish_dyad(start, {th[0] + 1e-6, th[1]}, ph, d, 1.0);
  EXPECT_GE(p.steps, 2);
  EXPECT_LE(p.residual, 1e-15);
  EXPECT_LE(line_gap(p.dyad.fixed_axis, b.g), 1e-12);
  EXPECT_LE(line_gap(p.dyad.moving_axis, b.w), 1e-12);
}

// Eqs. (4.18)-(4.19) against Bennett's construction: the axes through the tetrahedron's vertices
// normal to the two links there; and the partner is the half turn about Z with G and W exchanged.
TEST(ModifiedYu, EquationsMatchTheTetrahedronConstruction) {
  RandomGeometry rnd(23);
  const RigidTransform half_turn{Eigen::AngleAxisd(M_PI, Vec3::UnitZ()).toRotationMatrix(), Vec3::Zero()};
  for (int it = 0; it < 200; ++it) {
    auto sized = [&] { return (rnd.uniform(0, 1) < 0.5 ? -1 : 1) * rnd.uniform(0.2, 2); };
    const ModifiedYu y{sized(), sized(), sized(), rnd.uniform(0.1, 2 * M_PI - 0.1)};
    const auto b = test::TestBennett::from_tetrahedron(y.a, y.b, y.c, y.kappa);
    const RRDyad d = y.dyad(), p = y.partner().dyad();
    EXPECT_LE(line_gap(d.fixed_axis, b.g), 1e-13);
    EXPECT_LE(line_gap(d.moving_axis, b.w), 1e-13);
    EXPECT_LE(line_gap(p.fixed_axis, b.h), 1e-13);
    EXPECT_LE(line_gap(p.moving_axis, b.v), 1e-13);
    EXPECT_LE(line_gap(p.fixed_axis, half_turn.apply(d.moving_axis)), 1e-13);
    EXPECT_LE(d.fixed_axis.distance_to(y.fixed_vertex()), 1e-13);
    EXPECT_LE(d.moving_axis.distance_to(y.moving_vertex()), 1e-13);
    // and back: (a, b, c, κ) from the axes, κ ∈ [0, 2π) up to (a, b, κ) ~ (−a, −b, κ ± 2π)
    double fit = 1.0;
    const ModifiedYu back = ModifiedYu::from_dyad(d, &fit);
    const double sign = std::abs(back.kappa - y.kappa) < M_PI ? 1.0 : -1.0;
    EXPECT_NEAR(back.a, sign * y.a, 1e-12);
    EXPECT_NEAR(back.b, sign * y.b, 1e-12);
    EXPECT_NEAR(back.c, y.c, 1e-12);
    EXPECT_NEAR(std::cos(0.5 * back.kappa), sign * std::cos(0.5 * y.kappa), 1e-12);
    EXPECT_LE(fit, 1e-12);
  }
}

}  // namespace
}  // namespace screwmesh::geom
