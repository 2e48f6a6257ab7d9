// Printability on an FDM printer: bed contact, overhangs classified by what lies below them,
// floating islands and the least gap, on boxes and prisms whose answers are known exactly.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "mesh_fixtures.h"
#include "screwmesh/core/error.h"
#include "screwmesh/mesh/mesh_union.h"
#include "screwmesh/mesh/print_analysis.h"

namespace screwmesh::mesh {
namespace {

using core::TriangleMesh;
using geom::Vec3;
using test::box_at;

// The cube of side 10 mm with its lowest corner at lo.
TriangleMesh cube_at(const Vec3& lo) { return box_at(lo, Vec3::Constant(10)); }

// The corners (y, z) of the regular polygon of `sides` sides and circumradius r about (0, zc),
// corner k at the angle phase + 2πk/sides from straight down, counter-clockwise in (y, z).
std::vector<Eigen::Vector2d> polygon(int sides, double r, double zc, double phase) {
  std::vector<Eigen::Vector2d> corners;
  for (int k = 0; k < sides; ++k) {
    const double a = phase + 2 * M_PI * k / sides;
    corners.emplace_back(r * std::sin(a), zc - r * std::cos(a));
  }
  return corners;
}

// The side walls along +X between stations x[s] and x[s + 1] of the loop of vertices
// first + k (k < n), outward for a counter-clockwise loop (inward when `into`).
void add_walls(TriangleMesh& m, std::uint32_t n, const std::vector<std::uint32_t>& first, bool into) {
  for (std::size_t s = 0; s + 1 < first.size(); ++s)
    for (std::uint32_t k = 0; k < n; ++k) {
      const std::uint32_t a = first[s] + k, b = first[s] + (k + 1) % n, c = first[s + 1] + (k + 1) % n,
                          d = first[s + 1] + k;
      if (into)
        m.triangles.push_back({a, c, b}), m.triangles.push_back({a, d, c});
      else
        m.triangles.push_back({a, b, c}), m.triangles.push_back({a, c, d});
    }
}

// The loop `corners` at x as new vertices; returns the first one's index.
std::uint32_t add_loop(TriangleMesh& m, const std::vector<Eigen::Vector2d>& corners, double x) {
  const auto first = std::uint32_t(m.vertices.size());
  for (const auto& c : corners) m.vertices.emplace_back(x, c.x(), c.y());
  return first;
}

// The prism of cross-section `corners` along X, with a ring of vertices at each station (so
// that a facet never spans a station) and fans to the centroid at both ends.
TriangleMesh prism_x(const std::vector<Eigen::Vector2d>& corners, const std::vector<double>& stations) {
  TriangleMesh m;
  const auto n = std::uint32_t(corners.size());
  std::vector<std::uint32_t> first;
  for (double x : stations) first.push_back(add_loop(m, corners, x));
  add_walls(m, n, first, false);
  Eigen::Vector2d centre = Eigen::Vector2d::Zero();
  for (const auto& c : corners) centre += c / n;
  for (int end = 0; end < 2; ++end) {
    const auto c = std::uint32_t(m.vertices.size());
    m.vertices.emplace_back(end ? stations.back() : stations.front(), centre.x(), centre.y());
    const std::uint32_t f = end ? first.back() : first.front();
    for (std::uint32_t k = 0; k < n; ++k) {
      if (end)
        m.triangles.push_back({c, f + k, f + (k + 1) % n});
      else
        m.triangles.push_back({c, f + (k + 1) % n, f + k});
    }
  }
  return m;
}

// The tube between loops `outer` and `inner` (same number of corners) from x0 to x1.
TriangleMesh tube_x(const std::vector<Eigen::Vector2d>& outer, const std::vector<Eigen::Vector2d>& inner, double x0,
                    double x1) {
  TriangleMesh m;
  const auto n = std::uint32_t(outer.size());
  const std::uint32_t o0 = add_loop(m, outer, x0), o1 = add_loop(m, outer, x1);
  const std::uint32_t i0 = add_loop(m, inner, x0), i1 = add_loop(m, inner, x1);
  add_walls(m, n, {o0, o1}, false);
  add_walls(m, n, {i0, i1}, true);
  for (std::uint32_t k = 0; k < n; ++k) {
    const std::uint32_t l = (k + 1) % n;
    m.triangles.push_back({o1 + k, o1 + l, i1 + l}), m.triangles.push_back({o1 + k, i1 + l, i1 + k});
    m.triangles.push_back({o0 + k, i0 + l, o0 + l}), m.triangles.push_back({o0 + k, i0 + k, i0 + l});
  }
  return m;
}

double side(int sides, double r) { return 2 * r * std::sin(M_PI / sides); }

TEST(PrintAnalysis, ACubeOnTheBedIsFree) {
  const PrintAnalysis a = analyze_print(cube_at(Vec3(3, -2, 1.5)));
  ASSERT_EQ(a.parts.size(), 1u);
  const PartPrintability& p = a.parts[0];
  EXPECT_DOUBLE_EQ(p.bed_contact_mm2, 100);
  EXPECT_EQ(p.overhang_over_bed_mm2 + p.overhang_over_part_mm2 + p.fused_mm2 + p.sag_mm2, 0);
  EXPECT_EQ(p.floating_islands, 0);
  EXPECT_EQ(p.lowest_island_z, std::numeric_limits<double>::infinity());
  EXPECT_EQ(p.lowest_z, 1.5);
  EXPECT_EQ(p.height, 10);
  EXPECT_EQ(a.min_gap_mm, std::numeric_limits<double>::infinity());
  EXPECT_EQ(a.verdict, PrintVerdict::free);
  EXPECT_EQ(verdict_name(a.verdict), "free");
}

TEST(PrintAnalysis, AFloatingCubeBesideOneOnTheBedNeedsSupportFromTheBed) {
  const PrintAnalysis a = analyze_print(test::appended(cube_at(Vec3::Zero()), cube_at(Vec3(20, 0, 5))));
  ASSERT_EQ(a.parts.size(), 2u);
  EXPECT_DOUBLE_EQ(a.parts[0].bed_contact_mm2, 100);
  EXPECT_EQ(a.parts[0].floating_islands, 0);
  const PartPrintability& p = a.parts[1];
  EXPECT_EQ(p.bed_contact_mm2, 0);
  EXPECT_NEAR(p.overhang_over_bed_mm2, 100, 1e-9);
  EXPECT_EQ(p.overhang_over_part_mm2 + p.fused_mm2 + p.sag_mm2, 0);
  EXPECT_EQ(p.floating_islands, 1);
  EXPECT_NEAR(p.lowest_island_z, 5, 1e-9);  // the layer 5.0 … 5.2
  EXPECT_NEAR(a.min_gap_mm, 10, 1e-9);
  EXPECT_EQ(a.verdict, PrintVerdict::needs_support);
  EXPECT_EQ(verdict_name(a.verdict), "needs support");
}

TEST(PrintAnalysis, ACubeAboveACubeFusesSagsOrStandsOnItByTheGap) {
  struct Case {
    double gap;
    double PartPrintability::*area;
    PrintVerdict verdict;
  };
  for (const Case c : {Case{0.3, &PartPrintability::fused_mm2, PrintVerdict::fused},
                       Case{0.7, &PartPrintability::sag_mm2, PrintVerdict::fused},
                       Case{3.0, &PartPrintability::overhang_over_part_mm2, PrintVerdict::needs_support}}) {
    SCOPED_TRACE(c.gap);
    const PrintAnalysis a = analyze_print({cube_at(Vec3::Zero()), cube_at(Vec3(0, 0, 10 + c.gap))});
    ASSERT_EQ(a.parts.size(), 2u);
    const PartPrintability& upper = a.parts[1];
    EXPECT_NEAR(upper.*c.area, 100, 1e-9);
    EXPECT_NEAR(upper.fused_mm2 + upper.sag_mm2 + upper.overhang_over_part_mm2 + upper.overhang_over_bed_mm2, 100,
                1e-9);
    EXPECT_EQ(upper.bed_contact_mm2, 0);
    EXPECT_EQ(upper.floating_islands, 1);  // it rests on nothing of its own
    EXPECT_NEAR(a.min_gap_mm, c.gap, 1e-9);
    EXPECT_EQ(a.verdict, c.verdict);
  }
}

TEST(PrintAnalysis, AHalfOverlapSplitsTheUndersideExactlyInTwo) {
  for (const Vec3& shift : {Vec3(5, 0, 13), Vec3(0, -5, 13)}) {
    SCOPED_TRACE(shift.transpose());
    const PrintAnalysis a = analyze_print(test::appended(cube_at(Vec3::Zero()), cube_at(shift)));
    const PartPrintability& upper = a.parts[1];
    EXPECT_NEAR(upper.overhang_over_part_mm2, 50, 1e-9);
    EXPECT_NEAR(upper.overhang_over_bed_mm2, 50, 1e-9);
    EXPECT_NEAR(a.min_gap_mm, 3, 1e-9);
  }
}

// A pin along X through a ring at a radial clearance of 0.3 mm, the pin carried by a post on
// the bed beyond the ring. Both 64-gons have a side facing straight down.
struct PinInRing {
  TriangleMesh pin, ring;
  double bed = 0;
};

PinInRing pin_in_ring(int sides, double pin_r, double hole_r, double ring_r, double phase) {
  PinInRing s;
  s.ring = tube_x(polygon(sides, ring_r, 5, phase), polygon(sides, hole_r, 5, phase), -4, 4);
  s.bed = s.ring.vertices.front().z();
  for (const auto& v : s.ring.vertices) s.bed = std::min(s.bed, v.z());
  s.pin = mesh_union(prism_x(polygon(sides, pin_r, 5, phase), {-4, 4, 6}),
                     box_at(Vec3(5, -3, s.bed), Vec3(4, 6, 8 - s.bed)));
  return s;
}

TEST(PrintAnalysis, ARoundPinFusesToItsRingUnderItsSteepFacetsAndTheRingsCrownOverIt) {
  const double step = 2 * M_PI / 64;
  const PinInRing s = pin_in_ring(64, 2, 2.3, 5, 0.5 * step);
  const PrintAnalysis a = analyze_print({s.pin, s.ring});
  ASSERT_EQ(a.parts.size(), 2u);
  // Sides at k·5.625° from straight down; steeper than 45°: |k| ≤ 7 (k = ±8 is exactly 45°).
  const PartPrintability& pin = a.parts[0];
  EXPECT_NEAR(pin.fused_mm2, 15 * side(64, 2) * 8, 1e-9);       // over the ring's 8 mm
  EXPECT_NEAR(pin.overhang_over_bed_mm2, 15 * side(64, 2) * 1, 1e-9);  // between ring and post
  EXPECT_EQ(pin.sag_mm2 + pin.overhang_over_part_mm2, 0);
  EXPECT_NEAR(pin.bed_contact_mm2, 4 * 6, 1e-9);  // the post
  EXPECT_EQ(pin.floating_islands, 0);
  // The ring's crown: its 15 steep sides over the pin's top, 0.3 mm above it at the middle and
  // 0.39 … 0.44 mm across the outermost two, which are partly sag.
  const PartPrintability& ring = a.parts[1];
  const double crown_side = side(64, 2.3) * 8;
  EXPECT_NEAR(ring.fused_mm2 + ring.sag_mm2, 15 * crown_side, 1e-9);
  EXPECT_GT(ring.fused_mm2, 13 * crown_side + 1e-3);
  EXPECT_GT(ring.sag_mm2, 1e-3);
  // Outside, its bottom side lies on the bed and the 14 next steep ones are over it.
  EXPECT_NEAR(ring.bed_contact_mm2, side(64, 5) * 8, 1e-9);
  EXPECT_NEAR(ring.overhang_over_bed_mm2, 14 * side(64, 5) * 8, 1e-9);
  EXPECT_EQ(ring.overhang_over_part_mm2, 0);
  EXPECT_EQ(ring.floating_islands, 0);
  EXPECT_NEAR(a.min_gap_mm, 0.3 * std::cos(M_PI / 64), 1e-9);  // a corner to the other's side
  EXPECT_EQ(a.verdict, PrintVerdict::fused);
}

TEST(PrintAnalysis, ADiamondPinInADiamondHoleHasOnlyPrintable45DegreeSides) {
  // Corners straight down and up; sides 0.3 mm apart along their normals, 0.42 mm vertically.
  const PinInRing s = pin_in_ring(4, 2, 2 + 0.3 * std::sqrt(2.0), 5, 0);
  const PrintAnalysis a = analyze_print({s.pin, s.ring});
  for (const PartPrintability& p : a.parts) {
    EXPECT_EQ(p.fused_mm2, 0);
    EXPECT_EQ(p.sag_mm2, 0);
    EXPECT_EQ(p.overhang_over_part_mm2, 0);
    EXPECT_LT(p.overhang_over_bed_mm2, kAreaThreshold);  // at most a sliver the union cut
    EXPECT_EQ(p.floating_islands, 0);
  }
  EXPECT_NEAR(a.parts[0].bed_contact_mm2, 24, 1e-9);
  EXPECT_EQ(a.parts[1].bed_contact_mm2, 0);  // the ring stands on an edge
  EXPECT_NEAR(a.min_gap_mm, 0.3, 1e-9);
  EXPECT_EQ(a.verdict, PrintVerdict::free);
}

TEST(PrintAnalysis, ATOrAnArchStartsNoIslandButAPillarHangingFromTheSpanDoes) {
  const TriangleMesh post = box_at(Vec3::Zero(), Vec3(2, 2, 10));
  const TriangleMesh t = mesh_union(post, box_at(Vec3(-5, -1, 9), Vec3(12, 4, 2)));
  const PrintAnalysis ta = analyze_print(t);
  ASSERT_EQ(ta.parts.size(), 1u);
  EXPECT_EQ(ta.parts[0].floating_islands, 0);
  EXPECT_NEAR(ta.parts[0].overhang_over_bed_mm2, 12 * 4 - 2 * 2, 1e-9);  // the beam's underside
  EXPECT_EQ(ta.verdict, PrintVerdict::needs_support);

  const TriangleMesh span = box_at(Vec3(-1, -1, 9), Vec3(14, 4, 2));
  const TriangleMesh arch = mesh_union({post, box_at(Vec3(10, 0, 0), Vec3(2, 2, 10)), span});
  EXPECT_EQ(analyze_print(arch).parts.at(0).floating_islands, 0);

  const PrintAnalysis hanging = analyze_print(mesh_union(arch, box_at(Vec3(5, 0, 4), Vec3(2, 2, 6))));
  ASSERT_EQ(hanging.parts.size(), 1u);
  EXPECT_EQ(hanging.parts[0].floating_islands, 1);
  EXPECT_NEAR(hanging.parts[0].lowest_island_z, 4, 1e-9);
}

TEST(PrintAnalysis, AThin45DegreeWallIsPrintableAndStartsNoIsland) {
  // 0.25 mm thick along X, leaning 45°: each layer overlaps the one below by 0.05 mm, less than a
  // cell, which the one-cell dilation keeps.
  for (const double x0 : {0.0, 0.01, 0.03, 0.07}) {
    SCOPED_TRACE(x0);
    TriangleMesh wall = box_at(Vec3(x0, 0, 0), Vec3(0.25, 5, 10));
    for (auto& v : wall.vertices) v.x() += v.z();
    const PrintAnalysis a = analyze_print(wall);
    EXPECT_EQ(a.parts[0].floating_islands, 0);
    EXPECT_EQ(a.parts[0].overhang_over_bed_mm2, 0);
    EXPECT_EQ(a.verdict, PrintVerdict::free);
  }
}

TEST(PrintAnalysis, APartStartingInMidAirIsAnIslandAtTheLayerItStartsIn) {
  const PrintAnalysis a = analyze_print({cube_at(Vec3::Zero()), box_at(Vec3(20, 0, 3.05), Vec3(4, 4, 4))});
  ASSERT_EQ(a.parts.size(), 2u);
  EXPECT_EQ(a.parts[0].floating_islands, 0);
  EXPECT_EQ(a.parts[1].floating_islands, 1);
  EXPECT_NEAR(a.parts[1].lowest_island_z, 3.0, 1e-9);  // slice 3.1 is its first, layer 3.0 … 3.2
  EXPECT_NEAR(a.parts[1].lowest_z, 3.05, 1e-12);
  PrintAnalysisOptions coarse;
  coarse.layer_height = 0.5;  // slices 0.25, 0.75, …: its first is 3.25, the layer 3.0 … 3.5
  EXPECT_NEAR(analyze_print({cube_at(Vec3::Zero()), box_at(Vec3(20, 0, 3.05), Vec3(4, 4, 4))}, coarse)
                  .parts[1]
                  .lowest_island_z,
              3.0, 1e-9);
}

TEST(PrintAnalysis, AThinDiagonalSliverInMidAirIsOneIsland) {
  // 0.12 mm wide along the XY diagonal: its cells touch at their corners only.
  TriangleMesh sliver = box_at(Vec3(0, 0, 5), Vec3(20, 0.12, 2));
  const double c = std::sqrt(0.5);
  for (auto& v : sliver.vertices) v = Vec3(c * (v.x() - v.y()) + 20, c * (v.x() + v.y()), v.z());
  const PrintAnalysis a = analyze_print({cube_at(Vec3::Zero()), sliver});
  EXPECT_EQ(a.parts[1].floating_islands, 1);
  EXPECT_NEAR(a.parts[1].lowest_island_z, 5, 1e-9);
}

TEST(PrintAnalysis, AFarTallPartIsSlicedAtCoarserLayersInBoundedWork) {
  // 10 m tall: 50000 layers of 0.2 mm, sliced as kMaxSlices = 20000 layers of 0.5 mm.
  const PrintAnalysis a =
      analyze_print({box_at(Vec3::Zero(), Vec3(1, 1, 10000)), box_at(Vec3(5, 0, 5.3), Vec3(1, 1, 10000))});
  EXPECT_EQ(a.parts[0].floating_islands, 0);
  EXPECT_EQ(a.parts[1].floating_islands, 1);
  EXPECT_NEAR(a.parts[1].lowest_island_z, 5.5, 1e-9);  // slice 5.75, the layer 5.5 … 6 (at 0.2 mm: 5.2)
}

TEST(PrintAnalysis, ACavityBelongsToTheShellAroundIt) {
  // A 10 mm cube with a 2 mm cubic void inside: one part, the void's ceiling an overhang over
  // the bed (its own floor below does not count), and a cube beside it.
  const TriangleMesh hollow =
      test::appended(cube_at(Vec3::Zero()), test::inverted(box_at(Vec3(4, 4, 4), Vec3(2, 2, 2))));
  const PrintAnalysis a = analyze_print(test::appended(hollow, cube_at(Vec3(12, 0, 0))));
  ASSERT_EQ(a.parts.size(), 2u);
  EXPECT_NEAR(a.parts[0].overhang_over_bed_mm2, 4, 1e-9);
  EXPECT_EQ(a.parts[0].overhang_over_part_mm2, 0);
  EXPECT_EQ(a.parts[0].floating_islands, 0);
  EXPECT_NEAR(a.min_gap_mm, 2, 1e-9);
}

TEST(PrintAnalysis, BadMeshesAndOptionsAreRefusedByName) {
  TriangleMesh bad = cube_at(Vec3::Zero());
  bad.triangles[3][1] = 99;
  try {
    analyze_print(bad);
    ADD_FAILURE();
  } catch (const core::InputError& e) {
    EXPECT_EQ(e.field_path, "mesh");
  }
  TriangleMesh nan = cube_at(Vec3::Zero());
  nan.vertices[2].x() = std::nan("");
  try {
    analyze_print({cube_at(Vec3::Zero()), nan});
    ADD_FAILURE();
  } catch (const core::InputError& e) {
    EXPECT_EQ(e.field_path, "parts[1]");
  }
  for (auto [field, set] : std::initializer_list<std::pair<const char*, void (*)(PrintAnalysisOptions&)>>{
           {"layer_height", [](PrintAnalysisOptions& o) { o.layer_height = 0; }},
           {"pixel", [](PrintAnalysisOptions& o) { o.pixel = -1; }},
           {"overhang_deg", [](PrintAnalysisOptions& o) { o.overhang_deg = 90; }},
           {"sag_gap", [](PrintAnalysisOptions& o) { o.sag_gap = 0.3; }}}) {
    PrintAnalysisOptions o;
    set(o);
    try {
      analyze_print(cube_at(Vec3::Zero()), o);
      ADD_FAILURE() << field;
    } catch (const core::InputError& e) {
      EXPECT_EQ(e.field_path, field);
    }
  }
  EXPECT_EQ(analyze_print(TriangleMesh{}).parts.size(), 0u);
}

}  // namespace
}  // namespace screwmesh::mesh
