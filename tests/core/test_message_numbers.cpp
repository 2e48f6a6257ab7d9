// The spellings of numbers and indices in messages (core/short_number.h, core/error.h).
#include <gtest/gtest.h>

#include <cmath>

#include "screwmesh/core/error.h"
#include "screwmesh/core/short_number.h"

namespace screwmesh::core {
namespace {

TEST(MessageNumbers, ShortNumbersHaveThreeSignificantDigits) {
  EXPECT_EQ(short_number(88.9236), "88.9");
  EXPECT_EQ(short_number(2.0e6), "2e+06");
  EXPECT_EQ(short_number(0.05), "0.05");
  EXPECT_EQ(short_number(1.0 / 3.0, 5), "0.33333");
  EXPECT_EQ(short_number(NAN), "nan");
}

TEST(MessageNumbers, ScientificHasTheDecimalsAsked) {
  EXPECT_EQ(scientific(1e-12), "1.00e-12");
  EXPECT_EQ(scientific(-0.000123456, 1), "-1.2e-04");
}

TEST(MessageNumbers, AnElementIsItsNameAndIndex) {
  EXPECT_EQ(element("positions", 2), "positions[2]");
  EXPECT_EQ(element("parts[0].mesh.triangles", 17), "parts[0].mesh.triangles[17]");
}

TEST(MessageNumbers, InputErrorSaysFieldThenReason) {
  const InputError named("scale_mm", "must be positive"), unnamed("", "missing");
  EXPECT_STREQ(named.what(), "scale_mm: must be positive");
  EXPECT_EQ(named.field_path, "scale_mm");
  EXPECT_EQ(named.reason, "must be positive");
  EXPECT_STREQ(unnamed.what(), "missing");
}

}  // namespace
}  // namespace screwmesh::core
