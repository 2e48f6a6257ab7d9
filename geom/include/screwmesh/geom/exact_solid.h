#pragma once
// ExactSolid: a solid as plain numbers that both a mesh and an exact CAD B-rep are built from —
// the union of round rods and of profiles turned about an axis — so that the two agree.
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

// The union of its rods and turned profiles (mm), in one frame.
struct ExactSolid {
  std::vector<RoundRod> rods;
  std::vector<RevolvedProfile> lathes;
};

}  // namespace screwmesh::geom
