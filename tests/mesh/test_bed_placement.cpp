// Bed placement (lay_flat, onto_bed) and the print orientation's overhang measure.
#include <gtest/gtest.h>

#include <cmath>

#include "random_geometry.h"
#include "screwmesh/mesh/bed_placement.h"
#include "screwmesh/mesh/lathe_mesh.h"
#include "screwmesh/mesh/mesh_validity.h"
#include "screwmesh/mesh/print_orientation.h"
#include "screwmesh/mesh/tetrahedron_solid.h"
#include "screwmesh/mesh/transform_mesh.h"
#include "simple_meshes.h"

namespace screwmesh::mesh {
namespace {

using geom::Vec3;

double lowest_z(const core::TriangleMesh& m) {
  double z = INFINITY;
  for (const auto& v : m.vertices) z = std::min(z, v.z());
  return z;
}

// The area of the triangles with every corner within tol of z = 0, and how many corners are there.
double area_on_bed(const core::TriangleMesh& m, double tol = 1e-9) {
  double a = 0;
  for (const auto& t : m.triangles) {
    const Vec3 &p = m.vertices[t[0]], &q = m.vertices[t[1]], &r = m.vertices[t[2]];
    if (std::abs(p.z()) < tol && std::abs(q.z()) < tol && std::abs(r.z()) < tol) a += 0.5 * (q - p).cross(r - p).norm();
  }
  return a;
}

double triangle_area(const Vec3& a, const Vec3& b, const Vec3& c) { return 0.5 * (b - a).cross(c - a).norm(); }

// A mushroom about +Z: a stem of radius 5, 20 high, under a cap of radius 15, 5 thick.
core::TriangleMesh mushroom(int n) {
  return lathe_mesh(Vec3::Zero(), Vec3::UnitZ(), {{0, 0}, {5, 0}, {5, 20}, {15, 20}, {15, 25}, {0, 25}}, n, 0.1);
}

TEST(LayFlat, TetrahedronRestsOnItsLargestFaceNotOnAVertex) {
  test::RandomGeometry rnd(71);
  for (int i = 0; i < 20; ++i) {
    std::array<Vec3, 4> p{rnd.vec(30), rnd.vec(30), rnd.vec(30), rnd.vec(30)};
    const core::TriangleMesh t = tetrahedron_solid(p);
    const core::TriangleMesh laid = transform_mesh(t, lay_flat(t));
    ASSERT_NEAR(lowest_z(laid), 0.0, 1e-9) << i;
    double largest = 0;
    for (int k = 0; k < 4; ++k) largest = std::max(largest, triangle_area(p[(k + 1) % 4], p[(k + 2) % 4], p[(k + 3) % 4]));
    // Three corners on the bed, and the face between them is the largest.
    int on_bed = 0;
    for (const auto& v : laid.vertices) on_bed += std::abs(v.z()) < 1e-9 * 60;
    EXPECT_EQ(on_bed, 3) << i;
    EXPECT_NEAR(area_on_bed(laid, 1e-9 * 60), largest, 1e-9 * largest) << i;
    EXPECT_TRUE(check_mesh(laid).valid) << i;
  }
}

TEST(LayFlat, TurnedBoxLiesOnItsLargestFaceCentredOverTheOrigin) {
  test::RandomGeometry rnd(72);
  const core::TriangleMesh box = test::box_mesh(Vec3(0, 0, 0), Vec3(30, 20, 4));
  for (int i = 0; i < 10; ++i) {
    const core::TriangleMesh turned = transform_mesh(box, rnd.transform(100));
    const core::TriangleMesh laid = transform_mesh(turned, lay_flat(turned));
    double hi = -INFINITY, cx = 0, cy = 0;
    for (const auto& v : laid.vertices) hi = std::max(hi, v.z()), cx += v.x() / 8, cy += v.y() / 8;
    EXPECT_NEAR(lowest_z(laid), 0.0, 1e-9) << i;
    EXPECT_NEAR(hi, 4.0, 1e-9) << i;
    EXPECT_NEAR(area_on_bed(laid, 1e-9), 600.0, 1e-6) << i;
    EXPECT_NEAR(cx, 0.0, 1e-9) << i;
    EXPECT_NEAR(cy, 0.0, 1e-9) << i;
  }
}

// A cube and a thin pillar: the hull's largest planes join the two and touch them only along
// edges; the bed must be a real face.
TEST(LayFlat, AHullPlaneThatIsNoFaceIsNeverTheBed) {
  const core::TriangleMesh m = append_mesh(test::box_mesh(Vec3(0, 0, 0), Vec3(10, 10, 10)),
                                           test::box_mesh(Vec3(40, 4.5, 2), Vec3(41, 5.5, 62)));
  const auto planes = hull_planes(m);
  ASSERT_FALSE(planes.empty());
  EXPECT_EQ(contact_area(m, planes.front()), 0.0);  // the largest hull plane is no face
  const core::TriangleMesh laid = transform_mesh(m, lay_flat(m));
  EXPECT_NEAR(lowest_z(laid), 0.0, 1e-9);
  EXPECT_GE(area_on_bed(laid, 1e-9), 100.0 - 1e-6);  // at least the cube's face
}

// CGAL triangulates and orders the hull differently from call to call; the placement must not
// follow (same spec, same bytes).
TEST(LayFlat, TheSameMeshGivesTheSameBitsEveryTime) {
  core::TriangleMesh m;
  for (int i = 0; i < 4; ++i)
    m = append_mesh(m, lathe_mesh(Vec3(10.0 * i, 3.0 * i * i, i), Vec3(0.3 * i, 0.4, 1 - 0.2 * i).normalized(),
                                  {{0, 0}, {5, 0}, {5, 20}, {15, 20}, {15, 25}, {0, 25}}, 37 + i, 0.1 * i));
  const geom::RigidTransform first = lay_flat(m);
  const PrintOrientation print = print_orientation(m);
  for (int k = 0; k < 10; ++k) {
    const geom::RigidTransform again = lay_flat(m);
    ASSERT_TRUE(again.rotation == first.rotation && again.translation == first.translation) << k;
    const PrintOrientation p = print_orientation(m);
    ASSERT_TRUE(p.placement.rotation == print.placement.rotation && p.placement.translation == print.placement.translation)
        << k;
  }
}

TEST(HullPlanes, CoplanarHullTrianglesAreOnePlane) {
  const auto planes = hull_planes(test::box_mesh(Vec3(0, 0, 0), Vec3(3, 2, 1)));
  ASSERT_EQ(planes.size(), 6u);
  EXPECT_NEAR(planes[0].hull_area, 6.0, 1e-12);
  EXPECT_NEAR(std::abs(planes[0].normal.z()), 1.0, 1e-12);
  double total = 0;
  for (const auto& p : planes) total += p.hull_area;
  EXPECT_NEAR(total, 22.0, 1e-12);
}

TEST(OverhangArea, MushroomCapUndersideIsTheOverhangStemDown) {
  const int n = 64;
  const core::TriangleMesh m = mushroom(n);
  const double polygon = 0.5 * n * std::sin(2 * M_PI / n);  // area of the n-gon of unit circumradius
  // Stem down: the cap's flat underside, the annulus between the radii 5 and 15.
  EXPECT_NEAR(overhang_area(m, -Vec3::UnitZ()), polygon * (225 - 25), 1e-9 * 225);
  // Cap down: nothing faces down but what lies on the bed.
  EXPECT_NEAR(overhang_area(m, Vec3::UnitZ()), 0.0, 1e-9);
  // Lying on its side, some of the cylinders' facets face down within 45°.
  EXPECT_GT(overhang_area(m, Vec3::UnitX()), 0.0);
}

TEST(PrintOrientation, MushroomIsPrintedCapDown) {
  test::RandomGeometry rnd(73);
  const core::TriangleMesh m = mushroom(48);
  for (int i = 0; i < 5; ++i) {
    const geom::RigidTransform turn = rnd.transform(50);
    const core::TriangleMesh turned = transform_mesh(m, turn);
    const PrintOrientation o = print_orientation(turned);
    EXPECT_NEAR(o.overhang_area, 0.0, 1e-6) << i;
    EXPECT_NEAR(o.down.dot(turn.apply_vector(Vec3::UnitZ())), 1.0, 1e-9) << i;  // the cap's top on the bed
    EXPECT_NEAR(o.height, 25.0, 1e-9) << i;
    const core::TriangleMesh placed = transform_mesh(turned, o.placement);
    EXPECT_NEAR(lowest_z(placed), 0.0, 1e-9) << i;
    EXPECT_NEAR(area_on_bed(placed, 1e-7), o.contact_area, 1e-6) << i;
    EXPECT_NEAR(overhang_area(placed, -Vec3::UnitZ()), o.overhang_area, 1e-6) << i;
  }
}

// Two orientations without overhang: the lower one wins.
TEST(PrintOrientation, TiesGoToTheLowerHeight) {
  const PrintOrientation o = print_orientation(test::box_mesh(Vec3(0, 0, 0), Vec3(30, 20, 4)));
  EXPECT_NEAR(o.overhang_area, 0.0, 1e-12);
  EXPECT_NEAR(o.height, 4.0, 1e-12);
  EXPECT_NEAR(o.contact_area, 600.0, 1e-9);
}

}  // namespace
}  // namespace screwmesh::mesh
