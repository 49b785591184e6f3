#include "bargepilot/core/angles.hpp"

#include <gtest/gtest.h>

#include <limits>

namespace bargepilot {
namespace {

TEST(Angles, WrapKeepsValuesInsideHalfOpenInterval) {
  EXPECT_DOUBLE_EQ(wrap_pi(0.0), 0.0);
  EXPECT_DOUBLE_EQ(wrap_pi(kPi), kPi);   // +pi stays
  EXPECT_DOUBLE_EQ(wrap_pi(-kPi), kPi);  // -pi maps to +pi: one value at the seam
  EXPECT_NEAR(wrap_pi(3 * kPi), kPi, 1e-12);
  EXPECT_NEAR(wrap_pi(-3 * kPi), kPi, 1e-12);
  EXPECT_NEAR(wrap_pi(2 * kPi + 0.1), 0.1, 1e-12);
  EXPECT_NEAR(wrap_pi(-2 * kPi - 0.1), -0.1, 1e-12);
}

TEST(Angles, WrapAtTheSeamIsContinuousFromBothSides) {
  const double eps = 1e-9;
  EXPECT_NEAR(wrap_pi(kPi + eps), -kPi + eps, 1e-12);
  EXPECT_NEAR(wrap_pi(-kPi - eps), kPi - eps, 1e-12);
  for (double a = -20.0; a <= 20.0; a += 0.01) {
    const double w = wrap_pi(a);
    EXPECT_GT(w, -kPi);
    EXPECT_LE(w, kPi);
    EXPECT_NEAR(std::remainder(w - a, kTwoPi), 0.0, 1e-9);
  }
}

TEST(Angles, DifferenceTakesTheShortWayAcrossTheSeam) {
  // 179 deg to -179 deg is a 2 deg turn to starboard, not 358 deg to port.
  EXPECT_NEAR(angle_diff(deg_to_rad(-179.0), deg_to_rad(179.0)), deg_to_rad(2.0), 1e-12);
  EXPECT_NEAR(angle_diff(deg_to_rad(179.0), deg_to_rad(-179.0)), deg_to_rad(-2.0), 1e-12);
  EXPECT_NEAR(angle_diff(deg_to_rad(10.0), deg_to_rad(350.0)), deg_to_rad(20.0), 1e-12);
}

TEST(Angles, NonFiniteIsNotHidden) {
  EXPECT_TRUE(std::isnan(wrap_pi(std::numeric_limits<double>::quiet_NaN())));
  EXPECT_TRUE(std::isinf(wrap_pi(std::numeric_limits<double>::infinity())));
}

TEST(Angles, DegreeConversionRoundTrips) {
  EXPECT_DOUBLE_EQ(rad_to_deg(deg_to_rad(123.456)), 123.456);
  EXPECT_DOUBLE_EQ(deg_to_rad(180.0), kPi);
  EXPECT_NEAR(wrap_2pi(-0.5), kTwoPi - 0.5, 1e-12);
}

}  // namespace
}  // namespace bargepilot
