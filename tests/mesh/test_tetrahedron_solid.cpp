// The Bennett tetrahedron as a solid and as a fused edge frame.
#include <gtest/gtest.h>

#include "random_geometry.h"
#include "refused_argument.h"
#include "screwmesh/geom/bennett_linkage.h"
#include "screwmesh/geom/rr_synthesis.h"
#include "screwmesh/core/error.h"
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
  EXPECT_THROW(tetrahedron_solid(flat), core::InputError);
  EXPECT_EQ(test::refused_argument([&] { tetrahedron_solid(flat); }), "vertices");
  const std::array<Vec3, 4> nan{Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0, 1, 0), Vec3(0, 0, std::nan(""))};
  EXPECT_THROW(tetrahedron_solid(nan), core::InputError);
  EXPECT_EQ(test::refused_argument([&] { tetrahedron_solid(nan); }), "vertices[3]");
}

TEST(TetrahedronFrame, FusedRodsAreOneValidSolidOfGenusThree) {
  test::RandomGeometry rnd(32);
  for (int i = 0; i < 4; ++i) {
    const auto p = random_tetrahedron(rnd, 40);
    const double r = rnd.uniform(0.8, 2.5), e = 0.1;
    const MeshValidity v = check_mesh(tetrahedron_frame(p, r, e));
    ASSERT_TRUE(v.valid) << i;
    ASSERT_EQ(v.components, 1u);
    // The edge graph has 6 − 4 + 1 independent cycles; the nodes hide where rods overlap.
    ASSERT_EQ(v.genus, 3);
    // Between the rods' volume outside the nodes and the sum of rods and nodes.
    double rods = 0, edges = 0;
    const int n = circle_segments(r, e);
    for (int a = 0; a < 4; ++a)
      for (int b = a + 1; b < 4; ++b) {
        rods += check_mesh(rod_mesh(p[a], p[b], r, n)).volume;
        edges += (p[a] - p[b]).norm();
      }
    double node = 0, nodes = 0;
    for (int k = 0; k < 4; ++k) {
      const double rk = tetrahedron_node_radius(p, k, r);
      node = std::max(node, rk);
      nodes += 4.0 / 3 * M_PI * rk * rk * rk;
    }
    ASSERT_LT(v.volume, rods + nodes);
    ASSERT_GT(v.volume, rods * (1 - 2 * node * 6 / edges));
  }
}

// The vertices of Yu's tetrahedron (half diagonals a, b, height c, angle κ between the diagonals;
// Perez Gracia §4.6): A, D and their half-turn images C, B about the z axis.
std::array<Vec3, 4> yu_tetrahedron(double a, double b, double c, double kappa, double scale) {
  const Vec3 A(a * std::cos(kappa / 2), a * std::sin(kappa / 2), -c / 2), D(b * std::cos(kappa / 2), -b * std::sin(kappa / 2), c / 2);
  return {scale * A, scale * D, scale * Vec3(-A.x(), -A.y(), A.z()), scale * Vec3(-D.x(), -D.y(), D.z())};
}

// No triangle whose corners, stored as floats (STL, 3MF, glb), span no area.
std::size_t float_degenerate_triangles(const core::TriangleMesh& m) {
  std::size_t n = 0;
  for (const auto& t : m.triangles) {
    const Vec3 a = m.vertices[t[0]].cast<float>().cast<double>(), b = m.vertices[t[1]].cast<float>().cast<double>(),
               c = m.vertices[t[2]].cast<float>().cast<double>();
    n += (b - a).cross(c - a).squaredNorm() == 0.0;
  }
  return n;
}

