// cad::write_step on solids whose exact numbers are known: a rod is one cylinder and two discs of
// volume π r² L; a turned annulus is a ring of volume π (R² − r²) w; a placement moves the solid.
#include <cmath>

#include <BRepAdaptor_Surface.hxx>
#include <BRepCheck_Analyzer.hxx>
#include <BRepGProp.hxx>
#include <GProp_GProps.hxx>
#include <TopExp_Explorer.hxx>
#include <TopoDS.hxx>
#include <gtest/gtest.h>

#include "screwmesh/cad/step_writer.h"
#include "step_run.h"

namespace screwmesh::test {
namespace {

GProp_GProps props(const TopoDS_Shape& s) {
  GProp_GProps p;
  BRepGProp::VolumeProperties(s, p);
  return p;
}

TEST(StepWriter, ARodIsOneCylinderAndTwoDiscsOfItsExactVolume) {
  cad::StepSolid rod{"rod", {}};
  rod.solid.rods.push_back({{1, 2, 3}, {1, 2, 13}, 2.0});
  const Written w = write_and_read({rod}, "rod");
  ASSERT_FALSE(w.shape.IsNull());
  EXPECT_TRUE(BRepCheck_Analyzer(w.shape).IsValid());
  int planes = 0, cylinders = 0, others = 0;
  for (TopExp_Explorer x(w.shape, TopAbs_FACE); x.More(); x.Next()) {
    const GeomAbs_SurfaceType t = BRepAdaptor_Surface(TopoDS::Face(x.Current())).GetType();
    (t == GeomAbs_Plane ? planes : t == GeomAbs_Cylinder ? cylinders : others)++;
  }
  EXPECT_EQ(planes, 2);
  EXPECT_EQ(cylinders, 1);
  EXPECT_EQ(others, 0);
  const GProp_GProps p = props(w.shape);
  EXPECT_NEAR(p.Mass(), M_PI * 4.0 * 10.0, 1e-9 * p.Mass());
  EXPECT_NEAR(p.CentreOfMass().Z(), 8.0, 1e-9);
  EXPECT_NE(w.bytes.find("MANIFOLD_SOLID_BREP('rod'"), std::string::npos);
}

TEST(StepWriter, APlacedTurnedAnnulusIsARingOfItsExactVolumeWhereThePlacementPutsIt) {
  cad::StepSolid ring{"ring", {}};
  ring.solid.lathes.push_back({{0, 0, 0}, {0, 0, 1}, {{1.5, -1, true}, {4, -1}, {4, 1}, {1.5, 1, true}}});
  ring.placement = geom::RigidTransform::rotation_about({{1, 0, 0}, {0, 0, 0}}, M_PI / 2);
  ring.placement.translation = {5, 0, 0};
  const Written w = write_and_read({ring}, "ring");
  ASSERT_FALSE(w.shape.IsNull());
  EXPECT_TRUE(BRepCheck_Analyzer(w.shape).IsValid());
  const GProp_GProps p = props(w.shape);
  EXPECT_NEAR(p.Mass(), M_PI * (16.0 - 2.25) * 2.0, 1e-9 * p.Mass());
  EXPECT_NEAR(p.CentreOfMass().X(), 5.0, 1e-9);
  // Turned about +X by 90°, the ring's axis is −Y: its moment about Y (gp_Mat counts from 1) is
  // the axial one, m (R² + r²) / 2, against m (3 (R² + r²) + w²) / 12 across.
  const gp_Mat m = p.MatrixOfInertia();
  EXPECT_GT(m(2, 2), 1.5 * m(3, 3));
  EXPECT_NEAR(cad::exact_volume(ring), p.Mass(), 1e-9 * p.Mass());
}

TEST(StepWriter, TwoRodsFuseIntoOneSolidAndTheSameSolidsWriteTheSameBytes) {
  cad::StepSolid cross{"cross", {}};
  cross.solid.rods.push_back({{-5, 0, 0}, {5, 0, 0}, 1.0});
  cross.solid.rods.push_back({{0, -5, 0}, {0, 5, 0}, 1.0});
  const Written a = write_and_read({cross}, "cross"), b = write_and_read({cross}, "cross");
  int solids = 0;
  for (TopExp_Explorer x(a.shape, TopAbs_SOLID); x.More(); x.Next()) ++solids;
  EXPECT_EQ(solids, 1);
  // Two rods of length 10 less their common Steinmetz solid (16/3 r³).
  EXPECT_NEAR(props(a.shape).Mass(), 2 * M_PI * 10.0 - 16.0 / 3.0, 1e-6);
  EXPECT_TRUE(a.bytes == b.bytes);
}

TEST(StepWriter, APolyhedronIsItsPlanarFacesAndItsExactVolumeWhicheverWayItsFacesTurn) {
  // The tetrahedron (0,0,0), (3,0,0), (0,4,0), (0,0,5): volume 3·4·5 / 6 = 10, centroid (3/4, 1, 5/4).
  geom::PlanarPolyhedron tet{{{0, 0, 0}, {3, 0, 0}, {0, 4, 0}, {0, 0, 5}}, {{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}}};
  for (const bool inward : {false, true}) {
    if (inward)
      for (auto& f : tet.faces) std::swap(f[1], f[2]);
    cad::StepSolid s{"tetrahedron", {}};
    s.solid.polyhedra.push_back(tet);
    const Written w = write_and_read({s}, "tetrahedron");
    ASSERT_FALSE(w.shape.IsNull());
    EXPECT_TRUE(BRepCheck_Analyzer(w.shape).IsValid());
    int planes = 0, others = 0;
    for (TopExp_Explorer x(w.shape, TopAbs_FACE); x.More(); x.Next())
      (BRepAdaptor_Surface(TopoDS::Face(x.Current())).GetType() == GeomAbs_Plane ? planes : others)++;
    EXPECT_EQ(planes, 4);
    EXPECT_EQ(others, 0);
    const GProp_GProps p = props(w.shape);
    EXPECT_NEAR(p.Mass(), 10.0, 1e-9) << inward;
    EXPECT_NEAR(p.CentreOfMass().Y(), 1.0, 1e-9) << inward;
  }
}

}  // namespace
}  // namespace screwmesh::test
