// Routes on the real Flemish Inland ENC cell 7V7ALBK1.000 (Albertkanaal, Antwerp), when ../shared is
// present (what the loader reads from it: tests/charts/real_chart_test.cpp).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>

#include "bargepilot/charts/chart.hpp"
#include "bargepilot/planner/route_planner.hpp"
#include "real_chart_fixture.hpp"

namespace bargepilot::planner {
namespace {

using namespace bargepilot::charts;

using bargepilot::charts::testing::RealChartTest;
const std::string& kCell = bargepilot::charts::testing::kRealCell;

TEST_F(RealChartTest, RouteAlongTheAlbertkanaalStaysInCharteredWater) {
  PlannerConfig cfg;
  cfg.chart.files = {kCell};
  const RoutePlanner planner(chart_, cfg);
  // From the easternmost to the westernmost Albertkanaal axis vertex that lies in charted water
  // deep enough (the axis ends sit on the coverage boundary, which is not inside the chart).
  NedPoint east{0, -1e9}, west{0, 1e9};
  for (const auto& axis : chart_->axes()) {
    if (axis.name != "Albertkanaal") continue;
    for (const auto& p : axis.points) {
      const PointInfo info = chart_->point_info(p);
      if (!info.water || !(info.depth_m >= 2.8)) continue;
      if (p.east_m > east.east_m) east = p;
      if (p.east_m < west.east_m) west = p;
    }
  }
  ASSERT_GT(east.east_m - west.east_m, 5000.0);  // the cell spans ~9.6 km east-west
  RouteRequest q;
  q.start = chart_->frame().to_geo(east);
  q.goal = chart_->frame().to_geo(west);
  q.draught_m = 2.5;  // + 0.3 UKC <= 3.4 m charted in the canal
  q.ukc_m = 0.3;
  const RouteResult r = planner.plan(q);
  ASSERT_EQ(r.status, RouteStatus::kOk) << r.error;
  ASSERT_GE(r.waypoints.size(), 2u);
  EXPECT_GT(r.length_m, 0.9 * std::hypot(east.north_m - west.north_m, east.east_m - west.east_m));
  for (std::size_t i = 0; i < r.waypoints.size(); ++i) {
    const PointInfo info = chart_->point_info(r.waypoints[i].position);
    EXPECT_TRUE(info.water && !info.land) << "waypoint " << i;
    EXPECT_GE(info.depth_m, 2.8) << "waypoint " << i;
    if (i > 0) {
      const SegmentInfo s = chart_->segment_info(r.waypoints[i - 1].position, r.waypoints[i].position);
      EXPECT_FALSE(s.leaves_water) << "leg " << i;
      EXPECT_FALSE(s.unknown_depth) << "leg " << i;
      EXPECT_GE(s.min_depth_m, 2.8) << "leg " << i;
    }
  }
  EXPECT_DOUBLE_EQ(r.min_depth_m, 3.4);
  std::printf("Albertkanaal route: %zu waypoints, %.0f m, planned in %.1f ms\n", r.waypoints.size(),
              r.length_m, r.planning_time_ms);
}

TEST_F(RealChartTest, UnknownBridgeClearanceIsNotInfinite) {
  // Many bridges here leave VERCLR unset: with an air draught given, a route that passes under one
  // is refused naming the unknown clearance, and accepted only when unknown clearance is allowed.
  int unknown = 0;
  for (const auto& a : chart_->areas()) {
    if (a.kind == AreaKind::kBridge && std::isnan(a.vertical_clearance_m)) ++unknown;
  }
  ASSERT_GT(unknown, 0);
  PlannerConfig cfg;
  const RoutePlanner planner(chart_, cfg);
  // Every Albertkanaal axis edge under a bridge with unset VERCLR, from the graph itself.
  bool any_unknown_edge = false;
  for (const auto& e : planner.graph().edges()) any_unknown_edge |= e.info.unknown_vertical_clearance;
  ASSERT_TRUE(any_unknown_edge);
  // The longest route of the cell (east to west end) passes under them.
  NedPoint east{0, -1e9}, west{0, 1e9};
  for (const auto& axis : chart_->axes()) {
    if (axis.name != "Albertkanaal") continue;
    for (const auto& p : axis.points) {
      const PointInfo info = chart_->point_info(p);
      if (!info.water || !(info.depth_m >= 2.8)) continue;
      if (p.east_m > east.east_m) east = p;
      if (p.east_m < west.east_m) west = p;
    }
  }
  RouteRequest q;
  q.start = chart_->frame().to_geo(east);
  q.goal = chart_->frame().to_geo(west);
  q.draught_m = 2.5;
  q.ukc_m = 0.3;
  q.air_draught_m = 6.0;
  const RouteResult refused = planner.plan(q);
  EXPECT_EQ(refused.status, RouteStatus::kNoRoute);
  EXPECT_NE(refused.error.find("every path passes a bridge of unknown vertical clearance"), std::string::npos)
      << refused.error;
  q.allow_unknown_clearance = true;
  const RouteResult allowed = planner.plan(q);
  EXPECT_EQ(allowed.status, RouteStatus::kOk) << allowed.error;
}

}  // namespace
}  // namespace bargepilot::planner
