// The Bennett tetrahedron as a solid and as a fused edge frame.
#include <gtest/gtest.h>

#include "random_geometry.h"
#include "screwmesh/geom/input_error.h"
#include "screwmesh/mesh/chordal_segments.h"
#include "screwmesh/mesh/mesh_validity.h"
#include "screwmesh/mesh/rod_mesh.h"
#include "screwmesh/mesh/tetrahedron_solid.h"

namespace screwmesh::mesh {
namespace {

using geom::Vec3;

std::array<Vec3, 4> random_tetrahedron(test::RandomGeometry& rnd, double scale) {
  while (true) {
    std::array<Vec3, 4> p{rnd.vec(scale), rnd.vec(scale), rnd.vec(scale), rnd.vec(scale)};
    double shortest = INFINITY;
    for (int i = 0; i < 4; ++i)
      for (int j = i + 1; j < 4; ++j) shortest = std::min(shortest, (p[i] - p[j]).norm());
    const double six_v = std::abs((p[1] - p[0]).dot((p[2] - p[0]).cross(p[3] - p[0])));
    if (shortest > 0.4 * scale && six_v > 0.05 * scale * scale * scale) return p;
  }
}

TEST(TetrahedronSolid, ValidWithTheDeterminantVolumeInEitherOrder) {
  test::RandomGeometry rnd(31);
  for (int i = 0; i < 50; ++i) {
    auto p = random_tetrahedron(rnd, 40);
    const double v = std::abs((p[1] - p[0]).dot((p[2] - p[0]).cross(p[3] - p[0]))) / 6;
    if (i % 2) std::swap(p[0], p[3]);
    const MeshValidity r = check_mesh(tetrahedron_solid(p));
    ASSERT_TRUE(r.valid) << i;
    ASSERT_NEAR(r.volume, v, 1e-12 * v);
  }
}

TEST(TetrahedronSolid, CoplanarVerticesAreRefused) {
  const std::array<Vec3, 4> flat{Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0, 1, 0), Vec3(1, 1, 1e-12)};
  EXPECT_THROW(tetrahedron_solid(flat), geom::InputError);
  const std::array<Vec3, 4> nan{Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0, 1, 0), Vec3(0, 0, std::nan(""))};
  EXPECT_THROW(tetrahedron_solid(nan), geom::InputError);
}

TEST(TetrahedronFrame, FusedRodsAreOneValidSolidOfGenusThree) {
  test::RandomGeometry rnd(32);
  for (int i = 0; i < 4; ++i) {
    const auto p = random_tetrahedron(rnd, 40);
    const double r = rnd.uniform(0.8, 2.5), e = 0.1;
    const MeshValidity v = check_mesh(tetrahedron_frame(p, r, e));
    ASSERT_TRUE(v.valid) << i;
    ASSERT_EQ(v.components, 1u);
    // The edge graph has 6 − 4 + 1 independent cycles; rods meeting at a sharp angle may add a
    // small tunnel next to a node.
    ASSERT_GE(v.genus, 3);
    // Between the rods' volume outside the nodes and the sum of rods and nodes.
    double rods = 0, edges = 0;
    const int n = circle_segments(r, e);
    for (int a = 0; a < 4; ++a)
      for (int b = a + 1; b < 4; ++b) {
        rods += check_mesh(rod_mesh(p[a], p[b], r, n)).volume;
        edges += (p[a] - p[b]).norm();
      }
    const double node = 1.35 * r, nodes = 4 * 4.0 / 3 * M_PI * node * node * node;
    ASSERT_LT(v.volume, rods + nodes);
    ASSERT_GT(v.volume, rods * (1 - 2 * node * 6 / edges));
  }
}

TEST(TetrahedronFrame, ShortEdgeIsRefused) {
  const std::array<Vec3, 4> p{Vec3(0, 0, 0), Vec3(2, 0, 0), Vec3(0, 20, 0), Vec3(0, 0, 20)};
  EXPECT_THROW(tetrahedron_frame(p, 1.0, 0.05), geom::InputError);
}

}  // namespace
}  // namespace screwmesh::mesh
