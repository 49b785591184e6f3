// The whole stack in lockstep, driven by the orchestrator (`bargepilot run`): plant, planner and
// autopilot as separate processes, and the same components hosted in this process on memq://
// (`--in-process`), on the default demo and on a one-hour open-water voyage, in the same run.
// Five repetitions each; the median is the figure (a 2-core machine shared with builds is noisy).
// Reported: wall time of the voyage (manual time), simulated seconds per wall second
// (real_time_factor) and simulated seconds. Process start-up (chart load, identification) is
// excluded from the manual time and reported as setup_s.
#include <benchmark/benchmark.h>

#include <filesystem>

#include "support/orchestrator.hpp"

namespace {

void run(benchmark::State& state, const std::string& scenario, bool in_process) {
  namespace fs = std::filesystem;
  setenv("BARGEPILOT_BIN_DIR", (fs::read_symlink("/proc/self/exe").parent_path()).c_str(), 1);
  for (auto _ : state) {
    bargepilot::tools::RunOptions o;
    o.scenario_file = std::string(BARGEPILOT_SOURCE_DIR) + "/configs/scenarios/" + scenario;
    o.run_dir = (fs::temp_directory_path() / ("bp_stack_bench_" + std::to_string(getpid()))).string();
    o.quiet = true;
    o.in_process = in_process;
    const auto s = bargepilot::tools::run_scenario(o);
    const double voyage = s.value("voyage_wall_time_s", 0.0);
    state.SetIterationTime(voyage);
    state.counters["real_time_factor"] =
        s["real_time_factor"].is_number() ? s["real_time_factor"].get<double>() : 0.0;
    state.counters["sim_s"] = s.value("sim_time_s", 0.0);
    state.counters["setup_s"] = s.value("wall_time_s", 0.0) - voyage;
    state.SetLabel(s.value("outcome", "?"));
    fs::remove_all(o.run_dir);
  }
}

}  // namespace

#define BARGEPILOT_STACK_BENCH(name, file, in_process)        \
  BENCHMARK_CAPTURE(run, name, std::string(file), in_process) \
      ->UseManualTime()                                       \
      ->Iterations(1)                                         \
      ->Repetitions(5)                                        \
      ->Unit(benchmark::kSecond)

BARGEPILOT_STACK_BENCH(default_demo, "default.yaml", false);
BARGEPILOT_STACK_BENCH(default_demo_in_process, "default.yaml", true);
BARGEPILOT_STACK_BENCH(one_hour_open_water, "open_water_hour.yaml", false);
BARGEPILOT_STACK_BENCH(one_hour_open_water_in_process, "open_water_hour.yaml", true);
