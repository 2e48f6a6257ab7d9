// Overhanging edges: ridges that a printer lays out on air although neither facet is steeper
// than 45°, on convex hulls whose ridges' lengths and slopes are known exactly.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "screwmesh/core/angle_units.h"
#include "screwmesh/geom/vec.h"
#include "screwmesh/mesh/convex_hull.h"
#include "screwmesh/mesh/overhanging_edges.h"
#include "screwmesh/mesh/print_analysis.h"

namespace screwmesh::mesh {
namespace {

using core::TriangleMesh;
using core::kRadiansPerDegree;
using geom::Vec3;

TriangleMesh hull(const std::vector<Vec3>& points) {
  TriangleMesh m;
  m.vertices = points;
  return convex_hull(m);
}

// A keel: a prism from x = 0 to `length` whose cross-section (x = const) is the triangle with its
// apex down on the ridge and its flanks rising at `flank_deg` from horizontal to 2 above it, the
// ridge rising from the origin at `rise_deg` (a shear: the ends stay vertical).
TriangleMesh keel(double length, double flank_deg, double rise_deg = 0) {
  const double w = 2.0 / std::tan(flank_deg * kRadiansPerDegree), t = std::tan(rise_deg * kRadiansPerDegree);
  std::vector<Vec3> p;
  for (double x : {0.0, length}) p.insert(p.end(), {Vec3(x, 0, x * t), Vec3(x, -w, 2 + x * t), Vec3(x, w, 2 + x * t)});
  return hull(p);
}

// An upside-down square pyramid, apex at the origin, base of half-side s at z = h.
TriangleMesh pyramid(double s, double h) {
  return hull({Vec3::Zero(), Vec3(s, s, h), Vec3(-s, s, h), Vec3(-s, -s, h), Vec3(s, -s, h)});
}

TEST(OverhangingEdges, ACubeHasNone) {
  const TriangleMesh cube = hull({Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0, 1, 0), Vec3(1, 1, 0), Vec3(0, 0, 1),
                                  Vec3(1, 0, 1), Vec3(0, 1, 1), Vec3(1, 1, 1)});
  EXPECT_EQ(overhanging_edge_length(cube, -5.0), 0.0);  // even in mid-air: no ridge faces down
}

TEST(OverhangingEdges, ALevelRidgeIsABridgeNotAnEdgeOverhang) {
  // Flanks at 50°: no facet overhangs, and the level ridge lays its layer as a bridge: the island
  // test judges it (a floating keel is an island), not this one.
  EXPECT_EQ(overhanging_edge_length(keel(10, 50), -1.0), 0.0);
  EXPECT_EQ(analyze_print(keel(10, 50)).parts.at(0).overhang_over_bed_mm2, 0.0);
}

TEST(OverhangingEdges, ARisingRidgeOverhangsBelow45Degrees) {
  // The keel's ridge rising at 30° advances cot 30° = 1.73 layer heights a layer: it overhangs;
  // at 60° (0.58) it does not. Its ends' edges rise as steeply as the flanks (60°): never.
  for (double rise : {10.0, 30.0, 44.0})
    EXPECT_NEAR(overhanging_edge_length(keel(10, 60, rise), -1.0), 10.0 / std::cos(rise * kRadiansPerDegree), 1e-9)
        << rise;
  for (double rise : {46.0, 60.0, 80.0}) EXPECT_EQ(overhanging_edge_length(keel(10, 60, rise), -1.0), 0.0) << rise;
}

TEST(OverhangingEdges, ARidgeRisingInsideItsOwnWedgeNeverOverhangs) {
  // A roof on the bed: its ridge rises at 11° away from the part's section, into it.
  const TriangleMesh roof =
      hull({Vec3(0, -1, 0), Vec3(0, 1, 0), Vec3(10, -1, 0), Vec3(10, 1, 0), Vec3(0, 0, 1), Vec3(10, 0, 3)});
  EXPECT_EQ(overhanging_edge_length(roof, 0.0), 0.0);
}

TEST(OverhangingEdges, APyramidTipOverhangsWhereItsCornersRiseBelow45Degrees) {
  // Faces rising at θ: the corner edges rise at atan(tan θ / √2) — 40.1° at θ = 50° (overhang),
  // 50.8° at θ = 60° (none). Each corner edge is √(2 s² + h²) long.
  const double s = 1.0;
  const double h50 = s * std::tan(50 * kRadiansPerDegree), h60 = s * std::tan(60 * kRadiansPerDegree);
  EXPECT_NEAR(overhanging_edge_length(pyramid(s, h50), -1.0), 4 * std::sqrt(2 * s * s + h50 * h50), 1e-9);
  EXPECT_EQ(overhanging_edge_length(pyramid(s, h60), -1.0), 0.0);
}

TEST(OverhangingEdges, MakeTheVerdictNeedSupport) {
  // Standing on its ridge's lower end, a keel rising at 30° has no overhanging facet and no island,
  // yet its ridge hangs out a layer at a time; rising at 60° it prints free.
  const PrintAnalysis shallow = analyze_print(keel(10, 60, 30));
  EXPECT_EQ(shallow.parts.at(0).overhang_over_bed_mm2, 0.0);
  EXPECT_EQ(shallow.parts.at(0).floating_islands, 0);
  EXPECT_NEAR(shallow.parts.at(0).overhanging_edges_mm, 10 / std::cos(30 * kRadiansPerDegree), 1e-9);
  EXPECT_EQ(shallow.verdict, PrintVerdict::needs_support);
  const PrintAnalysis steep = analyze_print(keel(10, 60, 60));
  EXPECT_EQ(steep.parts.at(0).overhanging_edges_mm, 0.0);
  EXPECT_EQ(steep.verdict, PrintVerdict::free);
}

}  // namespace
}  // namespace screwmesh::mesh
