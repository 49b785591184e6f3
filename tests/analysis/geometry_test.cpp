// Route and track geometry whose distances follow from elementary geometry. (The hull outlines are
// tested with marine/hull_geometry.hpp, tests/marine/hull_geometry_test.cpp.)
#include "bargepilot/analysis/geometry.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace bargepilot::analysis {
namespace {

constexpr double kTol = 1e-9;  // pure geometry, only rounding

TEST(Geometry, PolylineLengthAndDistance) {
  const NedPoint route[] = {{0, 0}, {300, 0}, {300, 400}};
  EXPECT_NEAR(polyline_length_m(route), 700.0, kTol);
  EXPECT_NEAR(distance_to_polyline_m({150, 10}, route), 10.0, kTol);   // beside leg 1
  EXPECT_NEAR(distance_to_polyline_m({310, 200}, route), 10.0, kTol);  // beside leg 2
  EXPECT_NEAR(distance_to_polyline_m({-30, 40}, route), 50.0, kTol);   // beyond the start: 3-4-5
  EXPECT_TRUE(std::isnan(distance_to_polyline_m({0, 0}, {})));
}

TEST(Geometry, MinDistanceOnInterval) {
  // Relative position passes (10, -5) -> (10, 5): closest at the middle, 10 m.
  const auto m = min_distance_on_interval({10, -5}, {10, 5});
  EXPECT_NEAR(m.distance_m, 10.0, kTol);
  EXPECT_NEAR(m.s, 0.5, kTol);
  // Opening range: the minimum is at the start.
  EXPECT_NEAR(min_distance_on_interval({3, 4}, {6, 8}).s, 0.0, kTol);
}

}  // namespace
}  // namespace bargepilot::analysis
