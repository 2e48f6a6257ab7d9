#pragma once
// ExactSolid: a solid as plain numbers that both a mesh and an exact CAD B-rep are built from —
// the union of round rods, of profiles turned about an axis and of planar polyhedra — so that the
// two agree.
#include <vector>

#include "screwmesh/geom/vec.h"

namespace screwmesh::geom {

// A point of a turned profile: radius r from the axis and station z along it (mm). A bore point
// lies on a hole's wall, which a mesh circumscribes (so that an inscribed pin keeps its clearance).
struct ProfilePoint {
  double r = 0.0, z = 0.0;
  bool bore = false;
};

// The profile, counter-clockwise in the (r, z) half-plane, turned a full turn about the line
// through origin along the unit vector axis (z along it); closed by joining its last point to its
// first (lathe_mesh's conventions).
struct RevolvedProfile {
  Vec3 origin = Vec3::Zero(), axis = Vec3::UnitZ();
  std::vector<ProfilePoint> points;
};

// The round rod of the given radius (mm) from `from` to `to` (mm), with flat ends.
struct RoundRod {
  Vec3 from = Vec3::Zero(), to = Vec3::Zero();
  double radius = 0.0;
};

// A closed polyhedron with planar faces (mm): each face a loop of vertex indices,
// counter-clockwise seen from outside (a convex hull's facets, a tetrahedron's triangles).
struct PlanarPolyhedron {
  std::vector<Vec3> vertices;
  std::vector<std::vector<int>> faces;
};

// The convex hull (mm) of a flat-ended round rod from `from` to `to` (a ball where from = to) of
// the given radius and of points: a bolted kit link's keeled piece (ConvexPart and its keel), or
// the teardrop hole through its boss.
struct ConvexHullSolid {
  Vec3 from = Vec3::Zero(), to = Vec3::Zero();
  double radius = 0.0;
  std::vector<Vec3> points;
};

// The union of its rods, turned profiles, planar polyhedra and hulls, less its holes (mm), in
// one frame.
struct ExactSolid {
  std::vector<RoundRod> rods;
  std::vector<RevolvedProfile> lathes;
  std::vector<PlanarPolyhedron> polyhedra;
  std::vector<ConvexHullSolid> hulls;
  std::vector<ConvexHullSolid> holes;  // cut from the union
};

}  // namespace screwmesh::geom
