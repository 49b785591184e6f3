// The water models without a chart: OpenWater (what a component sails in with no chart) and
// ConstantDepthWater, and the sampled default of segment_navigable.
#include "bargepilot/charts/water.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace bargepilot {
namespace {

TEST(OpenWater, IsInfinitelyDeepAndNavigableEverywhere) {
  const OpenWater open;
  for (const NedPoint p : {NedPoint{0, 0}, NedPoint{-1e6, 3e5}, NedPoint{1e9, -1e9}}) {
    EXPECT_TRUE(std::isinf(open.depth_m(p)) && open.depth_m(p) > 0.0);
    EXPECT_TRUE(open.is_navigable(p, 25.0));
  }
  EXPECT_TRUE(open.segment_navigable({0, 0}, {1e5, -1e5}, 25.0));
  EXPECT_TRUE(open.is_open());
  EXPECT_TRUE(open_water().is_open());
  EXPECT_EQ(&open_water(), &open_water());  // one shared instance
}

TEST(ConstantDepthWater, IsNavigableForWhatItsDepthCarries) {
  const ConstantDepthWater w(3.0);
  EXPECT_DOUBLE_EQ(w.depth_m({10, 20}), 3.0);
  EXPECT_TRUE(w.is_navigable({10, 20}, 3.0));
  EXPECT_FALSE(w.is_navigable({10, 20}, 3.1));
  EXPECT_FALSE(w.is_open());  // it can be too shallow: not open water
}

// A half plane of land (north > 100 m): the sampled default finds the crossing.
class HalfPlane final : public WaterModel {
 public:
  double depth_m(NedPoint p) const override { return p.north_m > 100.0 ? 0.0 : 5.0; }
  bool is_navigable(NedPoint p, double min_depth_m) const override { return depth_m(p) >= min_depth_m; }
};

TEST(WaterModel, DefaultSegmentCheckSamplesTheSegment) {
  const HalfPlane w;
  EXPECT_TRUE(w.segment_navigable({0, 0}, {99, 500}, 2.0));
  EXPECT_FALSE(w.segment_navigable({0, 0}, {200, 0}, 2.0));
  EXPECT_FALSE(w.segment_navigable({0, 0}, {0, 0}, 6.0));  // a point too shallow
}

}  // namespace
}  // namespace bargepilot
