// Printable solids of cylindroids: every one valid by check_mesh, of the right volume and size.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <utility>

#include "random_geometry.h"
#include "screwmesh/core/error.h"
#include "screwmesh/mesh/conoid_slab.h"
#include "screwmesh/mesh/conoid_solid.h"
#include "screwmesh/mesh/cylindroid_surface.h"
#include "screwmesh/mesh/mesh_validity.h"
#include "screwmesh/geom/vec.h"

namespace screwmesh::mesh {
namespace {

using geom::Vec3;
constexpr double pi = std::numbers::pi;
// Ramahi-Tokad Example 1: Y1, Y2 (docs/conventions.md), A = (Y2 − Y1)/2.
constexpr double example1_A = 0.5 * (1.303544258403959 + 3.324270200567649);

// The Sticher-frame finite screw cylindroid of Ramahi-Tokad eq. (19) (nodal line = y-axis), as in
// eq. (38): FSC(α, t) = ζ⊥(α) + t n(α).
RuledSurface sticher_cylindroid(double d, double h, double beta, double a0, double a1, double t0, double t1) {
  const double sb = std::sin(beta), cb = std::cos(beta);
  RuledSurface s;
  s.generator = [=](double alpha) {
    const double tau = std::tan(alpha / 2.0);
    const double y = -(2 * d * cb * tau + h * sb * (1 + tau * tau)) / (2 * (sb * sb + tau * tau));
    return geom::Line::from_point_direction(Vec3(0, y, 0), Vec3(sb, 0, tau));
  };
  s.u0 = a0;
  s.u1 = a1;
  s.t0 = t0;
  s.t1 = t1;
  return s;
}
const geom::Line y_axis{Vec3::UnitY(), Vec3::Zero()};

void expect_valid(const core::TriangleMesh& m, const std::string& what) {
  const MeshValidity v = check_mesh(m);
  EXPECT_TRUE(v.valid) << what << ": closed " << v.closed << " manifold " << v.manifold << " outward "
                       << v.outward << " self-intersecting " << v.self_intersecting << " degenerate "
                       << v.degenerate_faces << " volume " << v.volume;
}

TEST(ConoidSlab, WholeExample1SizeClosesIntoOneValidAnnulus) {
  const RuledSurface s = cylindroid_surface({}, example1_A, -pi / 2, pi / 2, -6.0, 6.0);
  const ConoidSlab slab = conoid_slab(s, cylindroid_nodal_line({}), 0.2, 0.01, 0.3, 0.4);
  EXPECT_TRUE(slab.needs_hub);
  expect_valid(slab.mesh, "whole");
  EXPECT_EQ(check_mesh(slab.mesh).components, 1u);
  EXPECT_EQ(check_mesh(slab.mesh).genus, 1);  // an annulus thickened: a solid torus
}

// The heights along the y axis (the nodal line of sticher_cylindroid) that the slab's inner walls
// reach (conoid_slab.h): every generator's height z ± half √(1 + (dz/dφ)²/r²), its vertical
// half-thickness frozen at the hub radius r, on a fine grid of u (central differences; φ the
// generators' turn about the axis).
std::pair<double, double> inner_wall_heights(const RuledSurface& s, double half, double hub_radius) {
  const int n = 100000;
  const double e = 1e-6;
  double lo = INFINITY, hi = -INFINITY;
  for (int i = 1; i < n; ++i) {
    const double u = s.u0 + (s.u1 - s.u0) * i / n;
    const Vec3 d0 = s.direction(u - e), d1 = s.direction(u + e);
    const double turn = std::atan2(d0.cross(d1).norm(), d0.dot(d1));
    const double z = s.foot(u).y(), slope = (s.foot(u + e).y() - s.foot(u - e).y()) / turn;
    const double h = half * std::sqrt(1 + slope * slope / (hub_radius * hub_radius));
    lo = std::min(lo, z - h);
    hi = std::max(hi, z + h);
  }
  return {lo, hi};
}

TEST(ConoidSlab, Example1FiniteScrewCylindroidInStichersFrame) {
  const RuledSurface s = sticher_cylindroid(8, 2, pi / 3, -pi + 0.001, pi - 0.001, -6.0, 6.0);
  const double chordal_error = 0.01;
  const ConoidSlab slab = conoid_slab(s, y_axis, 0.2, chordal_error, 0.3, 0.4);
  EXPECT_TRUE(slab.needs_hub);
  // The hub covers the nodal segment's ends Y1, Y2 (docs/conventions.md) and the slab's half-thickness 0.1
  // beyond them, and more: near the ends the generators' heights change fast with their turn, so
  // the walls stand highest (0.18 beyond) off the ends. The slab's generators sample the surface
  // within the chordal error, and their walls' extremes come within it of the exact ones.
  const auto [lo, hi] = inner_wall_heights(s, 0.1, 0.4);
  EXPECT_LT(lo, -3.324270200567649 - 0.1);
  EXPECT_GT(hi, 1.303544258403959 + 0.1);
  EXPECT_NEAR(slab.hub_z_min, lo, chordal_error);
  EXPECT_NEAR(slab.hub_z_max, hi, chordal_error);
  expect_valid(slab.mesh, "example 1");
}

TEST(ConoidSlab, PartialRangeAwayFromTheNodalLineHasVolumeAreaTimesThickness) {
  // Off the nodal line the vertical thickening by (w/2)/cos γ has volume w ∫ dA_xy / cos γ =
  // w × area exactly; the tessellation differs by the chordal error over both faces.
  const double A = 1.7, th0 = 0.1, th1 = 1.2, t0 = 1.0, t1 = 5.0, w = 0.3, eps = 0.002;
  const RuledSurface s = cylindroid_surface({}, A, th0, th1, t0, t1);
  const ConoidSlab slab = conoid_slab(s, cylindroid_nodal_line({}), w, eps, 0.5, 0.6);
  EXPECT_FALSE(slab.needs_hub);
  const MeshValidity v = check_mesh(slab.mesh);
  expect_valid(slab.mesh, "partial");
  // Area = ∫∫ √(4A² cos²2θ + t²) dt dθ; the t integral in closed form, θ by Simpson's rule.
  auto strip = [&](double th) {
    const double a = 2 * A * std::abs(std::cos(2 * th));
    auto f = [a](double t) { return 0.5 * (t * std::hypot(a, t) + a * a * std::asinh(t / a)); };
    return f(t1) - f(t0);
  };
  const int n = 2000;
  double area = strip(th0) + strip(th1);
  for (int i = 1; i < n; ++i) area += (i % 2 ? 4 : 2) * strip(th0 + (th1 - th0) * i / n);
  area *= (th1 - th0) / (3 * n);
  EXPECT_NEAR(v.volume, w * area, 2 * eps * area) << area;
}

// Ramahi-Tokad Example 1 from the project's finite screw cylindroid (d = 8, h = 2, β = π/3,
// already in Sticher's frame; the same input as the geom tests), over the paper's ranges
// π − 0.001 ≥ α ≥ −π + 0.001 and 6 ≥ t ≥ −6.
geom::FiniteScrewCylindroid example1() {
  const double s60 = std::sqrt(3.0) / 2.0;
  return geom::FiniteScrewCylindroid({0, s60, 0.5}, {8, 2 * s60, 1}, {0, -s60, 0.5}, {-8, -4 * s60, 2});
}

TEST(ConoidSolid, Example1IsOneValidSolidAroundTheNodalSegment) {
  const geom::FiniteScrewCylindroid c = example1();
  ASSERT_NEAR(c.half_length(), example1_A, 1e-9);
  const RuledSurface s = finite_screw_cylindroid_surface(c, -pi + 0.001, pi - 0.001, -6.0, 6.0);
  SolidOptions o;
  o.thickness = 0.2;
  o.chordal_error = 0.01;
  const core::TriangleMesh m = conoid_solid(s, c.nodal_line(), o);
  const MeshValidity v = check_mesh(m);
  expect_valid(m, "example 1");
  EXPECT_EQ(v.components, 1u);
}

TEST(ConoidSolid, RandomCylindroidsAreAllValid) {
  test::RandomGeometry rnd(5050);
  int hubs = 0;
  for (int trial = 0; trial < 50; ++trial) {
    const double A = rnd.uniform(0.2, 4.0);
    const double T = rnd.uniform(1.5, 8.0);
    const double w = rnd.uniform(0.05, 0.1) * T;
    // Ranges: the whole surface, partial turns, one-sided and off-axis t ranges.
    const double th0 = rnd.uniform(-pi, pi);
    const int kind = trial % 5;
    const double th1 = kind == 0 ? th0 + pi : th0 + rnd.uniform(0.2, pi);
    const double t0 = kind == 3 ? rnd.uniform(0.1, 0.5) * T : -rnd.uniform(0.3, 1.0) * T;
    const double t1 = kind == 4 ? rnd.uniform(-0.3, 0.1) * T : rnd.uniform(0.3, 1.0) * T;
    const geom::RigidTransform frame = rnd.transform(20.0);
    const RuledSurface s = cylindroid_surface(frame, A, th0, th1, std::min(t0, t1 - 0.5), t1);
    SolidOptions o;
    o.thickness = w;
    o.chordal_error = 0.01 * T;
    const core::TriangleMesh m = conoid_solid(s, cylindroid_nodal_line(frame), o);
    const MeshValidity v = check_mesh(m);
    EXPECT_TRUE(v.valid) << "trial " << trial << ": closed " << v.closed << " manifold " << v.manifold
                         << " outward " << v.outward << " self-intersecting " << v.self_intersecting;
    EXPECT_EQ(v.components, 1u) << trial;
    hubs += conoid_slab(s, cylindroid_nodal_line(frame), w, o.chordal_error, 1.5 * w, 2 * w).needs_hub;
  }
  EXPECT_GE(hubs, 30);  // most cases cross the nodal line
}

TEST(ConoidSolid, RefusesBadOptionsAndNonConoids) {
  const RuledSurface s = cylindroid_surface({}, 1.0, 0.0, 1.0, -3.0, 3.0);
  SolidOptions o;
  o.thickness = 0.0;
  EXPECT_THROW(conoid_solid(s, cylindroid_nodal_line({}), o), core::InputError);
  o.thickness = 0.2;
  o.hub_radius = -1.0;
  EXPECT_THROW(conoid_solid(s, cylindroid_nodal_line({}), o), core::InputError);
  o.hub_radius = 0.0;
  // The X axis is not the nodal line; a range of more than a half turn covers itself.
  EXPECT_THROW(conoid_solid(s, geom::Line{Vec3::UnitX(), Vec3::Zero()}, o), core::InputError);
  EXPECT_THROW(conoid_solid(cylindroid_surface({}, 1.0, 0.0, 3.5, -3.0, 3.0), cylindroid_nodal_line({}), o),
               core::InputError);
}

}  // namespace
}  // namespace screwmesh::mesh
