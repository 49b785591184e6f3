// Plant benchmarks (Google Benchmark; no test asserts timing):
//  * BM_Rk4Step/<vessel>: one MmgVessel::step (4 right-hand sides + closed-form actuators) in a
//    steady 20 deg turn in 1.5 T water (shallow-water coefficients cached), ns per step.
//  * BM_SimulationRealtimeFactor: Simulation::step of configs/plant.yaml (barge, 5 m water,
//    uniform current, one kinematic target, AIS noise) with a sinusoidal rudder; the counter
//    sim_s_per_wall_s is simulated seconds per wall-clock second.
// Run: build-plant/bin/plant_bench --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
#include <benchmark/benchmark.h>

#include <atomic>
#include <cmath>
#include <cstdlib>
#include <new>
#include <string>

#include "bargepilot/core/angles.hpp"
#include "bargepilot/plant/manoeuvres.hpp"
#include "bargepilot/plant/plant_config.hpp"
#include "bargepilot/plant/simulation.hpp"

// Replacing the global operator new/delete pair with malloc/free is correct, but GCC's
// -Wmismatched-new-delete sees the inlined free() against `new` and complains.
#pragma GCC diagnostic ignored "-Wmismatched-new-delete"
// Counts heap allocations so the benchmark can show that the hot path allocates nothing.
static std::atomic<long long> g_allocations{0};
void* operator new(std::size_t n) {
  ++g_allocations;
  if (void* p = std::malloc(n == 0 ? 1 : n)) return p;
  throw std::bad_alloc();
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }

namespace {

using namespace bargepilot;
using namespace bargepilot::plant;

const std::string kConfigs = std::string(BARGEPILOT_SOURCE_DIR) + "/configs/";

void BM_Rk4Step(benchmark::State& state, const char* file) {
  const VesselParams v = load_vessel_file(kConfigs + "vessels/" + file);
  MmgVessel ves(v);
  const ConstantDepthWater water(1.5 * v.draught_m);
  const CurrentField current = CurrentField::uniform(0.1, 0.5);
  MmgModel probe(v);
  probe.set_depth(1.5 * v.draught_m);
  const double rpm = std::min(self_propulsion_rpm(probe, 0.8 * v.service_speed_m_s), v.actuators.rpm_max);
  ves.reset({0, 0}, 0.0, 0.8 * v.service_speed_m_s, rpm);
  ves.set_command(deg_to_rad(20.0), rpm);
  const double dt = v.length_m > 20.0 ? 0.1 : 0.05;
  for (int i = 0; i < 2000; ++i) ves.step(dt, water, &current);  // into the steady turn
  const long long alloc0 = g_allocations.load();
  for (auto _ : state) {
    ves.step(dt, water, &current);
    benchmark::DoNotOptimize(ves.state());
  }
  state.SetItemsProcessed(state.iterations());
  state.counters["allocs_per_step"] =
      static_cast<double>(g_allocations.load() - alloc0) / static_cast<double>(state.iterations());
}
BENCHMARK_CAPTURE(BM_Rk4Step, kvlcc2, "kvlcc2.yaml");
BENCHMARK_CAPTURE(BM_Rk4Step, autobarge, "autobarge.yaml");
BENCHMARK_CAPTURE(BM_Rk4Step, cemt_va, "cemt_va.yaml");

void BM_SimulationRealtimeFactor(benchmark::State& state) {
  const PlantConfig c = load_plant_config_file(kConfigs + "plant.yaml");
  Simulation sim(c);
  std::int64_t steps = 0;
  const long long alloc0 = g_allocations.load();
  for (auto _ : state) {
    sim.set_command(deg_to_rad(15.0) * std::sin(0.01 * sim.time_s()), 250.0);
    sim.step();
    if (sim.state_due()) benchmark::DoNotOptimize(sim.own_state());
    ++steps;
  }
  state.counters["allocs_per_step"] =
      static_cast<double>(g_allocations.load() - alloc0) / static_cast<double>(steps);
  state.counters["sim_s_per_wall_s"] =
      benchmark::Counter(static_cast<double>(steps) * c.dt_s, benchmark::Counter::kIsRate);
}
BENCHMARK(BM_SimulationRealtimeFactor);

}  // namespace
