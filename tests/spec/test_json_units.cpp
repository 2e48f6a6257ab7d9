// The declared units of the shapers' JSON (spec/json_units.h): a pitch is a length per radian on
// the two-screw cylindroid and a length (Parkin's) on the finite screw cylindroid and the
// synthesis's principal frame, a transform's rows say their last column, and keys the
// declaration omits fall back to the contract's suffixes.
#include <gtest/gtest.h>

#include "screwmesh/spec/json_units.h"

namespace screwmesh::spec {
namespace {

TEST(JsonUnits, APitchIsPerRadianOnlyOnTheTwoScrewCylindroid) {
  const nlohmann::json two = {{"cylindroid", two_screw_cylindroid_units()}};
  const nlohmann::json finite = {{"cylindroid", finite_screw_cylindroid_units()}};
  EXPECT_EQ(unit_at(two, "/cylindroid/principal_axes/1/pitch"), "u/rad");
  EXPECT_EQ(unit_at(finite, "/cylindroid/principal_axes/1/pitch"), "u");
  EXPECT_EQ(unit_at(two, "/cylindroid/pitch_max"), "u/rad");
  EXPECT_EQ(unit_at(finite, "/cylindroid/basis/alpha_pi/pitch"), "u");
  const nlohmann::json synthesis = {{"synthesis", synthesis_units()}};
  EXPECT_EQ(unit_at(synthesis, "/synthesis/principal_frame/pitch_min"), "u");
  EXPECT_EQ(unit_at(synthesis, "/synthesis/relative_screws/1/pitch"), "u/rad");
  EXPECT_EQ(unit_at(synthesis, "/synthesis/relative_screws/1/parkin_pitch"), "u");
}

TEST(JsonUnits, IndicesWalkIntoTheDeclaredElementAndALeafHoldsBelowIt) {
  const nlohmann::json synthesis = {{"synthesis", synthesis_units()}};
  EXPECT_EQ(unit_at(synthesis, "/synthesis/dyads/1/principal/moving_axis/moment"), "u");
  EXPECT_EQ(unit_at(synthesis, "/synthesis/dyads/1/principal/moving_axis/direction"), "");
  EXPECT_EQ(unit_at(synthesis, "/synthesis/principal_frame/transform/3"), "last column u");
  EXPECT_EQ(unit_at(synthesis, "/synthesis/bennett/sin_xi_over_p"), "1/u");
  EXPECT_EQ(unit_at({{"cylindroid", two_screw_cylindroid_units()}}, "/cylindroid/feet/0"), "u");
}

TEST(JsonUnits, UndeclaredKeysSayTheirUnitInTheirName) {
  const nlohmann::json none = nlohmann::json::object();
  EXPECT_EQ(unit_at(none, "/assembly/min_clearance_mm"), "mm");
  EXPECT_EQ(unit_at(none, "/assembly/joint_clearance_mm/radial"), "mm");
  EXPECT_EQ(unit_at(none, "/assembly/collision_free_ranges_deg/0"), "°");
  EXPECT_EQ(unit_at(none, "/assembly/full_turn"), "");
  EXPECT_EQ(unit_at({{"synthesis", synthesis_units()}}, "/synthesis/dyads/0/modified_yu/kappa_deg"), "°");
  EXPECT_EQ(unit_at(none, "/synthesis/bennett/r"), "") << "no declaration, no unit: nothing is guessed";
}

}  // namespace
}  // namespace screwmesh::spec
