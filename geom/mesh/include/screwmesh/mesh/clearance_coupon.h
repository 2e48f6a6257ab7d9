#pragma once
// clearance_coupon: a row of print-in-place pin-in-hole joints at several radial clearances, for
// finding the clearance one's printer needs before printing the linkage.
#include <vector>

#include "screwmesh/core/triangle_mesh.h"
#include "screwmesh/geom/exact_solid.h"
#include "screwmesh/geom/vec.h"

namespace screwmesh::mesh {

// Sizes in millimetres.
struct ClearanceCouponOptions {
  std::vector<double> clearances = {0.15, 0.2, 0.25, 0.3, 0.4};  // radial, each in (0, 0.45]
  double pin_radius = 2.5;      // ≥ 1; the ring's outer radius is pin_radius + 5
  double bearing_length = 2.5;  // axial length of the cylindrical hole, ≥ 0.8
  double axial_gap = 0;         // between the cones; ≤ 0: max(2 × clearance, 0.4) (the run passes the links' axial_clearance_mm)
  double chordal_error = 0.05;  // of every circle
};

// One joint of the coupon, as built: its axis is +Z through axis_point (on the bed, z = 0).
struct CouponJoint {
  double clearance = 0;     // hole inradius − pin radius (the pin polygon is inscribed in its circle)
  double axial_gap = 0;     // normal gap between the pin's cones and the ring's
  geom::Vec3 axis_point = geom::Vec3::Zero();
  double pin_radius = 0;    // circumradius of the pin polygon
  double hole_radius = 0;   // inradius of the hole polygon: pin_radius + clearance
  double outer_radius = 0;  // of the ring
  double bearing_bottom = 0, bearing_top = 0;  // z range of the cylindrical hole
  int marks = 0;            // raised dots on the ring's top: joint k (from 0) has k + 1
  // The two shells as exact solids (mm), which the mesh tessellates (format step): the pin a
  // turned profile, the ring a turned profile whose inner points are bores, with its dots as rods.
  geom::ExactSolid pin, ring;
};

struct ClearanceCoupon {
  core::TriangleMesh mesh;  // every joint, two closed shells each (pin, ring), lowest point z = 0
  std::vector<CouponJoint> joints;  // in the order of the clearances, along +X
};

// The coupon: per clearance, along +X, a joint printed in place with its axis vertical. The pin
// stands on the bed on a collar whose 47° cone holds the ring from below, goes up through the
// ring's hole and ends in a head whose 47° cone holds the ring from above; the ring stands on the
// bed around the collar, its hole countersunk at both ends to follow the cones at axial_gap. So
// both shells start on the bed and no overhang is flatter than 45°: no support. The ring's top
// carries k + 1 raised dots (⌀1.2 mm, 0.8 mm high) for joint k. Every wall and feature ≥ 0.8 mm.
// Throws core::InputError naming the option: "clearances" (empty), "clearances[k]" (not in
// (0, 0.45], or an axial gap that leaves no room for the marks), "axial_gap" (the same),
// "pin_radius" (< 1), "bearing_length" (< 0.8), "chordal_error" (not > 0).
ClearanceCoupon clearance_coupon(const ClearanceCouponOptions& options = {});

}  // namespace screwmesh::mesh
