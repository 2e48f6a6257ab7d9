// cad::write_step on convex hulls of a rod (or a ball) and points — a bolted kit's keeled pieces:
// valid and closed, and of the volume of the hull of the same rod's circles sampled finely
// (CGAL's convex_hull_3), which lies inside the exact hull and within 0.05 % of it.
#include <cmath>

#include <BRepAdaptor_Surface.hxx>
#include <BRepCheck_Analyzer.hxx>
#include <BRepGProp.hxx>
#include <GProp_GProps.hxx>
#include <TopExp_Explorer.hxx>
#include <TopoDS.hxx>
#include <gtest/gtest.h>

#include "screwmesh/cad/step_writer.h"
#include "screwmesh/mesh/convex_hull.h"
#include "screwmesh/mesh/mesh_validity.h"
#include "step_run.h"

namespace screwmesh::test {
namespace {

using geom::Vec3;

// The volume of the hull of the rod's end circles (n points each, inscribed) or the ball's
// (latitude rings) and the points.
double sampled_volume(const geom::ConvexHullSolid& h, int n) {
  core::TriangleMesh m;
  const bool ball = (h.to - h.from).norm() < 1e-12;
  const Vec3 u = ball ? Vec3::UnitZ() : Vec3((h.to - h.from).normalized());
  const Vec3 e1 = geom::any_perpendicular(u), e2 = u.cross(e1);
  for (int k = 0; k < n; ++k) {
    const double t = 2 * M_PI * k / n;
    if (ball) {
      for (int j = 1; j < n / 2; ++j) {
        const double p = M_PI * j / (n / 2);
        m.vertices.push_back(h.from + h.radius * (std::cos(p) * u + std::sin(p) * (std::cos(t) * e1 + std::sin(t) * e2)));
      }
    } else {
      for (const Vec3& c : {h.from, h.to}) m.vertices.push_back(c + h.radius * (std::cos(t) * e1 + std::sin(t) * e2));
    }
  }
  if (ball) m.vertices.push_back(h.from + h.radius * u), m.vertices.push_back(h.from - h.radius * u);
  for (const Vec3& p : h.points) m.vertices.push_back(p);
  return mesh::check_mesh(mesh::convex_hull(m)).volume;
}

struct Read {
  TopoDS_Shape shape;
  int others = 0, solids = 0;
};

Read written(const geom::ConvexHullSolid& h) {
  cad::StepSolid s{"hull", {}};
  s.solid.hulls.push_back(h);
  Read r{write_and_read({s}, "hull").shape};
  for (TopExp_Explorer x(r.shape, TopAbs_SOLID); x.More(); x.Next()) ++r.solids;
  for (TopExp_Explorer x(r.shape, TopAbs_FACE); x.More(); x.Next()) {
    const GeomAbs_SurfaceType t = BRepAdaptor_Surface(TopoDS::Face(x.Current())).GetType();
    if (t != GeomAbs_Plane && t != GeomAbs_Cylinder && t != GeomAbs_Cone && t != GeomAbs_Sphere) ++r.others;
  }
  return r;
}

void expect_hull(const geom::ConvexHullSolid& h, const std::string& what) {
  const Read r = written(h);
  ASSERT_FALSE(r.shape.IsNull()) << what;
  EXPECT_TRUE(BRepCheck_Analyzer(r.shape).IsValid()) << what;
  EXPECT_EQ(r.solids, 1) << what;
  GProp_GProps p;
  BRepGProp::VolumeProperties(r.shape, p);
  const double sampled = sampled_volume(h, (h.to - h.from).norm() < 1e-12 ? 240 : 720);
  EXPECT_NEAR(p.Mass(), sampled, 5e-4 * p.Mass()) << what;
  EXPECT_GT(p.Mass(), sampled) << what;
}

// A rod's two points: its ends moved by one offset.
geom::ConvexHullSolid keeled(const Vec3& a, const Vec3& b, double r, const Vec3& k) { return {a, b, r, {a + k, b + k}}; }

TEST(StepHulls, ARodWithAKeelSquareToItIsATeardropPrism) {
  const geom::ConvexHullSolid h = keeled({0, 0, 0}, {0, 0, 4}, 3.0, {0, -4.2, 0});
  expect_hull(h, "teardrop");
  // Its section: the circle's 2π − 2w arc and the two tangents, w = acos(r / d).
  const double w = std::acos(3.0 / 4.2), area = 3.0 * 3.0 * (M_PI - w) + 3.0 * 4.2 * std::sin(w);
  EXPECT_NEAR(cad::exact_volume({"teardrop", {{}, {}, {}, {h}, {}}}), 4 * area, 1e-7 * area);
}

TEST(StepHulls, ARodWithAKeelCutFlatIsATruncatedTeardropPrism) {
  geom::ConvexHullSolid h{{0, 0, 0}, {0, 0, 4}, 3.0, {}};
  for (const double z : {0.0, 4.0})
    for (const double x : {-1.0, 1.0}) h.points.push_back({x, -3.6, z});
  expect_hull(h, "flat");
}

TEST(StepHulls, ASlantedKeelMakesObliqueConesAtTheEnds) {
  expect_hull(keeled({0, 0, 0}, {0, 0, 6}, 1.0, {0, -1.3, 0.9}), "slanted, outside");
  expect_hull(keeled({0, 0, 0}, {0, 0, 2.8}, 1.0, {0, -0.26, -1.6}), "steep: a cone over a whole end");
  expect_hull(keeled({0, 0, 0}, {0, 0, 6}, 1.0, {0, -0.6, -1.5}), "steep");
}

// Pieces of the default sample's kit, in the build pose's frame.
TEST(StepHulls, TheDefaultKitsPieces) {
  expect_hull({{-17.774421666320912, 27.553329970874721, 6.5571406572965074},
               {-15.367011497770738, 29.004588830687602, 9.4573829180470348},
               3.3658,
               {{-20.637538148879855, 27.473938596990422, 8.9734605845789961},
                {-18.230127980329684, 28.925197456803303, 11.873702845329523},
                {-20.584714422946256, 29.684210164036408, 7.8236102378158083},
                {-18.177304254396084, 31.135469023849289, 10.723852498566336}}},
              "a boss cut flat");
  expect_hull({{-19.230598309541584, 22.118212719645125, 6.9768666193563256},
               {-19.255551682487205, 24.599646162754841, 5.7558895604730882},
               1.00974,
               {{-19.426380520668452, 20.756899330023465, 7.8205706907966128},
                {-19.451333893614073, 23.23833277313318, 6.5995936319133754}}},
              "a steep rod");
}

TEST(StepHulls, AKeelNarrowingToATip) {
  geom::ConvexHullSolid h = keeled({0, 0, 0}, {0, 0, 4}, 3.0, {0, -4.2, 0});
  h.points.push_back({0.8, -6.9, 1.3});
  expect_hull(h, "tip");
}

TEST(StepHulls, ABallAndAPointAreASphereAndItsTangentCone) {
  expect_hull({{1, 2, 3}, {1, 2, 3}, 1.1, {{1, 2, 1.4}}}, "knee");
}

}  // namespace
}  // namespace screwmesh::test
