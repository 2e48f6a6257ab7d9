// ISO hardware of the bolted kit: the table's sizes and the screw length for a stack.
#include <gtest/gtest.h>

#include "screwmesh/core/error.h"
#include "screwmesh/geom/kit_hardware.h"

namespace screwmesh::geom {
namespace {

TEST(KitHardware, M3FromTheStandards) {
  const KitHardware h = kit_hardware("M3");
  EXPECT_DOUBLE_EQ(h.hole_diameter, 3.4);     // ISO 273 medium
  EXPECT_DOUBLE_EQ(h.head_diameter, 5.5);     // ISO 4762 d_k
  EXPECT_DOUBLE_EQ(h.washer_outer, 7.0);      // ISO 7089 d2
  EXPECT_DOUBLE_EQ(h.washer_thickness, 0.5);  // ISO 7089 h
  EXPECT_DOUBLE_EQ(h.nut_height, 4.0);        // ISO 10511 h
}

TEST(KitHardware, ScrewLengthIsTheShortestStandardOneThatPassesTheNut) {
  const KitHardware h = kit_hardware("M3");
  // 8 mm of bosses + 1.5 of washers + 4 of nut + 1 of two pitches = 14.5: 16.
  EXPECT_DOUBLE_EQ(screw_length(h, 8.0), 16.0);
  // 10.5 + 1.5 + 4 + 1 = 17 passes 16 by 1 mm: 20.
  EXPECT_DOUBLE_EQ(screw_length(h, 10.5), 20.0);
  EXPECT_DOUBLE_EQ(screw_length(h, 9.5), 16.0);
  EXPECT_THROW(screw_length(h, 80.0), core::InputError);
  EXPECT_THROW(kit_hardware("M7"), core::InputError);
}

}  // namespace
}  // namespace screwmesh::geom
