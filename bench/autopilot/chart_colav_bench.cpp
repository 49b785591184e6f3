// SB-MPC decision time with the grounding cost on the planner's chart (demo cell, main canal),
// 10 targets, configs/autopilot.yaml defaults: the chart queries (3 points every 2 s of prediction
// per behaviour, plus the zero-offset reference per speed factor) on top of SbMpcDecision/10.
//   SbMpcDecisionDemoChart/10            no route in the input: course-offset behaviours.
//   SbMpcDecisionDemoChartLateral/10/T   the same scene with the route (West - P1 - P2) in the
//                                        input, so the behaviours are lateral offsets of the route
//                                        (the autopilot's mode in charted waters); T = 1 gives every
//                                        second target a 1 deg/s turn with 45 deg left, predicted on
//                                        the constant-turn-rate arc (T = 0: all straight).
#include <benchmark/benchmark.h>

#include <cmath>
#include <memory>
#include <random>

#include "bargepilot/autopilot/sbmpc.hpp"
#include "bargepilot/charts/chart.hpp"
#include "bargepilot/charts/chart_config.hpp"
#include "bargepilot/charts/demo_chart.hpp"
#include "bargepilot/core/angles.hpp"

namespace bargepilot::autopilot {
namespace {

const charts::Chart& demo_chart() {
  // The charts library's demo cell at the demo origin, loaded once.
  return *charts::shared_demo_chart();
}

// Own barge eastbound in the West - P1 reach, 10 targets 100-700 m ahead in the canal, half of
// them westbound (fixed seed, the same scene for every variant).
SbMpcInput canal_scene(int n_targets, bool turning_targets) {
  SbMpcInput in;
  in.p_m = Vec2(-8.0, -1950.0);
  in.course_rad = kPi / 2;
  in.speed_m_s = 2.5;
  in.desired_course_rad = kPi / 2;
  in.desired_speed_m_s = 2.5;
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> along(100.0, 700.0), lane(-20.0, 20.0);
  for (int i = 0; i < n_targets; ++i) {
    SbMpcTarget t;
    const bool westbound = i % 2 == 0;
    t.p_m = Vec2(lane(rng), -1950.0 + along(rng));
    const double course = westbound ? -kPi / 2 : kPi / 2;
    t.v_m_s = velocity(course, westbound ? 2.5 : 1.5);
    t.heading_rad = course;
    t.length_m = 38.5;
    t.beam_m = 5.05;
    if (turning_targets && i % 2 == 1) {
      t.turn_rate_rad_s = deg_to_rad(1.0);
      t.turn_left_rad = deg_to_rad(45.0);
    }
    in.targets.push_back(t);
  }
  return in;
}

void SbMpcDecisionDemoChart(benchmark::State& state) {
  SbMpc sb(SbMpcConfig::defaults(), demo_chart());
  const SbMpcInput in = canal_scene(static_cast<int>(state.range(0)), false);
  for (auto _ : state) {
    SbMpcDecision d = sb.decide(in);
    benchmark::DoNotOptimize(d);
    sb.reset();
  }
}
BENCHMARK(SbMpcDecisionDemoChart)->Arg(10)->Unit(benchmark::kMicrosecond);

void SbMpcDecisionDemoChartLateral(benchmark::State& state) {
  SbMpc sb(SbMpcConfig::defaults(), demo_chart());
  SbMpcInput in = canal_scene(static_cast<int>(state.range(0)), state.range(1) != 0);
  using charts::demo::kP1;
  using charts::demo::kP2;
  using charts::demo::kWest;
  in.path = {Vec2(kWest.north_m, kWest.east_m), Vec2(kP1.north_m, kP1.east_m), Vec2(kP2.north_m, kP2.east_m)};
  in.path_active = 1;
  if (!sb.uses_lateral(in)) {
    state.SkipWithError("the scene is not evaluated with lateral offsets");
    return;
  }
  bool lateral = false;
  for (auto _ : state) {
    SbMpcDecision d = sb.decide(in);
    lateral = d.lateral;
    benchmark::DoNotOptimize(d);
    sb.reset();
  }
  state.counters["lateral"] = lateral ? 1.0 : 0.0;
}
BENCHMARK(SbMpcDecisionDemoChartLateral)->Args({10, 0})->Args({10, 1})->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace bargepilot::autopilot
