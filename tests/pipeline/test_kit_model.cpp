// The bolted kit: certified with its hardware, each link printed alone with no support, a bill
// of materials; hardware too large for the links refused by name.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <string>

#include "screwmesh/core/error.h"
#include "screwmesh/mesh/mesh_validity.h"
#include "screwmesh/mesh/print_analysis.h"
#include "screwmesh/pipeline/build_model.h"

namespace screwmesh::pipeline {
namespace {

using geom::Vec3;

geom::FiniteScrew screw(const Vec3& at, const Vec3& dir, double deg, double t) {
  return geom::FiniteScrew::from_axis(geom::Line::from_point_direction(at, dir), deg * M_PI / 180, t);
}

// Perez Gracia 5.3.2 (samples/run_perez_gracia_example2.json).
RelativeScrewsTask example_2() {
  return {screw({0, 0, 0}, {1, 0, 0}, 30, 0.5), screw({0, 0, 2.5}, {0.5, std::sqrt(0.75), 0}, 90, 0.2)};
}

RelativeScrewsTask tsai_roth_task() {
  return {screw({0, 0, 0}, {0, 0, 1}, 40, 0.8), screw({0, 1, 0}, {0.5, 0, std::sqrt(0.75)}, 70, 0.6)};
}

ModelOptions kit_only() {
  ModelOptions o;
  o.solids = {Solid::kit};
  return o;
}

ModelOptions kit_allowing_support() {
  ModelOptions o = kit_only();
  o.kit_allow_support = true;
  return o;
}

// "kit-link-N (needs support)" for each link that needs it, as the report names them.
std::string named_links(const std::array<bool, 4>& needs) {
  std::string named;
  for (int i = 0; i < 4; ++i)
    if (needs[std::size_t(i)]) named += (named.empty() ? "" : ", ") + ("kit-link-" + std::to_string(i + 1)) + " (needs support)";
  return named;
}

// Both samples' kits, certified with the hardware turning free, each link printed alone on a face.
// Where a link's keels meet in ridges rising less steeply than 45°, it needs support (PrusaSlicer
// 2.5's auto supports agree, part for part: ctest slice_print): the default sample's links 1, 3
// and 4, all four of example 2's. Such a kit is refused unless kit_allow_support, which writes it
// and names those links.
class KitOfSample : public ::testing::TestWithParam<int> {};

TEST_P(KitOfSample, TheHardwareTurnsFreeAndTheLinksNeedingSupportAreNamed) {
  const RelativeScrewsTask task = GetParam() == 0 ? tsai_roth_task() : example_2();
  const Model m = build_model(task, kit_allowing_support());
  ASSERT_TRUE(m.report.kit);
  const KitReport& k = *m.report.kit;
  ASSERT_EQ(k.refusal, "");
  EXPECT_TRUE(k.full_turn) << "certified with heads, washers and nuts as pieces";
  EXPECT_GE(k.min_clearance_mm, 0.3);
  ASSERT_EQ(m.parts.size(), 4u);
  const std::array<bool, 4> needs = GetParam() == 0 ? std::array{true, false, true, true} : std::array{true, true, true, true};
  for (int i = 0; i < 4; ++i) {
    const core::Part& p = m.parts[std::size_t(i)];
    EXPECT_EQ(p.name, "kit-link-" + std::to_string(i + 1));
    EXPECT_TRUE(mesh::check_mesh(p.mesh).valid) << p.name;
    // The project's analysis of the part as written (on the bed), as the report gives it: on a
    // face of ≥ 10 mm², no facet steeper than 45°, no island; support only for the ridges.
    const mesh::PrintAnalysis a = mesh::analyze_print(p.mesh);
    EXPECT_EQ(a.verdict, k.parts.at(std::size_t(i)).verdict) << p.name;
    EXPECT_EQ(a.verdict == mesh::PrintVerdict::needs_support, needs[std::size_t(i)]) << p.name;
    EXPECT_EQ(a.parts.at(0).overhanging_edges_mm > mesh::kEdgeThreshold, needs[std::size_t(i)]) << p.name;
    EXPECT_GE(a.parts.at(0).bed_contact_mm2, 10.0) << p.name;
    EXPECT_EQ(a.parts.at(0).floating_islands, 0) << p.name;
    EXPECT_EQ(a.parts.at(0).overhang_over_bed_mm2, 0.0) << p.name;
    EXPECT_EQ(a.parts.at(0).fused_mm2 + a.parts.at(0).sag_mm2, 0.0) << p.name;
  }
  EXPECT_EQ(k.support_needed, named_links(needs));
  // ISO 4762 M3 through two bosses, three 0.5 mm washers and a 4 mm nut, two pitches beyond.
  ASSERT_EQ(k.bill_of_materials.size(), 3u);
  EXPECT_EQ(k.bill_of_materials[0].size, "M3");
  EXPECT_EQ(k.bill_of_materials[0].count, 4);
  EXPECT_EQ(k.bill_of_materials[1].count, 12);
  EXPECT_EQ(k.bill_of_materials[2].count, 4);
  EXPECT_DOUBLE_EQ(k.washer_gap_mm, 0.5);
  EXPECT_DOUBLE_EQ(k.hole_diameter_mm, 3.4);
}

INSTANTIATE_TEST_SUITE_P(TsaiRothAndExample2, KitOfSample, ::testing::Values(0, 1));

// Without kit_allow_support a kit whose links need support is not written, and the refusal names
// them as the analyses in the report find them (the default sample's links 1, 3 and 4, above).
TEST(KitModel, AKitNeedingSupportIsRefusedNamingItsLinks) {
  const Model refused = build_model(tsai_roth_task(), kit_only());
  ASSERT_TRUE(refused.report.kit);
  const KitReport& k = *refused.report.kit;
  EXPECT_TRUE(k.full_turn);
  EXPECT_TRUE(refused.parts.empty());
  ASSERT_EQ(k.parts.size(), 4u) << "the analysis of each link stays in the report";
  std::array<bool, 4> needs{};
  for (int i = 0; i < 4; ++i) needs[std::size_t(i)] = k.parts[std::size_t(i)].verdict != mesh::PrintVerdict::free;
  const std::string named = named_links(needs);
  EXPECT_EQ(named, "kit-link-1 (needs support), kit-link-3 (needs support), kit-link-4 (needs support)");
  EXPECT_EQ(k.refusal, "not every link prints alone without support: " + named);
  EXPECT_EQ(k.support_needed, "");
}

// M5 clearance holes (5.5 mm) leave the Tsai-Roth linkage's 3.4 mm bosses less than 0.8 mm of wall.
TEST(KitModel, AScrewTooLargeForTheBossesIsRefusedByName) {
  ModelOptions o = kit_only();
  o.kit_screw = "M5";
  try {
    build_model(tsai_roth_task(), o);
    ADD_FAILURE() << "M5 accepted";
  } catch (const core::InputError& e) {
    EXPECT_EQ(e.field_path, "kit_screw");
    EXPECT_NE(std::string(e.what()).find("less than 0.8 mm of wall"), std::string::npos) << e.what();
  }
}

TEST(KitModel, AnUnknownScrewIsRefusedByName) {
  ModelOptions o = kit_only();
  o.kit_screw = "M7";
  try {
    build_model(example_2(), o);
    ADD_FAILURE() << "M7 accepted";
  } catch (const core::InputError& e) {
    EXPECT_EQ(e.field_path, "kit_screw");
  }
}

}  // namespace
}  // namespace screwmesh::pipeline
