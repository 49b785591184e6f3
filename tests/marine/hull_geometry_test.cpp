// The hull outlines of hull_geometry.hpp (SB-MPC, `bargepilot run`'s collision check and the
// analysis's contacts and clearances) on rectangles whose distances follow from elementary geometry.
#include "bargepilot/marine/hull_geometry.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <stdexcept>

#include "bargepilot/core/angles.hpp"

namespace bargepilot::marine {
namespace {

constexpr double kTol = 1e-9;  // pure geometry, only rounding

TEST(Hull, CornersFollowHeading) {
  // Heading east: the bow is at east +L/2, starboard is south.
  const auto c = hull_corners({{0, 0}, kPi / 2, 10.0, 2.0});
  EXPECT_NEAR(c[0].east_m, 5.0, kTol);  // bow-starboard
  EXPECT_NEAR(c[0].north_m, -1.0, kTol);
  EXPECT_NEAR(c[2].east_m, -5.0, kTol);  // stern-port
  EXPECT_NEAR(c[2].north_m, 1.0, kTol);
}

TEST(Hull, SideBySide) {
  const HullOutline a{{0, 0}, 0.0, 10.0, 2.0};
  // Beams 2 m: centres 2.0 m apart abeam means the sides touch; 2.5 m leaves 0.5 m.
  EXPECT_TRUE(hulls_touch(a, {{0, 2.0}, 0.0, 10.0, 2.0}));
  EXPECT_NEAR(hull_clearance_m(a, {{0, 2.0}, 0.0, 10.0, 2.0}), 0.0, kTol);
  EXPECT_FALSE(hulls_touch(a, {{0, 2.5}, 0.0, 10.0, 2.0}));
  EXPECT_NEAR(hull_clearance_m(a, {{0, 2.5}, 0.0, 10.0, 2.0}), 0.5, kTol);
  // Reciprocal heading changes nothing for a rectangle.
  EXPECT_NEAR(hull_clearance_m(a, {{3, 2.5}, kPi, 10.0, 2.0}), 0.5, kTol);
}

TEST(Hull, EndOn) {
  const HullOutline a{{0, 0}, 0.0, 10.0, 2.0};
  // Bow at north 5, the other's stern at 11 - 5 = 6: 1 m gap.
  EXPECT_NEAR(hull_clearance_m(a, {{11, 0}, 0.0, 10.0, 2.0}), 1.0, kTol);
  EXPECT_FALSE(hulls_touch(a, {{11, 0}, 0.0, 10.0, 2.0}));
}

TEST(Hull, RotatedCornerNearMiss) {
  const HullOutline a{{0, 0}, 0.0, 10.0, 2.0};
  // A 2 x 2 square at 45 deg reaches sqrt(2) from its centre towards a's starboard side (east = 1).
  const double e = 1.0 + std::sqrt(2.0) + 0.3;
  const HullOutline b{{0, e}, kPi / 4, 2.0, 2.0};
  EXPECT_FALSE(hulls_touch(a, b));
  EXPECT_NEAR(hull_clearance_m(a, b), 0.3, 1e-9);
  // 0.31 m closer, the corner is inside a.
  EXPECT_TRUE(hulls_touch(a, {{0, e - 0.31}, kPi / 4, 2.0, 2.0}));
}

TEST(Hull, CrossingTBone) {
  const HullOutline a{{0, 0}, 0.0, 10.0, 2.0};
  // Crossing at right angles, stern end at east 5.5 - 5 = 0.5, inside a (|east| <= 1).
  EXPECT_TRUE(hulls_touch(a, {{0, 5.5}, kPi / 2, 10.0, 2.0}));
  // 6.5: stern end at east 1.5 -> 0.5 m clear. A centre-distance test (6.5 m) would say nothing.
  EXPECT_NEAR(hull_clearance_m(a, {{0, 6.5}, kPi / 2, 10.0, 2.0}), 0.5, kTol);
}

TEST(Hull, RejectsBadInput) {
  const HullOutline a{{0, 0}, 0.0, 10.0, 2.0};
  EXPECT_THROW(hulls_touch(a, {{0, 5}, 0.0, 0.0, 2.0}), std::invalid_argument);
  EXPECT_THROW(hull_clearance_m(a, {{std::nan(""), 5}, 0.0, 10.0, 2.0}), std::invalid_argument);
}

TEST(Hull, RejectsEveryBadField) {
  const HullOutline a{{0, 0}, 0.0, 10.0, 2.0};
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  for (const HullOutline& bad : {HullOutline{{nan, 0}, 0.0, 10.0, 2.0}, HullOutline{{0, inf}, 0.0, 10.0, 2.0},
                                 HullOutline{{0, 5}, nan, 10.0, 2.0}, HullOutline{{0, 5}, 0.0, inf, 2.0},
                                 HullOutline{{0, 5}, 0.0, 10.0, -2.0}, HullOutline{{0, 5}, 0.0, 10.0, 0.0}}) {
    EXPECT_THROW(hulls_touch(a, bad), std::invalid_argument);
    EXPECT_THROW(hulls_touch(bad, a), std::invalid_argument);
    EXPECT_THROW(hull_clearance_m(a, bad), std::invalid_argument);
    EXPECT_THROW(hull_clearance_m(bad, a), std::invalid_argument);
  }
}

// The figures SB-MPC's own rectangle distance was tested with (the 38.5 m x 5.05 m demo barge).
TEST(Hull, BargeFigures) {
  constexpr double kL = 38.5, kB = 5.05;
  const HullOutline own{{0, 0}, 0.0, kL, kB};
  // Side by side, 8 m between centre lines: 8 - 5.05 = 2.95 m between the hulls.
  EXPECT_NEAR(hull_clearance_m(own, {{0, 8}, kPi, kL, kB}), 8.0 - kB, 1e-12);
  // End to end on one line, 50 m between centres: 50 - 38.5.
  EXPECT_NEAR(hull_clearance_m(own, {{50, 0}, 0, kL, kB}), 50.0 - kL, 1e-12);
  // Diagonal offset abeam-astern (20 m back, 25 m across): the hulls are 25 - 5.05 apart, not less.
  EXPECT_NEAR(hull_clearance_m(own, {{-20, -25}, 0, kL, kB}), 25.0 - kB, 1e-12);
  // Overlapping: exactly 0 (SB-MPC puts its own 0.1 m floor on top, at its call site).
  EXPECT_EQ(hull_clearance_m(own, {{10, 1}, 0.3, kL, kB}), 0.0);
  EXPECT_TRUE(hulls_touch(own, {{10, 1}, 0.3, kL, kB}));
}

TEST(Hull, SymmetricInItsArguments) {
  const HullOutline a{{3, -2}, 0.7, 38.5, 5.05};
  const HullOutline b{{40, 31}, -2.1, 110.0, 11.4};
  EXPECT_DOUBLE_EQ(hull_clearance_m(a, b), hull_clearance_m(b, a));
  EXPECT_EQ(hulls_touch(a, b), hulls_touch(b, a));
}

}  // namespace
}  // namespace bargepilot::marine
