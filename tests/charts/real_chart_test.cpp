// The real Flemish Inland ENC cell 7V7ALBK1.000 (Albertkanaal, Antwerp), when ../shared is present:
// what the loader reads (routes on it: tests/planner/real_chart_route_test.cpp).
// Expected counts: ../shared/reference/s57_gdal.md §5 (measured with the stock dictionary; boylat and
// wtwgag are read into their own layers here because the project's dictionary has them).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>

#include "bargepilot/charts/chart.hpp"
#include "real_chart_fixture.hpp"

namespace bargepilot::charts {
namespace {

using bargepilot::charts::testing::RealChartTest;
const std::string& kCell = bargepilot::charts::testing::kRealCell;

TEST_F(RealChartTest, LoadsDepthLandAxesAndBridges) {
  const auto& counts = chart_->cells().at(0).layer_feature_counts;
  EXPECT_EQ(counts.at("DEPARE"), 10);
  EXPECT_EQ(counts.at("LNDARE"), 14);
  EXPECT_EQ(counts.at("bridge"), 58);
  EXPECT_EQ(counts.at("wtwaxs"), 12);
  EXPECT_EQ(counts.at("notmrk"), 109);
  EXPECT_EQ(counts.count("Generic"), 0u);  // every class is in the project's dictionary
  EXPECT_EQ(counts.at("boylat"), 3);
  EXPECT_EQ(chart_->cells().at(0).scale, 5000);
  EXPECT_EQ(chart_->axes().size(), 12u);
  int depth = 0, unknown = 0, land = 0, bridges = 0, drying = 0;
  for (const auto& a : chart_->areas()) {
    if (a.kind == AreaKind::kDepth) {
      ++depth;
      if (std::isnan(a.drval1_m)) ++unknown;
      if (a.drval1_m < 0) ++drying;
    }
    land += a.kind == AreaKind::kLand;
    bridges += a.kind == AreaKind::kBridge;
  }
  EXPECT_EQ(depth, 10);
  EXPECT_EQ(unknown, 8);  // the bank-side polygons with only DRVAL2: unknown, never 0
  EXPECT_EQ(drying, 1);   // DRVAL1 = -1
  EXPECT_GE(land, 14);    // multi-polygons become one area per polygon
  EXPECT_EQ(bridges, 58);
  const auto [lo, hi] = chart_->depth_range_m();
  EXPECT_DOUBLE_EQ(lo, -1.0);
  EXPECT_DOUBLE_EQ(hi, 3.4);
}

}  // namespace
}  // namespace bargepilot::charts
