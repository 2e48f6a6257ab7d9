// The clearance coupon: pins and rings as turned profiles with rods for the rings' marks (the
// exact solids), lathed and fused by a union for the mesh.
#include "screwmesh/mesh/clearance_coupon.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "screwmesh/core/angle_units.h"
#include "screwmesh/core/error.h"
#include "screwmesh/mesh/chordal_segments.h"
#include "screwmesh/mesh/lathe_mesh.h"
#include "screwmesh/mesh/mesh_union.h"
#include "screwmesh/mesh/rod_mesh.h"
#include "screwmesh/mesh/transform_mesh.h"

namespace screwmesh::mesh {
namespace {

using geom::Vec3;

constexpr double kFoot = 0.8;       // vertical band of the collar and of the ring's bottom (mm)
constexpr double kRim = 0.8;        // vertical rim of the head (mm)
constexpr double kLip = 1.5;        // collar and head radius beyond the pin (mm)
constexpr double kWall = 5.0;       // ring's outer radius beyond the pin (mm)
constexpr double kDotRadius = 0.6;  // marks (mm)
constexpr double kDotHeight = 0.8;
constexpr double kDotInset = 0.35;  // from the ring's outer edge (mm)
constexpr double kGapBetween = 3.0;  // between neighbouring rings (mm)
// The dots' rings of vertices start off the lathe's reference direction (no coincident rays).
constexpr double kDotPhase = 0.2718;
// The cones' slope from horizontal: 2° steeper than FDM's 45°, because a ring's countersink is
// tessellated at exactly its slope (its polygon circumscribes the circle) and, at exactly 45°,
// rounding left some of its facets a hair steeper than 45° over the collar, which the
// printability analysis rightly counts as sagging onto it.
constexpr double kConeSlope = 47.0 * core::kRadiansPerDegree;

void check(const ClearanceCouponOptions& o) {
  if (o.clearances.empty()) throw core::InputError("clearances", "no clearance to make a joint for");
  for (std::size_t k = 0; k < o.clearances.size(); ++k)
    if (!(o.clearances[k] > 0 && o.clearances[k] <= 0.45))
      throw core::InputError(core::element("clearances", k), "must be in (0, 0.45] mm");
  if (!(o.pin_radius >= 1 && std::isfinite(o.pin_radius))) throw core::InputError("pin_radius", "must be >= 1 mm");
  if (!(o.bearing_length >= 0.8 && std::isfinite(o.bearing_length)))
    throw core::InputError("bearing_length", "must be >= 0.8 mm");
  if (!(o.chordal_error > 0 && std::isfinite(o.chordal_error)))
    throw core::InputError("chordal_error", "must be a length > 0");
}

// The heights of one joint (mm). The cones rise at kConeSlope (rise t = tan per unit of radius):
// the ring's countersinks follow the pin's collar and head at a horizontal offset
// s = g / sin(kConeSlope), i.e. at the normal gap g.
struct JointProfile {
  double r, hole, lip, outer, s;
  double cone_top, bearing_bottom, bearing_top, head_bottom, head_rim, top;
};

JointProfile profile_of(const CouponJoint& j, double bearing_length) {
  JointProfile p;
  p.r = j.pin_radius;
  p.hole = j.hole_radius;
  p.lip = p.r + kLip;
  p.outer = j.outer_radius;
  const double t = std::tan(kConeSlope);
  p.s = j.axial_gap / std::sin(kConeSlope);
  p.cone_top = kFoot + (p.lip - p.r) * t;                   // the collar's cone meets the pin
  p.bearing_bottom = kFoot + (p.lip + p.s - p.hole) * t;    // the lower countersink meets the hole
  p.bearing_top = p.bearing_bottom + bearing_length;
  p.head_bottom = p.bearing_top + (p.s - j.clearance) * t;  // the head's cone leaves the pin
  p.head_rim = p.head_bottom + (p.lip - p.r) * t;           // … and reaches its rim, level with the ring's top
  p.top = p.head_rim + kRim;
  return p;
}

// The pin: collar on the bed, shaft, head; a genus-0 profile from pole to pole.
geom::RevolvedProfile pin_of(const Vec3& at, const JointProfile& p) {
  return {at, Vec3::UnitZ(),
          {{0, 0}, {p.lip, 0}, {p.lip, kFoot}, {p.r, p.cone_top}, {p.r, p.head_bottom}, {p.lip, p.head_rim},
           {p.lip, p.top}, {0, p.top}}};
}

// The ring: its inner surfaces are bores (a mesh circumscribes them), so that against the
// inscribed pin every gap is at least its nominal value at every angle.
geom::RevolvedProfile ring_of(const Vec3& at, const JointProfile& p) {
  const double bottom_inner = p.lip + p.s, top_inner = p.lip + p.s;
  return {at, Vec3::UnitZ(),
          {{bottom_inner, 0, true}, {p.outer, 0}, {p.outer, p.head_rim}, {top_inner, p.head_rim, true},
           {p.hole, p.bearing_top, true}, {p.hole, p.bearing_bottom, true}, {bottom_inner, kFoot, true}}};
}

// A turned profile as a mesh of n segments: vertex radii, a bore's circumscribing its circle
// (radius / cos(π/n)).
core::TriangleMesh lathed(const geom::RevolvedProfile& p, int n) {
  const double k = 1.0 / std::cos(M_PI / n);
  std::vector<std::array<double, 2>> rz;
  for (const geom::ProfilePoint& q : p.points) rz.push_back({q.bore ? k * q.r : q.r, q.z});
  return lathe_mesh(p.origin, p.axis, rz, n);
}

// count dots on the ring's top, on a circle between its countersink and its outer edge: rods
// sunk 0.4 mm into it.
std::vector<geom::RoundRod> marks_of(const Vec3& at, const JointProfile& p, int count) {
  const double rm = p.outer - kDotRadius - kDotInset;
  const double step = (2 * kDotRadius + 0.8) / rm;  // 0.8 mm between dots
  std::vector<geom::RoundRod> dots;
  for (int d = 0; d < count; ++d) {
    const double phi = -0.5 * M_PI + (d - 0.5 * (count - 1)) * step;  // centred on −Y, the coupon's front
    const Vec3 c = at + Vec3(rm * std::cos(phi), rm * std::sin(phi), 0);
    dots.push_back({c + Vec3(0, 0, p.head_rim - 0.4), c + Vec3(0, 0, p.head_rim + kDotHeight), kDotRadius});
  }
  return dots;
}

// The ring and its dots as one mesh: each circle within chordal_error (n segments the ring's).
core::TriangleMesh ring_mesh(const geom::ExactSolid& ring, int n, double chordal_error) {
  std::vector<core::TriangleMesh> parts{lathed(ring.lathes.front(), n)};
  const int dot_n = circle_segments(kDotRadius, chordal_error, 8);
  for (const geom::RoundRod& d : ring.rods) parts.push_back(rod_mesh(d.from, d.to, d.radius, dot_n, kDotPhase));
  return mesh_union(parts);
}

}  // namespace

ClearanceCoupon clearance_coupon(const ClearanceCouponOptions& o) {
  check(o);
  ClearanceCoupon coupon;
  const double outer = o.pin_radius + kWall;
  const int n = circle_segments(outer, o.chordal_error, 12);
  const double pitch = 2 * outer + kGapBetween;
  const std::size_t count = o.clearances.size();
  for (std::size_t k = 0; k < count; ++k) {
    CouponJoint j;
    j.clearance = o.clearances[k];
    j.axial_gap = o.axial_gap > 0 ? o.axial_gap : std::max(2 * j.clearance, 0.4);
    j.axis_point = Vec3((double(k) - 0.5 * double(count - 1)) * pitch, 0, 0);
    j.pin_radius = o.pin_radius;
    j.hole_radius = o.pin_radius + j.clearance;
    j.outer_radius = outer;
    j.marks = int(k) + 1;
    const JointProfile p = profile_of(j, o.bearing_length);
    j.bearing_bottom = p.bearing_bottom;
    j.bearing_top = p.bearing_top;
    // The ring's top must keep the dots clear of the countersink, 0.2 mm either side.
    if (!((p.lip + p.s) / std::cos(M_PI / n) + 0.2 <= outer - 2 * kDotRadius - kDotInset))
      throw core::InputError(o.axial_gap > 0 ? "axial_gap" : core::element("clearances", k),
                             "leaves the ring's top too narrow for its marks");
    j.pin.lathes = {pin_of(j.axis_point, p)};
    j.ring.lathes = {ring_of(j.axis_point, p)};
    j.ring.rods = marks_of(j.axis_point, p, j.marks);
    coupon.mesh = append_mesh(append_mesh(std::move(coupon.mesh), lathed(j.pin.lathes.front(), n)),
                              ring_mesh(j.ring, n, o.chordal_error));
    coupon.joints.push_back(j);
  }
  return coupon;
}

}  // namespace screwmesh::mesh
