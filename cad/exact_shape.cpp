#include "exact_shape.h"

#include <cmath>
#include <string>
#include <vector>

#include <BRepAlgoAPI_Cut.hxx>
#include <BRepAlgoAPI_Fuse.hxx>
#include <BRepBuilderAPI_MakeFace.hxx>
#include <BRepBuilderAPI_MakePolygon.hxx>
#include <BRepBuilderAPI_Transform.hxx>
#include <BRepBuilderAPI_MakeSolid.hxx>
#include <BRepBuilderAPI_Sewing.hxx>
#include <BRepCheck_Analyzer.hxx>
#include <BRepLib.hxx>
#include <BRepPrimAPI_MakeCylinder.hxx>
#include <BRepPrimAPI_MakeRevol.hxx>
#include <ShapeUpgrade_UnifySameDomain.hxx>
#include <TopExp_Explorer.hxx>
#include <TopTools_ListOfShape.hxx>
#include <TopoDS.hxx>
#include <gp_Ax2.hxx>
#include <gp_Trsf.hxx>

#include "hull_shape.h"
#include "screwmesh/core/error.h"

namespace screwmesh::cad {
namespace {

gp_Pnt point(const geom::Vec3& p) { return {p.x(), p.y(), p.z()}; }
gp_Dir direction(const geom::Vec3& d) { return {d.x(), d.y(), d.z()}; }

[[noreturn]] void fail(const StepSolid& s, const std::string& why) { throw core::Error(core::ErrorKind::internal, "solid " + s.name + ": " + why); }

// The rod as OCCT's exact cylinder: one cylindrical face and two planar discs.
TopoDS_Shape rod_shape(const geom::RoundRod& r) {
  const geom::Vec3 axis = r.to - r.from;
  return BRepPrimAPI_MakeCylinder(gp_Ax2(point(r.from), direction(axis)), r.radius, axis.norm()).Shape();
}

// The profile drawn in the half-plane of any_perpendicular(axis) and turned a full turn: each
// segment at constant z turns into a plane, at constant r a cylinder, otherwise a cone — the
// surfaces the mesh's rings of vertices approximate (its radii are these, or circumscribe them at
// a bore). lathe_mesh's phase only turns the polygon, so it has no counterpart here.
TopoDS_Shape revolved_shape(const geom::RevolvedProfile& p, const StepSolid& s) {
  const geom::Vec3 e = geom::any_perpendicular(p.axis);
  BRepBuilderAPI_MakePolygon polygon;
  for (const geom::ProfilePoint& q : p.points) polygon.Add(point(p.origin + q.z * p.axis + q.r * e));
  polygon.Close();
  if (!polygon.IsDone()) fail(s, "a turned profile is no closed polygon");
  BRepBuilderAPI_MakeFace face(polygon.Wire(), true);
  if (!face.IsDone()) fail(s, "a turned profile is no plane face");
  BRepPrimAPI_MakeRevol revol(face.Face(), gp_Ax1(point(p.origin), direction(p.axis)), 2.0 * M_PI);
  if (!revol.IsDone()) fail(s, "a turned profile does not turn");
  return revol.Shape();
}

// The polyhedron as planar faces sewn into one closed shell, its solid turned outward.
TopoDS_Shape polyhedron_shape(const geom::PlanarPolyhedron& p, const StepSolid& s) {
  BRepBuilderAPI_Sewing sewing(1e-7);
  for (const std::vector<int>& f : p.faces) {
    BRepBuilderAPI_MakePolygon loop;
    for (const int v : f) loop.Add(point(p.vertices.at(std::size_t(v))));
    loop.Close();
    BRepBuilderAPI_MakeFace face(loop.Wire(), true);
    if (!loop.IsDone() || !face.IsDone()) fail(s, "a polyhedron's face is no plane polygon");
    sewing.Add(face.Face());
  }
  sewing.Perform();
  const TopoDS_Shape sewn = sewing.SewedShape();
  if (sewn.ShapeType() != TopAbs_SHELL) fail(s, "a polyhedron's faces do not close one shell");
  TopoDS_Solid solid = BRepBuilderAPI_MakeSolid(TopoDS::Shell(sewn)).Solid();
  BRepLib::OrientClosedSolid(solid);
  return solid;
}

// The one solid of a shape, or a failure naming the solid.
TopoDS_Solid only_solid(const TopoDS_Shape& shape, const StepSolid& s) {
  TopoDS_Solid found;
  int n = 0;
  for (TopExp_Explorer x(shape, TopAbs_SOLID); x.More(); x.Next(), ++n) found = TopoDS::Solid(x.Current());
  if (n != 1) fail(s, "the fusion gives " + std::to_string(n) + " solids, not one");
  return found;
}

// One boolean for all pieces (OCCT's general fuse meets them all at once), then faces of one
// plane or cylinder merged, so that a rod's cylinder across a knee is one face.
TopoDS_Shape fused(const std::vector<TopoDS_Shape>& pieces, const StepSolid& s) {
  if (pieces.size() == 1) return pieces.front();
  TopTools_ListOfShape arguments, tools;
  arguments.Append(pieces.front());
  for (std::size_t k = 1; k < pieces.size(); ++k) tools.Append(pieces[k]);
  BRepAlgoAPI_Fuse fuse;
  fuse.SetArguments(arguments);
  fuse.SetTools(tools);
  fuse.SetRunParallel(false);  // the writer runs one file at a time; parts run beside it
  fuse.Build();
  if (!fuse.IsDone() || fuse.HasErrors()) fail(s, "OpenCASCADE's fusion failed");
  ShapeUpgrade_UnifySameDomain unify(fuse.Shape(), true, true, false);
  unify.Build();
  return unify.Shape();
}

// The solid less its holes, in one boolean, faces of one surface merged.
TopoDS_Shape cut(const TopoDS_Shape& shape, const StepSolid& s) {
  if (s.solid.holes.empty()) return shape;
  TopTools_ListOfShape arguments, tools;
  arguments.Append(shape);
  for (const geom::ConvexHullSolid& h : s.solid.holes) tools.Append(hull_shape(h, s.name));
  BRepAlgoAPI_Cut cutter;
  cutter.SetArguments(arguments);
  cutter.SetTools(tools);
  cutter.SetRunParallel(false);
  cutter.Build();
  if (!cutter.IsDone() || cutter.HasErrors()) fail(s, "OpenCASCADE's cut of its holes failed");
  ShapeUpgrade_UnifySameDomain unify(cutter.Shape(), true, true, false);
  unify.Build();
  return unify.Shape();
}

gp_Trsf trsf(const geom::RigidTransform& t) {
  const geom::Mat3& r = t.rotation;
  gp_Trsf out;
  out.SetValues(r(0, 0), r(0, 1), r(0, 2), t.translation.x(), r(1, 0), r(1, 1), r(1, 2), t.translation.y(), r(2, 0),
                r(2, 1), r(2, 2), t.translation.z());
  return out;
}

}  // namespace

TopoDS_Solid exact_shape(const StepSolid& s) {
  std::vector<TopoDS_Shape> pieces;
  for (const geom::RoundRod& r : s.solid.rods) pieces.push_back(rod_shape(r));
  for (const geom::RevolvedProfile& p : s.solid.lathes) pieces.push_back(revolved_shape(p, s));
  for (const geom::PlanarPolyhedron& p : s.solid.polyhedra) pieces.push_back(polyhedron_shape(p, s));
  for (const geom::ConvexHullSolid& h : s.solid.hulls) pieces.push_back(hull_shape(h, s.name));
  if (pieces.empty()) fail(s, "no rod, turned profile, polyhedron or hull");
  const TopoDS_Shape placed = BRepBuilderAPI_Transform(cut(fused(pieces, s), s), trsf(s.placement), true).Shape();
  const TopoDS_Solid solid = only_solid(placed, s);
  if (!BRepCheck_Analyzer(solid).IsValid()) fail(s, "OpenCASCADE's BRepCheck finds the solid invalid");
  return solid;
}

}  // namespace screwmesh::cad
