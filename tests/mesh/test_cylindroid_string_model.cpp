// String models of cylindroids: generator rods and a nodal-line rod fused into one valid solid.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

#include "random_geometry.h"
#include "screwmesh/core/error.h"
#include "screwmesh/mesh/chordal_segments.h"
#include "screwmesh/mesh/conoid_string_model.h"
#include "screwmesh/mesh/cylindroid_surface.h"
#include "screwmesh/mesh/mesh_validity.h"
#include "screwmesh/geom/vec.h"

namespace screwmesh::mesh {
namespace {

constexpr double pi = std::numbers::pi;

// A regular n-gon prism of circumradius r (rod_mesh's rods): its volume per unit length.
double prism_section(double r, int n) { return 0.5 * n * r * r * std::sin(2 * pi / n); }

TEST(CylindroidStringModel, WholeSurfaceIsOneValidSolidLighterThanItsRods) {
  const double A = 2.3134, T = 6.0;
  const RuledSurface s = cylindroid_surface({}, A, -pi / 2, pi / 2, -T, T);
  StringModelOptions o;
  o.generators = 16;
  o.rod_radius = 0.1;
  o.chordal_error = 0.005;
  const core::TriangleMesh m = conoid_string_model(s, cylindroid_nodal_line({}), o);
  const MeshValidity v = check_mesh(m);
  EXPECT_TRUE(v.valid) << v.closed << v.manifold << v.outward << v.self_intersecting;
  EXPECT_EQ(v.components, 1u);
  // The volume from the rods themselves (conoid_string_model.h: generators at the midpoints of 16
  // equal steps, each a prism inscribed in its cylinder; the nodal rod of 1.6 × their radius over
  // the crossings' heights ± its radius). The union is at most the sum of the prisms, and at least
  // that sum less every overlap (Bonferroni), each bounded by the overlap of the cylinders the
  // prisms are inscribed in: a rod through the nodal rod by its section times the nodal
  // diameter, π r² 2R, and two rods of radius r crossing at angle Δ by the Steinmetz solid
  // (16/3) r³ / sin Δ when their axes pass within 2r (at their largest when the axes meet), else 0.
  const double r = o.rod_radius, R = 1.6 * r;
  const int n = circle_segments(r, o.chordal_error, 8), n_nodal = circle_segments(R, o.chordal_error, 8);
  std::vector<geom::Vec3> foot, dir;
  double z_min = INFINITY, z_max = -INFINITY;
  for (int k = 0; k < o.generators; ++k) {
    const double u = s.u0 + (s.u1 - s.u0) * (k + 0.5) / o.generators;
    foot.push_back(s.point(u, 0.0));
    dir.push_back(s.direction(u));
    z_min = std::min(z_min, foot.back().z());
    z_max = std::max(z_max, foot.back().z());
  }
  double sum = o.generators * prism_section(r, n) * 2 * T + prism_section(R, n_nodal) * (z_max - z_min + 2 * R);
  double overlaps = o.generators * pi * r * r * 2 * R;
  for (std::size_t i = 0; i < foot.size(); ++i)
    for (std::size_t j = i + 1; j < foot.size(); ++j) {
      const geom::Vec3 normal = dir[i].cross(dir[j]);
      if (std::abs((foot[j] - foot[i]).dot(normal.normalized())) < 2 * r) overlaps += 16.0 / 3.0 * std::pow(r, 3) / normal.norm();
    }
  // A model one rod short weighs at most sum less that rod's prism, which is more than the overlaps.
  ASSERT_LT(overlaps, prism_section(r, n) * 2 * T);
  EXPECT_LE(v.volume, sum);
  EXPECT_GE(v.volume, sum - overlaps) << sum << " " << overlaps;
  // Genus: each of the 16 rods crossing the nodal rod adds no handle; the crossing pairs θ,
  // π/2 − θ meet inside the nodal rod.
  EXPECT_EQ(v.genus, 0);
}

TEST(CylindroidStringModel, RandomCylindroidsAreValid) {
  test::RandomGeometry rnd(707);
  for (int trial = 0; trial < 6; ++trial) {
    const double A = rnd.uniform(0.3, 3.0), T = rnd.uniform(2.0, 8.0);
    const double th0 = rnd.uniform(-pi, pi), th1 = th0 + rnd.uniform(0.5, pi);
    const geom::RigidTransform frame = rnd.transform(10.0);
    const RuledSurface s = cylindroid_surface(frame, A, th0, th1, -T, rnd.uniform(0.5, 1.0) * T);
    StringModelOptions o;
    o.generators = 4 + trial;
    o.rod_radius = rnd.uniform(0.01, 0.03) * T;
    o.chordal_error = 0.2 * o.rod_radius;
    const MeshValidity v = check_mesh(conoid_string_model(s, cylindroid_nodal_line(frame), o));
    EXPECT_TRUE(v.valid) << trial;
    EXPECT_EQ(v.components, 1u) << trial;
  }
}

TEST(CylindroidStringModel, RefusesRodsThatMissTheNodalRodAndEqualRadii) {
  const RuledSurface off = cylindroid_surface({}, 1.0, 0.0, 1.0, 0.5, 3.0);
  EXPECT_THROW(conoid_string_model(off, cylindroid_nodal_line({}), {}), core::InputError);
  const RuledSurface s = cylindroid_surface({}, 1.0, 0.0, 1.0, -3.0, 3.0);
  StringModelOptions o;
  o.nodal_radius = o.rod_radius;
  EXPECT_THROW(conoid_string_model(s, cylindroid_nodal_line({}), o), core::InputError);
  // A line that is not the nodal line.
  EXPECT_THROW(conoid_string_model(s, geom::Line{geom::Vec3::UnitX(), geom::Vec3::Zero()}, {}), core::InputError);
}

}  // namespace
}  // namespace screwmesh::mesh
