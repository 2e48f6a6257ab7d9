// Three-position synthesis of RR dyads (Perez Gracia ch. 5): both worked examples to their printed
// digits (docs/conventions.md readings), the half-turn symmetry of the two dyads, the design equations as the
// cross-check, and the refusals of degenerate tasks.
#include <gtest/gtest.h>

#include "screwmesh/core/error.h"
#include "screwmesh/geom/rr_synthesis.h"

namespace screwmesh::geom {
namespace {

constexpr double kDeg = M_PI / 180.0;

// A row of the ch. 5 tables: direction, location, rotation (degrees), translation.
FiniteScrew table_row(const Vec3& direction, const Vec3& location, double angle_deg, double t) {
  return FiniteScrew::from_axis(Line::from_point_direction(location, direction), angle_deg * kDeg, t);
}
FiniteScrew tsai_roth_s12() { return table_row({0, 0, 1}, {0, 0, 0}, 40, 0.8); }
FiniteScrew tsai_roth_s13() {
  return table_row({std::sin(30 * kDeg), 0, std::cos(30 * kDeg)}, {0, 1, 0}, 70, 0.6);
}
// Example 2 on docs/conventions.md, misprint 8's consistent reading: δ = 60°, d = 2.5.
FiniteScrew example2_s12() { return table_row({1, 0, 0}, {0, 0, 0}, 30, 0.5); }
FiniteScrew example2_s13() {
  return table_row({std::cos(60 * kDeg), std::sin(60 * kDeg), 0}, {0, 0, 2.5}, 90, 0.2);
}

// Max coordinate difference of two lines, up to direction sign.
double line_gap(const Line& a, const Line& b) {
  const double same = std::max((a.direction - b.direction).cwiseAbs().maxCoeff(),
                               (a.moment - b.moment).cwiseAbs().maxCoeff());
  const double flip = std::max((a.direction + b.direction).cwiseAbs().maxCoeff(),
                               (a.moment + b.moment).cwiseAbs().maxCoeff());
  return std::min(same, flip);
}
// Max coordinate difference of oriented lines.
double oriented_gap(const Line& a, const Vec3& d, const Vec3& m) {
  return std::max((a.direction - d).cwiseAbs().maxCoeff(), (a.moment - m).cwiseAbs().maxCoeff());
}

const RigidTransform kHalfTurnZ{Eigen::AngleAxisd(M_PI, Vec3::UnitZ()).toRotationMatrix(), Vec3::Zero()};

void expect_half_turn_partners(const RRSynthesis& r, double tol) {
  const RRDyad& d0 = r.dyads[0].principal;
  const RRDyad& d1 = r.dyads[1].principal;
  EXPECT_LE(line_gap(d1.fixed_axis, kHalfTurnZ.apply(d0.moving_axis)), tol);
  EXPECT_LE(line_gap(d1.moving_axis, kHalfTurnZ.apply(d0.fixed_axis)), tol);
  const ModifiedYu p = r.dyads[0].yu.partner();
  EXPECT_NEAR(r.dyads[1].yu.a, p.a, tol);
  EXPECT_NEAR(r.dyads[1].yu.b, p.b, tol);
  EXPECT_NEAR(r.dyads[1].yu.c, p.c, tol);
  EXPECT_NEAR(r.dyads[1].yu.kappa, p.kappa, tol);
}

void expect_proof(const RRSynthesis& r, double tol) {
  EXPECT_LE(r.relative_residual, tol);
  for (const auto& d : r.dyads) {
    EXPECT_LE(std::abs(d.reach[0].theta), 1e-15);  // position 1: no motion
    EXPECT_LE(std::abs(d.reach[0].phi), 1e-15);
    for (const auto& x : d.reach) EXPECT_LE(x.residual, tol * r.scale);
    EXPECT_LE(d.design.max_abs(), tol * r.scale);
    EXPECT_LE(d.yu_fit, tol * r.scale);
  }
}

TEST(RRSynthesis, TsaiRothDesign) {
  const RRSynthesis r = synthesize_rr(tsai_roth_s12(), tsai_roth_s13());
  EXPECT_NEAR(r.cylindroid.z0, 1.0807103604, 1e-10);
  EXPECT_NEAR(r.cylindroid.sigma, 1.1142826553, 1e-10);
  // The dyad with c > 0 comes first: the printed one (Perez Gracia §5.3.1).
  const SynthesizedDyad& d = r.dyads[0];
  EXPECT_NEAR(d.yu.a, -1.220134870, 5e-10);
  EXPECT_NEAR(d.yu.b, .9271547677, 5e-10);
  EXPECT_NEAR(d.yu.c, .6453985164, 5e-10);
  EXPECT_NEAR(d.yu.kappa, 3.412931041, 5e-10);
  // docs/conventions.md's re-derived digits
  EXPECT_NEAR(d.yu.a, -1.22013487, 1e-9);
  EXPECT_NEAR(d.yu.b, 0.9271547678, 1e-10);
  EXPECT_NEAR(d.yu.c, 0.6453985162, 1e-10);
  EXPECT_NEAR(d.yu.kappa, 3.4129310408, 1e-10);
  // G_numer and W_numer, principal frame, to the 2.5e-9 docs/conventions.md gives (Maple's z0 is 1.6e-9 off)
  EXPECT_LE(oriented_gap(d.principal.fixed_axis, {.8838278702, -.1206493541, .4519867580},
                         {-.5853506912, -.3598007854, 1.048569486}), 2.5e-9);
  EXPECT_LE(oriented_gap(d.principal.moving_axis, {.9246409849, .1262206607, .3593151722},
                         {-.3708108723, .3434393781, .8335795652}), 2.5e-9);
  expect_half_turn_partners(r, 1e-14);
  expect_proof(r, 1e-14);
  // The Bennett linkage of the two dyads (docs/conventions.md)
  EXPECT_NEAR(r.bennett.r, 0.7649541536, 1e-10);
  EXPECT_NEAR(r.bennett.rho, 0.2676285290, 1e-10);
  EXPECT_NEAR(r.bennett.p, 2.2236487496, 1e-10);
  EXPECT_NEAR(r.bennett.xi, 0.8768324025, 1e-10);
  EXPECT_NEAR(std::sin(r.bennett.rho) / r.bennett.r, 0.345700632, 1e-9);
  EXPECT_LE(std::abs(r.bennett.ratio_residual), 1e-15);
  EXPECT_LE(std::abs(r.bennett.crank_mismatch), 1e-14);
  EXPECT_LE(std::abs(r.bennett.link_mismatch), 1e-14);
  EXPECT_LE(std::abs(r.bennett.twist_mismatch), 1e-14);
}

TEST(RRSynthesis, TsaiRothFromPositionsAnywhere) {
  // The same task as three positions of a body placed anywhere: the dyads do not change.
  const RRSynthesis ref = synthesize_rr(tsai_roth_s12(), tsai_roth_s13());
  const RigidTransform p1{Eigen::AngleAxisd(0.7, Vec3(1, 2, 3).normalized()).toRotationMatrix(),
                          Vec3(0.3, -2, 5)};
  const RRSynthesis r = synthesize_rr({p1, tsai_roth_s12().to_transform() * p1,
                                       tsai_roth_s13().to_transform() * p1});
  for (int k = 0; k < 2; ++k) {
    EXPECT_LE(oriented_gap(r.dyads[k].world.fixed_axis, ref.dyads[k].world.fixed_axis.direction,
                           ref.dyads[k].world.fixed_axis.moment), 1e-14);
    EXPECT_LE(oriented_gap(r.dyads[k].world.moving_axis, ref.dyads[k].world.moving_axis.direction,
                           ref.dyads[k].world.moving_axis.moment), 1e-14);
  }
  expect_proof(r, 1e-14);
}

TEST(RRSynthesis, SecondExampleOnTheConsistentReading) {
  const RRSynthesis r = synthesize_rr(example2_s12(), example2_s13());
  EXPECT_NEAR(r.cylindroid.sigma, 1.368832673, 1e-9);
  // docs/conventions.md, misprint 8: G, W of the δ = 60°, d = 2.5 reading; it is the dyad with c < 0.
  const SynthesizedDyad& d = r.dyads[1];
  EXPECT_LT(d.yu.c, 0.0);
  EXPECT_LE(oriented_gap(d.principal.fixed_axis, {0.9467972934, 0.3162573988, -0.0596334039},
                         {-0.2994539521, 0.8691460099, -0.145025011}), 1e-9);
  EXPECT_LE(oriented_gap(d.principal.moving_axis, {0.9414755847, -0.3144797958, -0.1213514788},
                         {-0.3303638747, -0.8751477804, -0.295119822}), 1e-9);
  expect_half_turn_partners(r, 1e-14);
  expect_proof(r, 1e-14);
  EXPECT_NEAR(r.bennett.r, 1.845951180, 1e-9);
  EXPECT_NEAR(r.bennett.rho, 0.644888867, 1e-9);
  EXPECT_NEAR(r.bennett.p, 1.903605856, 1e-9);
  EXPECT_NEAR(r.bennett.xi, 0.668595009, 1e-9);
  EXPECT_LE(std::abs(r.bennett.ratio_residual), 1e-15);
}

TEST(RRSynthesis, AnglesReachEachPositionThroughTheDyad) {
  const RRSynthesis r = synthesize_rr(tsai_roth_s12(), tsai_roth_s13());
  for (const auto& d : r.dyads)
    for (int i = 0; i < 2; ++i) {
      const RigidTransform want = r.relative_screws[i].to_transform();
      const RigidTransform got = d.world.displacement(d.reach[i + 1].theta, d.reach[i + 1].phi);
      EXPECT_LE((got.matrix() - want.matrix()).cwiseAbs().maxCoeff(), 2e-15);
    }
}

// ---- refusals ---------------------------------------------------------------------------------

std::string refusal(const std::function<void()>& f) {
  try {
    f();
  } catch (const core::InputError& e) {
    return e.what();
  }
  return "(accepted)";
}

RigidTransform screw_tf(const Vec3& dir, const Vec3& at, double angle, double slide) {
  return FiniteScrew::from_axis(Line::from_point_direction(at, dir.normalized()), angle, slide).to_transform();
}

TEST(RRSynthesis, RefusesEqualPositions) {
  const RigidTransform p1 = screw_tf({1, 1, 0}, {0, 1, 2}, 0.3, 0.1), p3 = screw_tf({0, 1, 1}, {1, 0, 0}, 0.8, 0.4);
  EXPECT_NE(refusal([&] { synthesize_rr({p1, p1, p3}); }).find("positions[1]: positions 1 and 2 are the same position"),
            std::string::npos);
  EXPECT_NE(refusal([&] { synthesize_rr({p1, p3, p3}); }).find("positions[2]: positions 2 and 3 are the same position"),
            std::string::npos);
  EXPECT_NE(refusal([&] { synthesize_rr(FiniteScrew{}, tsai_roth_s13()); })
                .find("s12: positions 1 and 2 are the same position"),
            std::string::npos);
}

TEST(RRSynthesis, RefusesPureTranslation) {
  const RigidTransform p1 = screw_tf({1, 1, 0}, {0, 1, 2}, 0.3, 0.1), p3 = screw_tf({0, 1, 1}, {1, 0, 0}, 0.8, 0.4);
  const RigidTransform slid = RigidTransform::translation_along(Vec3::UnitY(), 0.5) * p1;
  EXPECT_NE(refusal([&] { synthesize_rr({p1, slid, p3}); }).find("positions[1]: positions 1 and 2 differ by a pure translation"),
            std::string::npos);
  const RigidTransform slid3 = RigidTransform::translation_along(Vec3::UnitX(), 0.5) * p3;
  EXPECT_NE(refusal([&] { synthesize_rr({p1, p3, slid3}); }).find("positions 2 and 3 differ by a pure translation"),
            std::string::npos);
}

TEST(RRSynthesis, RefusesParallelRelativeScrews) {
  const FiniteScrew s13 = table_row({0, 0, 1}, {0, 1, 0}, 70, 0.6);  // parallel to Tsai-Roth's S12
  EXPECT_NE(refusal([&] { synthesize_rr(tsai_roth_s12(), s13); }).find("s13: S12 and S13 are parallel"),
            std::string::npos);
  const FiniteScrew anti = table_row({0, 0, -1}, {2, 1, 0}, 20, 0.3);
  EXPECT_NE(refusal([&] { synthesize_rr(tsai_roth_s12(), anti); }).find("S12 and S13 are parallel"), std::string::npos);
}

TEST(RRSynthesis, RefusesZeroSlide) {
  const FiniteScrew s12 = table_row({0, 0, 1}, {0, 0, 0}, 40, 0.0);
  EXPECT_NE(refusal([&] { synthesize_rr(s12, tsai_roth_s13()); })
                .find("s12: zero slide between positions 1 and 2"),
            std::string::npos);
  const FiniteScrew s13 = table_row({std::sin(30 * kDeg), 0, std::cos(30 * kDeg)}, {0, 1, 0}, 70, 0.0);
  EXPECT_NE(refusal([&] { synthesize_rr(tsai_roth_s12(), s13); }).find("zero slide between positions 1 and 3"),
            std::string::npos);
  // t23 = 0: position 3 is position 2 turned about a line with no slide
  const RigidTransform p2 = tsai_roth_s12().to_transform();
  const RigidTransform p3 = screw_tf({1, -2, 0.5}, {0.2, 0.4, -1}, 0.9, 0.0) * p2;
  EXPECT_NE(refusal([&] { synthesize_rr({RigidTransform::identity(), p2, p3}); })
                .find("positions[2]: zero slide between positions 2 and 3"),
            std::string::npos);
}

}  // namespace
}  // namespace screwmesh::geom
