// Rods, spheres and lathes: valid solids whose volumes match the analytic ones within the chordal error.
#include <algorithm>
#include <cmath>

#include <gtest/gtest.h>

#include "random_geometry.h"
#include "refused_argument.h"
#include "screwmesh/mesh/chordal_segments.h"
#include "screwmesh/mesh/lathe_mesh.h"
#include "screwmesh/mesh/mesh_validity.h"
#include "screwmesh/mesh/rod_mesh.h"
#include "screwmesh/mesh/sphere_mesh.h"
#include "screwmesh/geom/vec.h"

namespace screwmesh::mesh {
namespace {

using geom::Vec3;

TEST(ChordalSegments, CircleSegmentsIsTheLeastMeetingTheBound) {
  test::RandomGeometry rnd(11);
  for (int i = 0; i < 1000; ++i) {
    const double r = std::pow(10.0, rnd.uniform(-1, 2));
    const double e = r * std::pow(10.0, rnd.uniform(-5, -0.5));
    const int n = circle_segments(r, e);
    ASSERT_LE(r * (1 - std::cos(M_PI / n)), e * (1 + 1e-9));
    if (n > 3) {
      ASSERT_GT(r * (1 - std::cos(M_PI / (n - 1))), e);
    }
  }
  EXPECT_EQ(circle_segments(1.0, 2.0), 3);
  EXPECT_EQ(circle_segments(1.0, 1 - std::cos(M_PI / 12)), 12);
}

TEST(RodMesh, RandomRodsAreValidWithPrismAndCylinderVolumes) {
  test::RandomGeometry rnd(12);
  for (int i = 0; i < 50; ++i) {
    const Vec3 a = rnd.vec(100), b = a + rnd.unit() * rnd.uniform(0.5, 80);
    const double r = rnd.uniform(0.2, 10), e = r * rnd.uniform(1e-4, 0.05);
    const int n = circle_segments(r, e);
    const core::TriangleMesh rod = rod_mesh(a, b, r, n, rnd.uniform(0, 6));
    const MeshValidity v = check_mesh(rod);
    ASSERT_TRUE(v.valid) << i;
    const double L = (b - a).norm(), side = 2 * M_PI * r / n;
    // Two fans and a ring every side width along the rod (issue 16: no face much longer than wide).
    const auto spans = unsigned(std::max(1.0, std::ceil(L / side)));
    ASSERT_EQ(v.triangles, 2u * n + 2u * n * spans);
    double longest = 0;
    for (const auto& t : rod.triangles)
      for (int k = 0; k < 3; ++k) longest = std::max(longest, (rod.vertices[t[k]] - rod.vertices[t[(k + 1) % 3]]).norm());
    ASSERT_LE(longest, std::max(r, std::sqrt(2.0) * side) * (1 + 1e-12));
    ASSERT_EQ(v.genus, 0);
    ASSERT_NEAR(v.volume, 0.5 * n * r * r * std::sin(2 * M_PI / n) * L, 1e-11 * r * r * L);
    // The prism lies between the cylinder and the cylinder shrunk by the chordal error.
    ASSERT_LE(v.volume, M_PI * r * r * L);
    ASSERT_GE(v.volume, M_PI * (r - e) * (r - e) * L);
  }
}

using test::refused_argument;

TEST(RodMesh, RefusesDegenerateInputNamingTheArgument) {
  EXPECT_EQ(refused_argument([] { rod_mesh(Vec3::Zero(), Vec3::Zero(), 1, 8); }), "b");
  EXPECT_EQ(refused_argument([] { rod_mesh(Vec3::Zero(), Vec3(0, 0, INFINITY), 1, 8); }), "b");
  EXPECT_EQ(refused_argument([] { rod_mesh(Vec3::Zero(), Vec3::UnitX(), 0, 8); }), "radius");
  EXPECT_EQ(refused_argument([] { rod_mesh(Vec3::Zero(), Vec3::UnitX(), NAN, 8); }), "radius");
  EXPECT_EQ(refused_argument([] { rod_mesh(Vec3::Zero(), Vec3::UnitX(), 1, 2); }), "segments");
}

// The distance from the centre to the plane of each facet: the sphere shrunk by the chordal error
// must lie inside every facet plane.
double min_facet_plane_distance(const core::TriangleMesh& m, const Vec3& c) {
  double d = INFINITY;
  for (const auto& t : m.triangles) {
    const Vec3 n = (m.vertices[t[1]] - m.vertices[t[0]]).cross(m.vertices[t[2]] - m.vertices[t[0]]).normalized();
    d = std::min(d, n.dot(m.vertices[t[0]] - c));
  }
  return d;
}

TEST(SphereMesh, RandomSpheresAreValidWithinTheChordalError) {
  test::RandomGeometry rnd(13);
  for (int i = 0; i < 30; ++i) {
    const Vec3 c = rnd.vec(50);
    const double r = rnd.uniform(0.5, 20), e = r * rnd.uniform(1e-3, 0.05);
    const int n = sphere_segments(r, e);
    const core::TriangleMesh m = sphere_mesh(c, r, n);
    const MeshValidity v = check_mesh(m);
    ASSERT_TRUE(v.valid) << i;
    ASSERT_EQ(v.genus, 0);
    ASSERT_GE(min_facet_plane_distance(m, c), r - e) << "n = " << n;
    ASSERT_LE(v.volume, 4.0 / 3.0 * M_PI * r * r * r);
    ASSERT_GE(v.volume, 4.0 / 3.0 * M_PI * std::pow(r - e, 3));
  }
}

TEST(SphereMesh, RefusesDegenerateInputNamingTheArgument) {
  EXPECT_EQ(refused_argument([] { sphere_mesh(Vec3::Zero(), 0, 8); }), "radius");
  EXPECT_EQ(refused_argument([] { sphere_mesh(Vec3::Zero(), 1, 7); }), "segments");
  EXPECT_EQ(refused_argument([] { sphere_mesh(Vec3::Zero(), 1, 2); }), "segments");
  EXPECT_EQ(refused_argument([] { sphere_mesh(Vec3::Zero(), 1, 8, Vec3(0, 0, 2)); }), "pole");
}

TEST(LatheMesh, RingIsAValidSolidOfGenusOneWithThePrismVolume) {
  test::RandomGeometry rnd(15);
  for (int i = 0; i < 20; ++i) {
    const double r = rnd.uniform(0.5, 5), R = r + rnd.uniform(0.5, 5), z = rnd.uniform(0.5, 10);
    const int n = 8 + i;
    const MeshValidity v = check_mesh(lathe_mesh(rnd.vec(30), rnd.unit(), {{r, 0}, {R, 0}, {R, z}, {r, z}}, n, rnd.uniform(0, 6)));
    ASSERT_TRUE(v.valid) << i;
    ASSERT_EQ(v.genus, 1);
    ASSERT_NEAR(v.volume, 0.5 * n * std::sin(2 * M_PI / n) * (R * R - r * r) * z, 1e-10 * R * R * z);
  }
  // A profile touching the axis at one end only is refused.
  EXPECT_EQ(refused_argument([] { lathe_mesh(Vec3::Zero(), Vec3::UnitZ(), {{0, 0}, {1, 0}, {1, 1}}, 8); }), "profile");
  EXPECT_EQ(refused_argument([] { lathe_mesh(Vec3::Zero(), Vec3::UnitZ(), {{0, 0}, {0, 0.5}, {0, 1}}, 8); }), "profile[1]");
  EXPECT_EQ(refused_argument([] { lathe_mesh(Vec3::Zero(), Vec3::UnitZ(), {{1, 0}, {2, 0}}, 8); }), "profile");
  EXPECT_EQ(refused_argument([] { lathe_mesh(Vec3::Zero(), Vec3(0, 0, 2), {{1, 0}, {2, 0}, {2, 1}}, 8); }), "axis");
  EXPECT_EQ(refused_argument([] { lathe_mesh(Vec3::Zero(), Vec3::UnitZ(), {{1, 0}, {2, 0}, {2, 1}}, 2); }), "segments");
}

}  // namespace
}  // namespace screwmesh::mesh
