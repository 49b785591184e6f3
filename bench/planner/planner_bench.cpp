// Planner benchmarks (issue 4): chart load + graph build of the real cell, route query time
// (median, p99), chart point/segment queries (the WaterModel calls SB-MPC makes), and OMPL solve
// time to a given path quality. Run: build/bin/planner_bench (the real-cell cases are skipped
// when ../shared/charts/7V7ALBK1.000 is absent).
#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include "bargepilot/charts/chart.hpp"
#include "bargepilot/charts/demo_chart.hpp"
#include "bargepilot/planner/route_planner.hpp"

namespace {

using namespace bargepilot;
using namespace bargepilot::charts;
using namespace bargepilot::planner;

const std::string kCell = std::string(BARGEPILOT_SOURCE_DIR) + "/../shared/charts/7V7ALBK1.000";

std::shared_ptr<const Chart> real_chart() {
  static std::shared_ptr<const Chart> chart =
      std::filesystem::exists(kCell) ? std::make_shared<const Chart>(load_chart({kCell})) : nullptr;
  return chart;
}

std::shared_ptr<const Chart> demo_chart() {
  static std::shared_ptr<const Chart> chart = [] {
    ChartLoadOptions o;
    o.origin = demo::kOrigin;
    return std::make_shared<const Chart>(load_chart({demo_chart_vsimem_path()}, o));
  }();
  return chart;
}

/// Request: Albertkanaal east to west end (the longest route in the cell), draught 2.5 m + 0.3 m UKC.
RouteRequest real_request(const Chart& chart) {
  NedPoint east{0, -1e9}, west{0, 1e9};
  for (const auto& axis : chart.axes()) {
    if (axis.name != "Albertkanaal") continue;
    for (const auto& p : axis.points) {
      const PointInfo info = chart.point_info(p);
      if (!info.water || !(info.depth_m >= 2.8)) continue;
      if (p.east_m > east.east_m) east = p;
      if (p.east_m < west.east_m) west = p;
    }
  }
  RouteRequest q;
  q.start = chart.frame().to_geo(east);
  q.goal = chart.frame().to_geo(west);
  q.draught_m = 2.5;
  q.ukc_m = 0.3;
  return q;
}

void set_percentiles(benchmark::State& state, std::vector<double> ms) {
  if (ms.empty()) return;
  std::sort(ms.begin(), ms.end());
  state.counters["median_ms"] = ms[ms.size() / 2];
  state.counters["p99_ms"] = ms[std::min(ms.size() - 1, static_cast<std::size_t>(0.99 * ms.size()))];
}

void BM_RealChartLoadAndGraphBuild(benchmark::State& state) {
  if (!std::filesystem::exists(kCell)) {
    state.SkipWithError("real cell absent");
    return;
  }
  for (auto _ : state) {
    auto chart = std::make_shared<const Chart>(load_chart({kCell}));
    RoutePlanner planner(chart, PlannerConfig{});
    benchmark::DoNotOptimize(planner.graph().edges().size());
  }
}
BENCHMARK(BM_RealChartLoadAndGraphBuild)->Unit(benchmark::kMillisecond)->Iterations(5);

void BM_RealRouteQuery(benchmark::State& state) {
  auto chart = real_chart();
  if (!chart) {
    state.SkipWithError("real cell absent");
    return;
  }
  const RoutePlanner planner(chart, PlannerConfig{});
  const RouteRequest q = real_request(*chart);
  std::vector<double> ms;
  for (auto _ : state) {
    const RouteResult r = planner.plan(q);
    if (r.status != RouteStatus::kOk) state.SkipWithError(r.error.c_str());
    ms.push_back(r.planning_time_ms);
  }
  set_percentiles(state, ms);
}
BENCHMARK(BM_RealRouteQuery)->Unit(benchmark::kMillisecond)->Iterations(200);

void BM_DemoRouteQuery(benchmark::State& state) {
  const RoutePlanner planner(demo_chart(), PlannerConfig{});
  RouteRequest q;
  q.start = demo_chart()->frame().to_geo(demo::kWest);
  q.goal = demo_chart()->frame().to_geo(demo::kBasinCorner);
  q.draught_m = 1.5;
  q.air_draught_m = 7.0;
  std::vector<double> ms;
  for (auto _ : state) {
    const RouteResult r = planner.plan(q);
    if (r.status != RouteStatus::kOk) state.SkipWithError(r.error.c_str());
    ms.push_back(r.planning_time_ms);
  }
  set_percentiles(state, ms);
}
BENCHMARK(BM_DemoRouteQuery)->Unit(benchmark::kMillisecond)->Iterations(500);

/// WaterModel queries at random points / random 50 m segments inside the real cell's extent.
void BM_RealDepthQuery(benchmark::State& state) {
  auto chart = real_chart();
  if (!chart) {
    state.SkipWithError("real cell absent");
    return;
  }
  const auto b = chart->bounds_ned();
  std::mt19937 rng(1);
  std::uniform_real_distribution<double> n(b[0], b[2]), e(b[1], b[3]);
  std::vector<NedPoint> pts(4096);
  for (auto& p : pts) p = {n(rng), e(rng)};
  std::size_t i = 0;
  const bool segments = state.range(0) == 1;
  for (auto _ : state) {
    const NedPoint p = pts[i++ & 4095];
    if (segments) {
      benchmark::DoNotOptimize(chart->segment_navigable(p, {p.north_m + 35.0, p.east_m + 35.0}, 2.8));
    } else {
      benchmark::DoNotOptimize(chart->depth_m(p));
    }
  }
}
BENCHMARK(BM_RealDepthQuery)->Arg(0)->Arg(1)->ArgName("segment");

/// OMPL (Informed RRT* by default) from the demo harbour-basin corner to the west canal, stopping
/// once the path is within 10 % of the graph route's length: reports the solve time to that quality.
void BM_OmplToQuality(benchmark::State& state) {
  static const char* kPlanners[] = {"rrtstar", "informed_rrtstar", "prmstar", "bitstar"};
  PlannerConfig cfg;
  const RoutePlanner graph_planner(demo_chart(), cfg);
  RouteRequest q;
  q.start = demo_chart()->frame().to_geo(demo::kBasinCorner);
  q.goal = demo_chart()->frame().to_geo({0.0, -1600.0});
  q.draught_m = 2.0;
  const RouteResult ref = graph_planner.plan(q);
  const NedPoint s = demo::kBasinCorner, g{0.0, -1600.0};
  const double straight = std::hypot(s.north_m - g.north_m, s.east_m - g.east_m);
  cfg.ompl.planner = kPlanners[state.range(0)];
  cfg.ompl.time_budget_s = 5.0;
  cfg.ompl.cost_threshold_factor = 1.10 * ref.graph_length_m / straight;
  const RoutePlanner planner(demo_chart(), cfg);
  q.method = "ompl";
  std::vector<double> ms;
  int reached = 0;
  for (auto _ : state) {
    const RouteResult r = planner.plan(q);
    ms.push_back(r.planning_time_ms);
    reached += r.status == RouteStatus::kOk && r.length_m <= 1.10 * ref.graph_length_m;
  }
  set_percentiles(state, ms);
  state.counters["reached_quality"] = static_cast<double>(reached) / static_cast<double>(ms.size());
  state.SetLabel(cfg.ompl.planner);
}
BENCHMARK(BM_OmplToQuality)->DenseRange(0, 3)->Unit(benchmark::kMillisecond)->Iterations(10);

}  // namespace
