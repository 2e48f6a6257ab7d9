// The display surface of cylindroids and other ruled surfaces: exact vertices, chordal error,
// adaptive sampling.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "random_geometry.h"
#include "screwmesh/core/error.h"
#include "screwmesh/mesh/cylindroid_surface.h"
#include "screwmesh/mesh/ruled_surface_mesh.h"
#include "screwmesh/geom/vec.h"

namespace screwmesh::mesh {
namespace {

using geom::Vec3;
constexpr double pi = std::numbers::pi;

// Distance of p (principal frame) from Plücker's conoid z (x² + y²) = 2 A x y, to first order:
// the implicit residual over its gradient, or the distance to the nodal segment on the axis.
double conoid_distance(const Vec3& p, double A) {
  const double r2 = p.x() * p.x() + p.y() * p.y();
  if (r2 < 1e-18) return std::max(0.0, std::abs(p.z()) - A) + std::sqrt(r2);
  const double f = p.z() * r2 - 2.0 * A * p.x() * p.y();
  const Vec3 grad(2.0 * p.x() * p.z() - 2.0 * A * p.y(), 2.0 * p.y() * p.z() - 2.0 * A * p.x(), r2);
  return std::abs(f) / grad.norm();
}

TEST(CylindroidSurface, VerticesLieOnTheExactConoidInAnyFrame) {
  test::RandomGeometry rnd(501);
  for (int trial = 0; trial < 20; ++trial) {
    const double A = rnd.uniform(0.1, 5.0), T = rnd.uniform(1.0, 20.0);
    const double th0 = rnd.uniform(-pi, pi), th1 = th0 + rnd.uniform(0.1, pi);
    const geom::RigidTransform frame = rnd.transform(50.0);
    const RuledSurface s = cylindroid_surface(frame, A, th0, th1, -T, rnd.uniform(-0.5 * T, T));
    const core::TriangleMesh m = ruled_surface_mesh(s, 1e-3 * T);
    ASSERT_GT(m.triangle_count(), 100u);
    const geom::RigidTransform to_principal = frame.inverse();
    const double scale = std::max(A, T) + frame.translation.norm();
    for (const Vec3& v : m.vertices)
      ASSERT_LE(conoid_distance(to_principal.apply_point(v), A), 1e-9 * scale) << trial;
  }
}

// Largest distance from the centroid and edge midpoints of every triangle to the exact surface,
// measured against the conoid in its principal frame.
double max_chordal_deviation(const core::TriangleMesh& m, double A) {
  double worst = 0.0;
  for (const auto& t : m.triangles) {
    const Vec3 &a = m.vertices[t[0]], &b = m.vertices[t[1]], &c = m.vertices[t[2]];
    for (const Vec3& p : {Vec3((a + b + c) / 3.0), Vec3((a + b) / 2.0), Vec3((b + c) / 2.0), Vec3((a + c) / 2.0)})
      worst = std::max(worst, conoid_distance(p, A));
  }
  return worst;
}

TEST(CylindroidSurface, TrianglesStayWithinTheChordalError) {
  for (const double eps : {0.2, 0.05, 0.01}) {
    // Example 1's size: A = (Y2 − Y1)/2 = 2.3134, t ∈ [−6, 6], the whole surface.
    const double A = 0.5 * (1.303544258403959 + 3.324270200567649);
    const RuledSurface s = cylindroid_surface({}, A, -pi / 2, pi / 2, -6.0, 6.0);
    const core::TriangleMesh m = ruled_surface_mesh(s, eps);
    const double dev = max_chordal_deviation(m, A);
    EXPECT_LE(dev, eps) << eps;
    EXPECT_GE(dev, 0.1 * eps) << "sampling far finer than asked";
  }
}

TEST(RuledSurface, HyperboloidVerticesOnTheQuadricAndWithinTheChordalError) {
  // x²/a² + y²/a² − z²/c² = 1, ruled by the lines through (a cos u, a sin u, 0) along
  // (−a sin u, a cos u, c)/|·|; an arbitrary foot-point convention tests the generic path.
  const double a = 3.0, c = 2.0;
  RuledSurface s;
  s.generator = [=](double u) {
    return geom::Line::from_point_direction(Vec3(a * std::cos(u), a * std::sin(u), 0.0),
                                            Vec3(-a * std::sin(u), a * std::cos(u), c));
  };
  s.u0 = 0.0;
  s.u1 = 2.0 * pi;
  s.t0 = -4.0;
  s.t1 = 4.0;
  const core::TriangleMesh m = ruled_surface_mesh(s, 0.02);
  auto residual = [&](const Vec3& p) {
    return (p.x() * p.x() + p.y() * p.y()) / (a * a) - p.z() * p.z() / (c * c) - 1.0;
  };
  for (const Vec3& v : m.vertices) ASSERT_NEAR(residual(v), 0.0, 1e-12);
  // Off-vertex points lie inside the one-sheet hyperboloid's waist by at most the chordal error;
  // the residual's gradient is at least 2/a there, so the distance is below |residual| a / 2.
  double worst = 0.0;
  for (const auto& t : m.triangles) {
    const Vec3 p = (m.vertices[t[0]] + m.vertices[t[1]] + m.vertices[t[2]]) / 3.0;
    const Vec3 g(2 * p.x() / (a * a), 2 * p.y() / (a * a), -2 * p.z() / (c * c));
    worst = std::max(worst, std::abs(residual(p)) / g.norm());
  }
  EXPECT_LE(worst, 0.02);
}

TEST(RuledSurfaceSampling, RefinesWhereGeneratorsTurnFast) {
  // The Sticher-frame cylindroid of Ramahi-Tokad eq. (19): n ∝ (sin β, 0, tan(α/2)), foot on the
  // y-axis at Y(α) of eq. (21). With the parameter α the generators turn at
  // dψ/dα = sin β (1 + tan²(α/2)) / (2 (sin²β + tan²(α/2))): 1/(2 sin β) at α = 0, sin β / 2 at
  // ±π. A small β makes that ratio large (here 1/sin²β ≈ 25); the samples must follow it.
  const double beta = 0.2, d = 8.0, h = 2.0, sb = std::sin(beta), cb = std::cos(beta);
  RuledSurface s;
  s.generator = [=](double alpha) {
    const double tau = std::tan(alpha / 2.0);
    const double y = -(2 * d * cb * tau + h * sb * (1 + tau * tau)) / (2 * (sb * sb + tau * tau));
    return geom::Line::from_point_direction(Vec3(0, y, 0), Vec3(sb, 0, tau));
  };
  s.u0 = -pi + 0.001;
  s.u1 = pi - 0.001;
  s.t0 = -6.0;
  s.t1 = 6.0;
  const RuledSurfaceSampling g = sample_ruled_surface(s, 0.01);
  auto per_unit = [&](double lo, double hi) {
    return std::count_if(g.u.begin(), g.u.end(), [&](double u) { return u >= lo && u <= hi; }) / (hi - lo);
  };
  const double near_zero = per_unit(-0.1, 0.1), near_pi = per_unit(2.9, pi);
  EXPECT_GT(near_zero, 8.0 * near_pi) << near_zero << " vs " << near_pi;
  // The conoid z = A sin 2ψ with ψ(u) = atan(sin β tan(u/2)) turns at dψ/du = 1/(2 sin β) near
  // u = ±π and sin β / 2 near 0: the fast turn is at the ends, as near α = ±π.
  const RuledSurface base = cylindroid_surface({}, 2.0, 0.0, 1.0, -6.0, 6.0);
  RuledSurface r = base;
  r.generator = [gen = base.generator, sb](double u) { return gen(std::atan(sb * std::tan(u / 2.0))); };
  r.u0 = -pi + 0.001;
  r.u1 = pi - 0.001;
  const RuledSurfaceSampling gr = sample_ruled_surface(r, 0.01);
  auto per_unit_r = [&](double lo, double hi) {
    return std::count_if(gr.u.begin(), gr.u.end(), [&](double u) { return u >= lo && u <= hi; }) / (hi - lo);
  };
  EXPECT_GT(per_unit_r(2.9, pi), 8.0 * per_unit_r(-0.1, 0.1));
  EXPECT_GT(per_unit_r(-pi, -2.9), 8.0 * per_unit_r(-0.1, 0.1));
}

TEST(RuledSurfaceSampling, RefusesBadInput) {
  const RuledSurface s = cylindroid_surface({}, 1.0, 0.0, 1.0, -1.0, 1.0);
  EXPECT_THROW(sample_ruled_surface(s, 0.0), core::InputError);
  EXPECT_THROW(sample_ruled_surface(s, std::nan("")), core::InputError);
  EXPECT_THROW(cylindroid_surface({}, -1.0, 0.0, 1.0, -1.0, 1.0), core::InputError);
  EXPECT_THROW(cylindroid_surface({}, 1.0, 1.0, 1.0, -1.0, 1.0), core::InputError);
  EXPECT_THROW(cylindroid_surface({}, 1.0, 0.0, 1.0, 1.0, std::nan("")), core::InputError);
}

}  // namespace
}  // namespace screwmesh::mesh
