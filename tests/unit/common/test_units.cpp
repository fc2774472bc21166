// The one pi and the degree conversions every layer uses.
#include <gtest/gtest.h>

#include <numbers>

#include "common/units.hpp"

namespace divesim::common {
namespace {

TEST(Units, PiAndConversionsAreTheStandardDoubles) {
  EXPECT_EQ(kPi, std::numbers::pi);
  EXPECT_EQ(kPi, 3.14159265358979323846);  // the literal the layers used to type
  EXPECT_DOUBLE_EQ(deg_to_rad(180.0), kPi);
  EXPECT_DOUBLE_EQ(rad_to_deg(kPi), 180.0);
  // deg * (pi / 180), the form the shipped defaults (25 deg fins, 30 deg pitch limit) were written in.
  EXPECT_EQ(deg_to_rad(25.0), 25.0 * (3.14159265358979323846 / 180.0));
  EXPECT_EQ(deg_to_rad(30.0), 30.0 * (3.14159265358979323846 / 180.0));
  EXPECT_EQ(kDegPerRad, 180.0 / std::numbers::pi);
  static_assert(deg_to_rad(0.0) == 0.0);  // usable in constant expressions (default member values)
}

}  // namespace
}  // namespace divesim::common
