// canonical_order: one order for one surface, however its vertices and triangles were numbered
// (issue 13: corefinement's output order followed heap addresses), with the orientation kept.
#include <algorithm>
#include <numeric>
#include <random>

#include <gtest/gtest.h>

#include "screwmesh/mesh/canonical_order.h"
#include "screwmesh/mesh/mesh_validity.h"
#include "screwmesh/mesh/sphere_mesh.h"
#include "screwmesh/geom/vec.h"

namespace screwmesh::mesh {
namespace {

// mesh with its vertices renumbered, its triangles shuffled and each turned by a random step.
core::TriangleMesh renumbered(const core::TriangleMesh& mesh, unsigned seed) {
  std::mt19937 rng(seed);
  std::vector<std::uint32_t> to(mesh.vertices.size());
  std::iota(to.begin(), to.end(), 0u);
  std::shuffle(to.begin(), to.end(), rng);
  core::TriangleMesh out;
  out.vertices.resize(mesh.vertices.size());
  for (std::size_t v = 0; v < to.size(); ++v) out.vertices[to[v]] = mesh.vertices[v];
  for (const auto& t : mesh.triangles) {
    std::array<std::uint32_t, 3> u{to[t[0]], to[t[1]], to[t[2]]};
    std::rotate(u.begin(), u.begin() + rng() % 3, u.end());
    out.triangles.push_back(u);
  }
  std::shuffle(out.triangles.begin(), out.triangles.end(), rng);
  return out;
}

TEST(CanonicalOrder, RenumberedCopiesOfOneSurfaceComeOutIdentical) {
  const core::TriangleMesh sphere = sphere_mesh(geom::Vec3(1, 2, 3), 4.0, 16);
  const core::TriangleMesh a = canonical_order(renumbered(sphere, 1)), b = canonical_order(renumbered(sphere, 2));
  EXPECT_EQ(a.vertices, b.vertices);
  EXPECT_EQ(a.triangles, b.triangles);
  EXPECT_NE(renumbered(sphere, 1).triangles, renumbered(sphere, 2).triangles);  // the inputs did differ
  EXPECT_TRUE(std::is_sorted(a.triangles.begin(), a.triangles.end()));
  const MeshValidity before = check_mesh(sphere), after = check_mesh(a);
  EXPECT_TRUE(after.valid);
  EXPECT_NEAR(after.volume, before.volume, 1e-12 * before.volume);  // outward still: orientation kept
}

}  // namespace
}  // namespace screwmesh::mesh
