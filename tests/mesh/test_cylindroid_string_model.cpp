// String models of cylindroids: generator rods and a nodal-line rod fused into one valid solid.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "random_geometry.h"
#include "screwmesh/core/input_error.h"
#include "screwmesh/mesh/conoid_string_model.h"
#include "screwmesh/mesh/cylindroid_surface.h"
#include "screwmesh/mesh/mesh_validity.h"
#include "screwmesh/geom/vec.h"

namespace screwmesh::mesh {
namespace {

constexpr double pi = std::numbers::pi;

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
  // The rods overlap where they cross, so the union is lighter than their sum and heavier than the
  // generator rods less one nodal crossing each (a ball of the nodal radius at most).
  const double rods = 16 * pi * 0.1 * 0.1 * 2 * T;
  EXPECT_LT(v.volume, rods + pi * 0.16 * 0.16 * (2 * A + 0.32));
  EXPECT_GT(v.volume, 0.9 * rods - 16 * 4.0 / 3.0 * pi * std::pow(0.16, 3));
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
