// The clearance coupon: a valid printable part whose joints have the clearances asked for.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "refused_argument.h"
#include "screwmesh/core/error.h"
#include "screwmesh/mesh/clearance_coupon.h"
#include "screwmesh/mesh/mesh_validity.h"
#include "screwmesh/mesh/print_analysis.h"

namespace screwmesh::mesh {
namespace {

using geom::Vec3;

// The cross-section of mesh at height z near the vertical axis through c: per segment, the
// least and the greatest horizontal distance of its points from the axis.
struct Section {
  std::vector<double> near, far;
};

double point_segment_distance(const Eigen::Vector2d& p, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  const Eigen::Vector2d ab = b - a;
  const double t = std::clamp((p - a).dot(ab) / ab.squaredNorm(), 0.0, 1.0);
  return (a + t * ab - p).norm();
}

Section section(const core::TriangleMesh& m, double z, const Vec3& c, double within) {
  Section s;
  const Eigen::Vector2d axis(c.x(), c.y());
  for (const auto& t : m.triangles) {
    std::vector<Eigen::Vector2d> cut;
    for (int e = 0; e < 3; ++e) {
      const Vec3 &a = m.vertices[t[e]], &b = m.vertices[t[(e + 1) % 3]];
      if ((a.z() - z) * (b.z() - z) < 0) {
        const Vec3 p = a + (z - a.z()) / (b.z() - a.z()) * (b - a);
        cut.emplace_back(p.x(), p.y());
      }
    }
    if (cut.size() != 2 || (cut[0] - axis).norm() > within) continue;
    s.near.push_back(point_segment_distance(axis, cut[0], cut[1]));
    s.far.push_back(std::max((cut[0] - axis).norm(), (cut[1] - axis).norm()));
  }
  return s;
}

TEST(ClearanceCoupon, ValidPartOfTwoShellsAJointOnTheBed) {
  const ClearanceCoupon c = clearance_coupon();
  const MeshValidity v = check_mesh(c.mesh);
  EXPECT_TRUE(v.valid);
  EXPECT_EQ(v.components, 10u);  // a pin and a ring per joint, apart
  EXPECT_EQ(v.genus, 5);         // the rings
  ASSERT_EQ(c.joints.size(), 5u);
  double lowest = INFINITY;
  for (const auto& p : c.mesh.vertices) lowest = std::min(lowest, p.z());
  EXPECT_EQ(lowest, 0.0);
  // Both shells of every joint start on the bed: vertices at z = 0 inside the pin's collar and
  // on the ring's outer edge.
  for (const CouponJoint& j : c.joints) {
    bool pin = false, ring = false;
    for (const auto& p : c.mesh.vertices) {
      if (p.z() != 0.0) continue;
      const double r = std::hypot(p.x() - j.axis_point.x(), p.y() - j.axis_point.y());
      pin = pin || (r > 0 && r < j.pin_radius + 1.5 + 1e-9);  // the collar's rim
      ring = ring || std::abs(r - j.outer_radius) < 1e-9;
    }
    EXPECT_TRUE(pin && ring) << j.clearance;
  }
}

TEST(ClearanceCoupon, EachHoleClearsItsPinByItsClearance) {
  ClearanceCouponOptions o;
  o.chordal_error = 0.02;
  const ClearanceCoupon c = clearance_coupon(o);
  ASSERT_EQ(c.joints.size(), o.clearances.size());
  for (std::size_t k = 0; k < c.joints.size(); ++k) {
    const CouponJoint& j = c.joints[k];
    EXPECT_EQ(j.clearance, o.clearances[k]);
    EXPECT_EQ(j.marks, int(k) + 1);
    const double z = 0.5 * (j.bearing_bottom + j.bearing_top);
    const Section s = section(c.mesh, z, j.axis_point, j.pin_radius + 2.0);
    // The pin's polygon and the hole's, told apart by their outermost points.
    double pin_circumradius = 0, pin_inradius = INFINITY, hole_inradius = INFINITY;
    for (std::size_t i = 0; i < s.near.size(); ++i) {
      if (s.far[i] < j.pin_radius + 0.5 * j.clearance) {
        pin_circumradius = std::max(pin_circumradius, s.far[i]);
        pin_inradius = std::min(pin_inradius, s.near[i]);
      } else {
        hole_inradius = std::min(hole_inradius, s.near[i]);
      }
    }
    ASSERT_TRUE(std::isfinite(hole_inradius) && pin_circumradius > 0) << k;
    // At the pin's corners the gap is the clearance; at its flats at most one chordal error more.
    EXPECT_NEAR(hole_inradius - pin_circumradius, o.clearances[k], 1e-9) << k;
    EXPECT_LE(hole_inradius - pin_inradius, o.clearances[k] + o.chordal_error + 1e-9) << k;
    EXPECT_GE(2 * pin_inradius, 0.8) << k;  // features at least 0.8 mm
  }
}

TEST(ClearanceCoupon, JointsAreMarkedOneToFive) {
  const ClearanceCoupon c = clearance_coupon();
  for (const CouponJoint& j : c.joints) {
    // The dots' top caps are the highest points away from the pin: count their centres.
    double top = 0;
    for (const auto& p : c.mesh.vertices)
      if (std::hypot(p.x() - j.axis_point.x(), p.y() - j.axis_point.y()) < j.outer_radius) top = std::max(top, p.z());
    std::vector<Vec3> cap;
    for (const auto& p : c.mesh.vertices) {
      const double r = std::hypot(p.x() - j.axis_point.x(), p.y() - j.axis_point.y());
      if (std::abs(p.z() - top) < 1e-9 && r > j.pin_radius + 2.0 && r < j.outer_radius) cap.push_back(p);
    }
    // Clusters of points chained by steps under 0.6 mm: within a dot neighbours are closer than
    // that (a side of its polygon), between dots the gap is 0.8 mm.
    std::vector<int> cluster(cap.size(), -1);
    int dots = 0;
    for (std::size_t s0 = 0; s0 < cap.size(); ++s0) {
      if (cluster[s0] >= 0) continue;
      std::vector<std::size_t> todo{s0};
      cluster[s0] = dots;
      while (!todo.empty()) {
        const std::size_t i = todo.back();
        todo.pop_back();
        for (std::size_t k = 0; k < cap.size(); ++k)
          if (cluster[k] < 0 && (cap[k] - cap[i]).norm() < 0.6) cluster[k] = dots, todo.push_back(k);
      }
      ++dots;
    }
    EXPECT_EQ(int(dots), j.marks) << j.clearance;
  }
}

TEST(ClearanceCoupon, RefusalsNameTheOption) {
  ClearanceCouponOptions o;
  o.clearances = {};
  EXPECT_EQ(test::refused_argument([&] { clearance_coupon(o); }), "clearances");
  o.clearances = {0.2, 0.9};
  EXPECT_EQ(test::refused_argument([&] { clearance_coupon(o); }), "clearances[1]");
  o.clearances = {0.2};
  o.pin_radius = 0.5;
  EXPECT_EQ(test::refused_argument([&] { clearance_coupon(o); }), "pin_radius");
  o.pin_radius = 2.5;
  o.axial_gap = 3.0;
  EXPECT_EQ(test::refused_argument([&] { clearance_coupon(o); }), "axial_gap");
}

// The coupon prints free by the project's own FDM judge: no surface of a ring faces down more
// steeply than 45° within 1 mm above its pin (the countersinks follow the cones at the axial gap),
// no island, no support, every shell on the bed. With the cones at exactly 45°, rounding left the
// rings' countersinks a hair steeper, 1.8-6.3 mm² of each ring sagging onto its collar.
TEST(ClearanceCoupon, PrintsFreeByThePrintabilityAnalysis) {
  const PrintAnalysis a = analyze_print(clearance_coupon().mesh);
  ASSERT_EQ(a.parts.size(), 10u);
  for (std::size_t k = 0; k < a.parts.size(); ++k) {
    const PartPrintability& p = a.parts[k];
    EXPECT_LE(p.fused_mm2 + p.sag_mm2, kAreaThreshold) << "shell " << k;
    EXPECT_LE(p.overhang_over_part_mm2, kAreaThreshold) << "shell " << k;
    EXPECT_LE(p.overhang_over_bed_mm2, kAreaThreshold) << "shell " << k;
    EXPECT_EQ(p.floating_islands, 0) << "shell " << k;
    EXPECT_GT(p.bed_contact_mm2, 40.0) << "shell " << k;  // the collar ⌀8 mm, the ring's foot
  }
  EXPECT_EQ(a.verdict, PrintVerdict::free);
  EXPECT_GE(a.min_gap_mm, 0.15 - 1e-9);  // the least radial clearance
}

}  // namespace
}  // namespace screwmesh::mesh
