// Cost of the indices: `bargepilot run` calls hulls_touch for every target at every step, and
// compute_indices once at the end; `analyze` calls compute_indices on whole logs.
// Request: a one-hour voyage at 10 Hz (36 001 own states and autopilot cycles) with two targets
// reported at 1 Hz, along a 3-leg route. Run: build-*/bin/analysis_bench --benchmark_repetitions=5
// --benchmark_report_aggregates_only=true (medians are the figures to quote).
#include <benchmark/benchmark.h>

#include <cmath>
#include <string>
#include <vector>

#include "bargepilot/analysis/performance_indices.hpp"
#include "bargepilot/core/angles.hpp"
#include "bargepilot/marine/hull_geometry.hpp"

namespace bargepilot::analysis {
namespace {

using marine::HullOutline;

RunRecord one_hour_voyage(int n_targets = 2) {
  RunRecord r;
  r.routes.push_back(Route{0.0, {{0, 0, 3.0}, {4000, 0, 3.0}, {6000, 2000, 3.0}, {11000, 2000, 3.0}}});
  for (int k = 0; k <= 36000; ++k) {
    const double t = 0.1 * k;
    OwnShipSample s;
    s.t_s = t;
    s.north_m = 3.0 * t;
    s.east_m = 5.0 * std::sin(0.01 * t);
    s.heading_rad = s.course_rad = 0.02 * std::sin(0.01 * t);
    s.sog_m_s = s.stw_m_s = 3.0;
    s.rudder_rad = deg_to_rad(4.0) * std::sin(0.1 * t);
    s.propeller_rpm = 250.0;
    s.water_depth_m = 5.0;
    r.own.push_back(s);
    AutopilotSample a;
    a.t_s = t;
    a.mode = AutopilotMode::kTrack;
    a.heading_ref_rad = 0.0;
    a.cycle_time_ms = 1.0;
    r.autopilot.push_back(a);
  }
  std::vector<std::string> ids;
  for (int id = 0; id < n_targets; ++id) {
    std::string name(1, 't');
    name += std::to_string(id + 1);
    ids.push_back(name);
    (void)r.target(name);
  }
  for (int id = 0; id < n_targets; ++id) {
    auto& tr = r.target(ids[static_cast<std::size_t>(id)]);
    for (int k = 0; k <= 3600; ++k) {
      tr.samples.push_back({double(k), 11000.0 - 2.5 * k, 20.0 + 10.0 * id, kPi, 2.5, kPi, 38.5, 5.05});
    }
  }
  return r;
}

void BM_ComputeIndicesOneHour(benchmark::State& state) {
  const RunRecord r = one_hour_voyage();
  IndexOptions o;
  o.own_draught_m = 2.5;
  o.own_length_m = 38.5;
  o.own_beam_m = 5.05;
  for (auto _ : state) benchmark::DoNotOptimize(compute_indices(r, o));
}
BENCHMARK(BM_ComputeIndicesOneHour)->Unit(benchmark::kMillisecond);

// Worst case of the target-pair indices: N targets in one lane (every pair's track boxes overlap,
// so every pair is walked), N (N - 1) / 2 pairs over an hour of 1 Hz reports.
void BM_ComputeIndicesOneHourTargets(benchmark::State& state) {
  const RunRecord r = one_hour_voyage(static_cast<int>(state.range(0)));
  IndexOptions o;
  o.own_draught_m = 2.5;
  o.own_length_m = 38.5;
  o.own_beam_m = 5.05;
  for (auto _ : state) benchmark::DoNotOptimize(compute_indices(r, o));
  state.counters["pairs"] = static_cast<double>(state.range(0) * (state.range(0) - 1) / 2);
}
BENCHMARK(BM_ComputeIndicesOneHourTargets)->Arg(2)->Arg(10)->Arg(50)->Unit(benchmark::kMillisecond);

void BM_HullsTouch(benchmark::State& state) {
  const HullOutline a{{0, 0}, 0.3, 38.5, 5.05};
  HullOutline b{{30, 8}, 2.9, 38.5, 5.05};
  for (auto _ : state) {
    b.center.east_m += 1e-9;  // defeat hoisting
    benchmark::DoNotOptimize(marine::hulls_touch(a, b));
  }
}
BENCHMARK(BM_HullsTouch);

void BM_HullClearance(benchmark::State& state) {
  const HullOutline a{{0, 0}, 0.3, 38.5, 5.05};
  HullOutline b{{30, 8}, 2.9, 38.5, 5.05};
  for (auto _ : state) {
    b.center.east_m += 1e-9;
    benchmark::DoNotOptimize(marine::hull_clearance_m(a, b));
  }
}
BENCHMARK(BM_HullClearance);

}  // namespace
}  // namespace bargepilot::analysis
