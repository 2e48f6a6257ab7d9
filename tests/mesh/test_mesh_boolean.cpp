// Unions and differences by corefinement: valid results with the volumes of the set operations.
#include <gtest/gtest.h>

#include "mesh_fixtures.h"
#include "random_geometry.h"
#include "screwmesh/core/error.h"
#include "screwmesh/mesh/mesh_difference.h"
#include "screwmesh/mesh/mesh_union.h"
#include "screwmesh/mesh/mesh_validity.h"
#include "screwmesh/mesh/rod_mesh.h"
#include "screwmesh/mesh/sphere_mesh.h"
#include "screwmesh/geom/vec.h"

namespace screwmesh::mesh {
namespace {

using geom::Vec3;
using test::box_at;

TEST(MeshUnion, OverlappingCubesGiveTheUnionVolume) {
  const auto a = box_at(Vec3::Zero(), Vec3::Ones());
  const auto b = box_at(Vec3(0.5, 0.4, 0.3), Vec3::Ones());
  const auto u = mesh_union(a, b);
  const MeshValidity v = check_mesh(u);
  EXPECT_TRUE(v.valid);
  EXPECT_EQ(v.components, 1u);
  EXPECT_NEAR(v.volume, 2.0 - 0.5 * 0.6 * 0.7, 1e-12);
  EXPECT_EQ(a.vertices.size(), 8u);  // inputs untouched
}

TEST(MeshUnion, CoplanarFacesAndDisjointSolids) {
  // Two boxes sharing part of a face, and a third far away.
  const auto u = mesh_union({box_at(Vec3::Zero(), Vec3::Ones()), box_at(Vec3(1, 0.5, 0), Vec3(1, 1, 1)),
                             box_at(Vec3(5, 5, 5), Vec3(1, 2, 3))});
  const MeshValidity v = check_mesh(u);
  EXPECT_TRUE(v.valid);
  EXPECT_EQ(v.components, 2u);
  EXPECT_NEAR(v.volume, 1 + 1 + 6, 1e-12);
}

TEST(MeshUnion, RandomRodStarsAreValid) {
  test::RandomGeometry rnd(21);
  for (int i = 0; i < 10; ++i) {
    const Vec3 c = rnd.vec(20);
    std::vector<core::TriangleMesh> parts{sphere_mesh(c, 3.0, 24)};
    double sum = 0;
    for (int k = 0; k < 4; ++k) {
      parts.push_back(rod_mesh(c, c + rnd.unit() * rnd.uniform(10, 30), rnd.uniform(0.8, 2.0), 16, rnd.uniform(0, 6)));
      sum += check_mesh(parts.back()).volume;
    }
    const MeshValidity v = check_mesh(mesh_union(parts));
    ASSERT_TRUE(v.valid) << i;
    ASSERT_EQ(v.components, 1u);
    ASSERT_LT(v.volume, sum + check_mesh(parts[0]).volume);
    ASSERT_GT(v.volume, 0.5 * sum);
  }
}

TEST(MeshUnion, RefusesANonManifoldInput) {
  auto open = box_at(Vec3::Zero(), Vec3::Ones());
  const auto welded = test::welded(test::appended(open, box_at(Vec3(1, 1, 0), Vec3::Ones())));
  try {
    (void)mesh_union(welded, box_at(Vec3(3, 0, 0), Vec3::Ones()));
    FAIL() << "a non-manifold input was united";
  } catch (const std::exception& e) {  // as the command line catches it (cli/main.cpp)
    EXPECT_EQ(core::exit_code(e), 1);  // an internal failure: the user's input was no mesh
    EXPECT_EQ(core::one_line(e.what(), core::exit_code(e)), "mesh_union: input is not an oriented 2-manifold");
  }
}

TEST(MeshDifference, DrilledCubeHasGenusOneAndTheRemainingVolume) {
  const auto cube = box_at(Vec3::Zero(), Vec3::Constant(10));
  const auto drill = rod_mesh(Vec3(5, 5, -1), Vec3(5, 5, 11), 2.0, 32);
  const MeshValidity v = check_mesh(mesh_difference(cube, {drill}));
  EXPECT_TRUE(v.valid);
  EXPECT_EQ(v.genus, 1);
  const double prism = 0.5 * 32 * 4.0 * std::sin(2 * M_PI / 32);  // per unit length
  EXPECT_NEAR(v.volume, 1000 - 10 * prism, 1e-9);
}

TEST(MeshDifference, CavityInsideGivesTwoShells) {
  const auto v = check_mesh(mesh_difference(box_at(Vec3::Zero(), Vec3::Constant(3)), {box_at(Vec3::Ones(), Vec3::Ones())}));
  EXPECT_TRUE(v.valid);
  EXPECT_EQ(v.components, 2u);
  EXPECT_NEAR(v.volume, 26, 1e-12);
}

}  // namespace
}  // namespace screwmesh::mesh
