// Solid: each solid's spec name parses back to it, the names are the spec's (docs/spec.md), and
// every task kind's solids come in spec order.
#include <gtest/gtest.h>

#include <algorithm>
#include <string>

#include "screwmesh/pipeline/solid.h"
#include "screwmesh/pipeline/task.h"

namespace screwmesh::pipeline {
namespace {

TEST(Solid, NamesRoundTripAndUnknownOnesAreNone) {
  for (const Solid s : all_solids()) EXPECT_EQ(parse_solid(solid_name(s)), s) << solid_name(s);
  EXPECT_FALSE(parse_solid("tetrahedron_frame"));  // the enum's spelling is not the spec's
  EXPECT_FALSE(parse_solid(""));
}

TEST(Solid, NamesAreTheSpecsInItsOrder) {
  std::string names;
  for (const Solid s : all_solids()) names += std::string(solid_name(s)) + " ";
  EXPECT_EQ(names, "cylindroid cylindroid-strings tetrahedron tetrahedron-frame links assembly print "
                   "clearance-coupon kit mjcf ");
}

TEST(Solid, EachKindsSolidsAreInSpecOrderAndHoldItsDefaults) {
  const auto rank = [](Solid s) { return std::find(all_solids().begin(), all_solids().end(), s) - all_solids().begin(); };
  for (const TaskKind& k : task_kinds()) {
    EXPECT_TRUE(std::is_sorted(k.solids.begin(), k.solids.end(), [&](Solid a, Solid b) { return rank(a) < rank(b); }))
        << k.name;
    for (const Solid s : k.default_solids) EXPECT_TRUE(has_solid(k.solids, s)) << k.name << " " << solid_name(s);
  }
}

}  // namespace
}  // namespace screwmesh::pipeline