// A Bennett tetrahedron is symmetric under a half turn, which lines its rods and nodes up with one
// another's facets: the frame once came out self-intersecting at 50 and 100 mm and with
// float-degenerate slivers at 20 and 200 mm (Tsai-Roth). Any scale must give one valid solid of
// genus 3 that survives being stored as floats.
TEST(TetrahedronFrame, SymmetricTetrahedraAtAnyScaleGiveValidFloatSafeFrames) {
  test::RandomGeometry rnd(33);
  std::vector<std::array<Vec3, 4>> cases;
  // The Tsai-Roth linkage in the world frame, where `screwmesh run` builds it (the failing cases).
  const geom::RRSynthesis syn = geom::synthesize_rr(
      {Vec3(0, 0, 1), Vec3(0, 0, 0), 40 * M_PI / 180, 0.8, geom::ScrewKind::screw},
      {Vec3(0.5, 0, 0.8660254037844386), Vec3(0, 1, 0), 70 * M_PI / 180, 0.6, geom::ScrewKind::screw});
  for (double k : {20.0, 50.0, 100.0, 200.0}) {
    const auto sc = [k](const geom::Line& l) { return geom::Line{l.direction, k * l.moment}; };
    const auto &d1 = syn.dyads[0].world, &d2 = syn.dyads[1].world;
    const auto linkage = geom::BennettLinkage::from_dyads(sc(d1.fixed_axis), sc(d1.moving_axis),
                                                          sc(d2.fixed_axis), sc(d2.moving_axis), 1e-7);
    cases.push_back(linkage.at(linkage.reference_angle).feet);
  }
  while (cases.size() < 10) {
    auto p = yu_tetrahedron(rnd.uniform(0.5, 2), rnd.uniform(0.5, 2), rnd.uniform(0.3, 2),
                            rnd.uniform(0.4, 2.8), std::pow(10.0, rnd.uniform(1, 2.7)));
    if (cases.size() % 2) {  // half of them placed anywhere
      const geom::RigidTransform place = rnd.transform(100.0);
      for (auto& x : p) x = place.apply_point(x);
    }
    double shortest = INFINITY, longest = 0;
    for (int i = 0; i < 4; ++i)
      for (int j = i + 1; j < 4; ++j) {
        shortest = std::min(shortest, (p[i] - p[j]).norm());
        longest = std::max(longest, (p[i] - p[j]).norm());
      }
    if (shortest > 0.25 * longest) cases.push_back(p);
  }
  int built = 0;
  for (std::size_t i = 0; i < cases.size(); ++i) {
    const auto& p = cases[i];
    double longest = 0;
    for (int a = 0; a < 4; ++a)
      for (int b = a + 1; b < 4; ++b) longest = std::max(longest, (p[a] - p[b]).norm());
    const double r = std::max(0.012 * longest, 0.6);
    core::TriangleMesh m;
    try {
      m = tetrahedron_frame(p, r, 0.05);
    } catch (const core::InputError&) {
      continue;  // nodes that fill an edge: refused, tested below
    }
    const MeshValidity v = check_mesh(m);
    ASSERT_TRUE(v.valid) << i << " self-intersecting " << v.self_intersecting;
    EXPECT_EQ(v.components, 1u) << i;
    EXPECT_EQ(v.genus, 3) << i;  // nodes hide every rod-rod overlap: no extra tunnel
    EXPECT_EQ(float_degenerate_triangles(m), 0u) << i;
    ++built;
  }
  EXPECT_GE(built, 8);
}

TEST(TetrahedronFrame, ShortEdgeIsRefused) {
  const std::array<Vec3, 4> p{Vec3(0, 0, 0), Vec3(2, 0, 0), Vec3(0, 20, 0), Vec3(0, 0, 20)};
  EXPECT_THROW(tetrahedron_frame(p, 1.0, 0.05), core::InputError);
  EXPECT_EQ(test::refused_argument([&] { tetrahedron_frame(p, 1.0, 0.05); }), "rod_radius");
}

TEST(TetrahedronFrame, RefusesBadSizesNamingTheArgument) {
  const std::array<Vec3, 4> p{Vec3(0, 0, 0), Vec3(20, 0, 0), Vec3(0, 20, 0), Vec3(0, 0, 20)};
  EXPECT_EQ(test::refused_argument([&] { tetrahedron_frame(p, 0.0, 0.05); }), "rod_radius");
  EXPECT_EQ(test::refused_argument([&] { tetrahedron_frame(p, 1.0, -1.0); }), "chordal_error");
  EXPECT_EQ(test::refused_argument([&] { tetrahedron_frame(p, 1.0, 0.05, 0.5); }), "node_radius_ratio");
}

}  // namespace
}  // namespace screwmesh::mesh
