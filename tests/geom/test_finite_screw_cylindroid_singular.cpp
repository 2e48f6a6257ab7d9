// Finite screw cylindroid: the singular and bad cases — parallel and antiparallel lines, the
// identity, pure rotation and pure translation tasks, intersecting lines, zero or non-finite input.
#include <gtest/gtest.h>

#include "random_geometry.h"
#include "screwmesh/geom/finite_screw_cylindroid.h"
#include "screwmesh/core/error.h"

namespace screwmesh::geom {
using screwmesh::core::InputError;
namespace {

double twist_residual(const FiniteScrewCylindroid& f, double alpha) {
  const RigidTransform t =
      FiniteScrew::from_axis(f.generator(alpha), f.angle(alpha), f.slide(alpha)).to_transform();
  return std::max((t.apply_point(f.v1()) - f.v2()).norm(), (t.apply_vector(f.g1()) - f.g2()).norm());
}

std::string refused_field(const Vec3& g1, const Vec3& v1, const Vec3& g2, const Vec3& v2) {
  try {
    FiniteScrewCylindroid(g1, v1, g2, v2);
  } catch (const core::InputError& e) {
    return e.field_path;
  }
  return "";
}

TEST(FiniteScrewCylindroidSingular, ParallelLinesAreRefused) {
  const Vec3 g = Vec3(1, 2, 2).normalized();
  // A pure translation task (g2 = g1, v2 − v1 along g1) and a rotation about an axis ∥ g1.
  EXPECT_EQ(refused_field(g, {1, 0, 0}, g, Vec3(1, 0, 0) + 3 * g), "g2");
  EXPECT_EQ(refused_field(g, {1, 0, 0}, g, {0, 5, -1}), "g2");
  // A pure translation across the line.
  EXPECT_EQ(refused_field(g, {1, 0, 0}, g, Vec3(1, 0, 0) + any_perpendicular(g)), "g2");
  // Within kParallelTolerance of parallel.
  const Vec3 g2 = (g + 1e-10 * any_perpendicular(g)).normalized();
  EXPECT_EQ(refused_field(g, {1, 0, 0}, g2, {0, 5, -1}), "g2");
  try {
    FiniteScrewCylindroid(g, {1, 0, 0}, g, {0, 5, -1});
  } catch (const core::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("parallel"), std::string::npos) << e.what();
  }
}

TEST(FiniteScrewCylindroidSingular, IdentityIsRefused) {
  const Vec3 g = Vec3(0, 0.6, 0.8);
  EXPECT_EQ(refused_field(g, {1, 2, 3}, g, {1, 2, 3}), "v2");
}

TEST(FiniteScrewCylindroidSingular, ZeroOrNonFiniteInputIsRefused) {
  const Vec3 a(0, 0, 1), b(0, 1, 0), p(1, 2, 3);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(refused_field(Vec3::Zero(), p, b, p), "g1");
  EXPECT_EQ(refused_field(a, p, Vec3::Zero(), p), "g2");
  EXPECT_EQ(refused_field(a, Vec3(nan, 0, 0), b, p), "v1");
  EXPECT_EQ(refused_field(a, p, b, Vec3(0, INFINITY, 0)), "v2");
  EXPECT_EQ(refused_field(Vec3(0, nan, 1), p, b, p), "g1");
  // A non-unit but non-zero g is a direction: it is normalized, not refused, by the value type.
  const FiniteScrewCylindroid f(3 * a, p, 0.5 * b, p + Vec3(1, 0, 0));
  EXPECT_NEAR(f.g1().norm(), 1.0, 1e-15);
  EXPECT_NEAR(f.beta(), M_PI / 4, 1e-15);
}

TEST(FiniteScrewCylindroidSingular, NearlyParallelLinesStillWork) {
  // The cylindroid grows like 1/β; its generators still do their job.
  for (double ang : {1e-2, 1e-4, 1e-6}) {
    const Vec3 g1(0, 0, 1), g2(std::sin(ang), 0, std::cos(ang));
    const FiniteScrewCylindroid f(g1, {1, 0, 0}, g2, {-0.5, 2, 1.5});
    EXPECT_NEAR(f.beta(), ang / 2, 1e-15);
    EXPECT_GT(f.half_length(), 0.1 / ang);
    for (double a : {-3.0, -1.0, 0.0, 0.01, 1.0, 3.1, M_PI})
      EXPECT_LE(twist_residual(f, a), 1e-15 / ang) << ang << " " << a;
  }
}

TEST(FiniteScrewCylindroidSingular, AntiparallelLinesGiveAFlatPencilOfHalfTurns) {
  // g2 = −g1: every screw is a half turn about an axis through the midpoint M of v1 v2,
  // perpendicular to g1, with slide n·(v2 − v1); Parkin's pitch is 0 throughout.
  const Vec3 g(0.36, 0.48, 0.8), v1(1, -2, 0.5), v2(-3, 1, 2);
  const Vec3 m = 0.5 * (v1 + v2);
  const FiniteScrewCylindroid f(g, v1, -g, v2);
  EXPECT_NEAR(f.beta(), M_PI / 2, 1e-15);
  EXPECT_NEAR(f.half_length(), 0.0, 1e-15);
  EXPECT_LE(f.nodal_line().distance_to(m), 1e-14);
  EXPECT_LE((f.nodal_line().direction - g).norm(), 1e-15);
  EXPECT_NEAR(f.pitch_max(), 0.0, 1e-15);
  EXPECT_NEAR(f.pitch_min(), 0.0, 1e-15);
  for (double a = -M_PI; a <= M_PI; a += 0.1) {
    EXPECT_LE((f.nodal_point(a) - m).norm(), 1e-14) << a;
    EXPECT_NEAR(f.direction(a).dot(g), 0.0, 1e-15);
    EXPECT_NEAR(f.angle(a), M_PI, 1e-15);
    EXPECT_NEAR(f.parkin_pitch(a), 0.0, 1e-15);
    EXPECT_NEAR(f.slide(a), f.direction(a).dot(v2 - v1), 1e-14);
    EXPECT_LE(twist_residual(f, a), 1e-14) << a;
  }
  EXPECT_THROW(f.alphas_at(f.y_mid()), InputError);
  // Coincident antiparallel lines (v2 − v1 along g): still a pencil through M.
  const FiniteScrewCylindroid c(g, v1, -g, v1 + 2 * g);
  for (double a : {-2.0, 0.0, 1.0}) EXPECT_LE(twist_residual(c, a), 1e-14);
}

TEST(FiniteScrewCylindroidSingular, NearlyAntiparallelApproachesThePencil) {
  const Vec3 g(0, 0, 1), v1(1, 0, 0), v2(-1, 0.5, 0.25);
  for (double ang : {1e-3, 1e-6, 1e-9, 1e-12}) {
    const Vec3 g2(std::sin(ang), 0, -std::cos(ang));
    const FiniteScrewCylindroid f(g, v1, g2, v2);
    // Sticher's origin runs off to ~1/ang, the surface does not.
    EXPECT_LE((f.centre() - 0.5 * (v1 + v2)).norm(), 10 * ang) << ang;
    EXPECT_LE(f.half_length(), 10 * ang) << ang;
    for (double a : {-M_PI, -1.0, 0.0, 2.0, M_PI - 1e-3}) EXPECT_LE(twist_residual(f, a), 1e-13) << ang << " " << a;
  }
}

TEST(FiniteScrewCylindroidSingular, PureRotationTaskGivesAPencilOfRotations) {
  // v1 = v2: every screw is a pure rotation about an axis through v1 in the plane
  // perpendicular to g1 − g2; d = h = 0.
  const Vec3 g1 = Vec3(1, 2, 3).normalized(), g2 = Vec3(-2, 0, 1).normalized(), v(4, -1, 2);
  const FiniteScrewCylindroid f(g1, v, g2, v);
  EXPECT_NEAR(f.d(), 0.0, 1e-14);
  EXPECT_NEAR(f.h(), 0.0, 1e-14);
  EXPECT_NEAR(f.half_length(), 0.0, 1e-14);
  for (double a = -M_PI; a <= M_PI; a += 0.25) {
    EXPECT_NEAR(f.slide(a), 0.0, 1e-14);
    EXPECT_NEAR(f.parkin_pitch(a), 0.0, 1e-14);
    EXPECT_LE(f.generator(a).distance_to(v), 1e-14);
    EXPECT_NEAR(f.direction(a).dot((g1 - g2).normalized()), 0.0, 1e-15);
    EXPECT_LE(twist_residual(f, a), 1e-14);
  }
}

TEST(FiniteScrewCylindroidSingular, IntersectingLinesHaveEndsAtAlphaZeroAndPi) {
  // d = 0: eq. (22) divides 0 by 0; the ends are the α = 0 and α = π generators.
  const double b = 0.6;
  const FiniteScrewCylindroid f({0, std::sin(b), std::cos(b)}, {0, 2 * std::sin(b), 2 * std::cos(b)},
                                {0, -std::sin(b), std::cos(b)}, {0, -3.5 * std::sin(b), 3.5 * std::cos(b)});
  EXPECT_NEAR(f.d(), 0.0, 1e-15);
  EXPECT_NEAR(f.h(), 1.5, 1e-14);
  EXPECT_NEAR(f.y1(), f.nodal_y(0.0), 1e-14);
  EXPECT_NEAR(f.y2(), f.nodal_y(M_PI), 1e-14);
  EXPECT_NEAR(f.alpha_y1(), 0.0, 1e-15);
  EXPECT_NEAR(std::abs(f.alpha_y2()), M_PI, 1e-15);
  // The α = 0 screw is then a pure rotation about the common perpendicular through the crossing.
  EXPECT_NEAR(f.slide(0.0), 0.0, 1e-15);
}

}  // namespace
}  // namespace screwmesh::geom
