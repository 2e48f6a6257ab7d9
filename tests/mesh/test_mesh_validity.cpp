// check_mesh on meshes whose validity, volume and topology are known by construction.
#include <gtest/gtest.h>

#include "mesh_fixtures.h"
#include "random_geometry.h"
#include "screwmesh/mesh/mesh_validity.h"
#include "screwmesh/geom/vec.h"

namespace screwmesh::mesh {
namespace {

using test::box_at;
using test::Vec3;

TEST(MeshValidity, TetrahedronIsValidWithAnalyticVolume) {
  const MeshValidity r = check_mesh(test::unit_tetrahedron());
  EXPECT_TRUE(r.valid);
  EXPECT_TRUE(r.closed && r.manifold && r.oriented && r.outward && !r.self_intersecting);
  EXPECT_NEAR(r.volume, 1.0 / 6.0, 1e-15);
  EXPECT_EQ(r.triangles, 4u);
  EXPECT_EQ(r.vertices, 4u);
  EXPECT_EQ(r.components, 1u);
  EXPECT_EQ(r.genus, 0);
  EXPECT_EQ(r.degenerate_faces, 0u);
}

TEST(MeshValidity, RandomlyPlacedBoxesAreValidWithAnalyticVolume) {
  test::RandomGeometry rnd(5);
  for (int i = 0; i < 20; ++i) {
    const Vec3 size(rnd.uniform(0.1, 50), rnd.uniform(0.1, 50), rnd.uniform(0.1, 50));
    core::TriangleMesh m = box_at(rnd.vec(100), size);
    const auto R = rnd.rotation();
    for (auto& v : m.vertices) v = R * v;
    const MeshValidity r = check_mesh(m);
    ASSERT_TRUE(r.valid);
    ASSERT_NEAR(r.volume, size.prod(), 1e-12 * size.prod() + 1e-9);
    ASSERT_EQ(r.genus, 0);
    ASSERT_EQ(r.triangles, 12u);
  }
}

TEST(MeshValidity, InvertedCubeIsNotOutward) {
  const MeshValidity r = check_mesh(test::inverted(box_at(Vec3::Zero(), Vec3::Ones())));
  EXPECT_TRUE(r.closed && r.manifold && r.oriented && !r.self_intersecting);
  EXPECT_FALSE(r.outward);
  EXPECT_NEAR(r.volume, -1.0, 1e-15);
  EXPECT_FALSE(r.valid);
}

TEST(MeshValidity, OpenBoxIsNotClosed) {
  core::TriangleMesh m = box_at(Vec3::Zero(), Vec3::Ones());
  m.triangles.erase(m.triangles.begin() + 2, m.triangles.begin() + 4);  // the +z lid
  const MeshValidity r = check_mesh(m);
  EXPECT_FALSE(r.closed);
  EXPECT_EQ(r.boundary_edges, 4u);
  EXPECT_TRUE(r.manifold && r.oriented);
  EXPECT_FALSE(r.outward);
  EXPECT_EQ(r.genus, -1);
  EXPECT_FALSE(r.valid);
}

TEST(MeshValidity, CubesSharingAnEdgeAreNotManifold) {
  // [0,1]³ and [1,2]×[1,2]×[0,1] touch along the edge x = y = 1.
  const auto m = test::welded(test::appended(box_at(Vec3::Zero(), Vec3::Ones()),
                                             box_at(Vec3(1, 1, 0), Vec3::Ones())));
  ASSERT_EQ(m.vertices.size(), 14u);
  const MeshValidity r = check_mesh(m);
  EXPECT_TRUE(r.closed);
  EXPECT_EQ(r.non_manifold_edges, 1u);
  EXPECT_FALSE(r.manifold);
  EXPECT_EQ(r.components, 1u);
  EXPECT_FALSE(r.valid);
}

TEST(MeshValidity, TetrahedraSharingAVertexAreNotManifoldAtIt) {
  core::TriangleMesh b = test::unit_tetrahedron();
  for (auto& v : b.vertices) v = -v;  // point reflection, so the orientation flips
  b = test::inverted(b);
  const auto m = test::welded(test::appended(test::unit_tetrahedron(), b));
  ASSERT_EQ(m.vertices.size(), 7u);
  const MeshValidity r = check_mesh(m);
  EXPECT_EQ(r.non_manifold_edges, 0u);
  EXPECT_EQ(r.non_manifold_vertices, 1u);
  EXPECT_FALSE(r.manifold);
  EXPECT_FALSE(r.valid);
}

TEST(MeshValidity, OverlappingCubesSelfIntersect) {
  const auto m = test::appended(box_at(Vec3::Zero(), Vec3::Ones()), box_at(Vec3(0.5, 0.4, 0.3), Vec3::Ones()));
  const MeshValidity r = check_mesh(m);
  EXPECT_TRUE(r.closed && r.manifold && r.oriented);
  EXPECT_TRUE(r.self_intersecting);
  EXPECT_TRUE(r.outward);  // each shell is outward on its own
  EXPECT_EQ(r.components, 2u);
  EXPECT_FALSE(r.valid);
}

TEST(MeshValidity, DisjointCubesAreOneValidMesh) {
  const auto m = test::appended(box_at(Vec3::Zero(), Vec3::Ones()), box_at(Vec3(1.5, 0, 0), Vec3(1, 2, 3)));
  const MeshValidity r = check_mesh(m);
  EXPECT_TRUE(r.valid);
  EXPECT_EQ(r.components, 2u);
  EXPECT_NEAR(r.volume, 7.0, 1e-14);
}

TEST(MeshValidity, CavityMustBeInvertedToBoundAVolume) {
  const auto outer = box_at(Vec3::Zero(), Vec3::Constant(3));
  const auto inner = box_at(Vec3::Ones(), Vec3::Ones());
  const MeshValidity hollow = check_mesh(test::appended(outer, test::inverted(inner)));
  EXPECT_TRUE(hollow.valid);
  EXPECT_NEAR(hollow.volume, 26.0, 1e-13);
  EXPECT_EQ(hollow.genus, 0);
  const MeshValidity wrong = check_mesh(test::appended(outer, inner));
  EXPECT_FALSE(wrong.outward);
  EXPECT_FALSE(wrong.valid);
}

TEST(MeshValidity, DegenerateTriangleAlone) {
  core::TriangleMesh m;
  m.vertices = {Vec3(0, 0, 0), Vec3(1, 1, 1), Vec3(2, 2, 2)};
  m.triangles = {{0, 1, 2}};
  const MeshValidity r = check_mesh(m);
  EXPECT_EQ(r.degenerate_faces, 1u);
  EXPECT_FALSE(r.closed);
  EXPECT_FALSE(r.self_intersecting);
  EXPECT_FALSE(r.valid);
}

TEST(MeshValidity, ClosedMeshWithOneDegenerateFace) {
  // Split the cube edge 0–2 at its midpoint m on the -x side only and close the seam with the
  // zero-area triangle (0, 2, m): closed, manifold and oriented, yet degenerate.
  core::TriangleMesh c = box_at(Vec3::Zero(), Vec3::Ones());
  const std::uint32_t mid = 8;
  c.vertices.push_back(Vec3(0, 0.5, 0));
  // (0, 6, 2) is the -x face on edge 0–2: replace it by (0, 6, m) and (m, 6, 2).
  c.triangles[9] = {0, 6, mid};
  c.triangles.push_back({mid, 6, 2});
  c.triangles.push_back({2, 0, mid});  // the -z face (0, 2, 3) runs 0 → 2; this runs 2 → 0
  const MeshValidity r = check_mesh(c);
  EXPECT_TRUE(r.closed);
  EXPECT_TRUE(r.manifold);
  EXPECT_TRUE(r.oriented);
  EXPECT_EQ(r.degenerate_faces, 1u);
  EXPECT_NEAR(r.volume, 1.0, 1e-15);
  EXPECT_FALSE(r.valid);
}

TEST(MeshValidity, RepeatedIndexIsDegenerate) {
  core::TriangleMesh m = test::unit_tetrahedron();
  m.triangles.push_back({1, 1, 2});
  const MeshValidity r = check_mesh(m);
  EXPECT_EQ(r.degenerate_faces, 1u);
  EXPECT_FALSE(r.valid);
}

TEST(MeshValidity, TorusHasGenusOne) {
  const MeshValidity r = check_mesh(test::torus_mesh(10, 3, 48, 24));
  EXPECT_TRUE(r.valid);
  EXPECT_EQ(r.genus, 1);
  // The inscribed polyhedron is smaller than 2π²Rr² by O(h²).
  EXPECT_NEAR(r.volume, 2 * M_PI * M_PI * 10 * 9, 0.03 * 2 * M_PI * M_PI * 10 * 9);
}

TEST(MeshValidity, MisorientedFaceIsReported) {
  core::TriangleMesh m = box_at(Vec3::Zero(), Vec3::Ones());
  std::swap(m.triangles[0][1], m.triangles[0][2]);
  const MeshValidity r = check_mesh(m);
  EXPECT_EQ(r.misoriented_edges, 3u);
  EXPECT_FALSE(r.oriented);
  EXPECT_FALSE(r.outward);
  EXPECT_FALSE(r.valid);
}

TEST(MeshValidity, UnweldedCubeIsOpen) {
  core::TriangleMesh soup;
  const auto c = box_at(Vec3::Zero(), Vec3::Ones());
  for (const auto& t : c.triangles) {
    const auto b = static_cast<std::uint32_t>(soup.vertices.size());
    for (auto v : t) soup.vertices.push_back(c.vertices[v]);
    soup.triangles.push_back({b, b + 1, b + 2});
  }
  const MeshValidity r = check_mesh(soup);
  EXPECT_FALSE(r.closed);
  EXPECT_EQ(r.boundary_edges, 36u);
  EXPECT_FALSE(r.valid);
  EXPECT_TRUE(check_mesh(test::welded(soup)).valid);
}

TEST(MeshValidity, BadIndexAndNaNAreInvalid) {
  core::TriangleMesh m = test::unit_tetrahedron();
  m.triangles.push_back({0, 1, 9});
  EXPECT_EQ(check_mesh(m).bad_indices, 1u);
  EXPECT_FALSE(check_mesh(m).valid);
  core::TriangleMesh n = test::unit_tetrahedron();
  n.vertices[2].y() = std::nan("");
  EXPECT_EQ(check_mesh(n).non_finite_vertices, 1u);
  EXPECT_FALSE(check_mesh(n).valid);
  EXPECT_FALSE(check_mesh(core::TriangleMesh{}).valid);
}

}  // namespace
}  // namespace screwmesh::mesh
