// `bargepilot run --in-process` against the multi-process run of the same scenario: the components
// hosted in one process on memq:// must give the same voyage, so every field of the summary is
// equal except those that measure the machine rather than the voyage:
//   - wall-clock figures (scripts/compare_summaries.py's list: max_cycle_ms, real_time_factor,
//     voyage_wall_time_s, wall_time_s) and where the run was written (run_dir, log, analyze_command);
//   - log_events and processes/*/msgs_received: the log and the final heartbeats' counters go on
//     while the components are stopped after the decision (half a second of wall time of lingering
//     and stopping, in which a multi-process plant may have run on and the heartbeats are on wall
//     time), so they count how long stopping took;
//   - processes/planner/detail: it quotes how long planning took on this machine ("... in 0.4 ms").
// Everything else (outcome, sim_time_s, every index, status_samples, the targets, events, exit
// status, each process's state and msgs_rejected) must be identical, not close.
#include <gtest/gtest.h>

#include <map>
#include <nlohmann/json.hpp>
#include <set>
#include <string>

#include "hil_cli.hpp"

namespace bargepilot::tools::hil {
namespace {

const std::string kSrc = BARGEPILOT_SOURCE_DIR;

// Every leaf of the summary under its path ("/kpi/arrival_time_s", "/targets[0]/id").
void flatten(const json& j, const std::string& path, std::map<std::string, json>& out) {
  if (j.is_object()) {
    for (const auto& [k, v] : j.items()) flatten(v, path + "/" + k, out);
  } else if (j.is_array()) {
    for (std::size_t i = 0; i < j.size(); ++i) flatten(j[i], path + "[" + std::to_string(i) + "]", out);
  } else {
    out[path] = j;
  }
}

std::map<std::string, json> flat(const json& j) {
  std::map<std::string, json> out;
  flatten(j, "", out);
  return out;
}

bool machine_dependent(const std::string& path) {
  static const std::set<std::string> kWall{"max_cycle_ms",    "real_time_factor", "voyage_wall_time_s",
                                           "wall_time_s",     "run_dir",          "log",
                                           "analyze_command", "log_events",       "msgs_received"};
  return kWall.count(path.substr(path.rfind('/') + 1)) > 0 || path == "/processes/planner/detail";
}

void expect_same_voyage(const std::string& scenario, const std::string& tag) {
  const json multi = run_scenario_file(kSrc + scenario, tag + "_mp");
  const json in = run_scenario_file(kSrc + scenario, tag + "_ip", {"--in-process"});
  ASSERT_TRUE(multi.contains("kpi")) << why(multi);
  ASSERT_TRUE(in.contains("kpi")) << why(in);
  EXPECT_EQ(multi.value("mode", ""), "lockstep");
  const auto a = flat(multi), b = flat(in);
  int compared = 0;
  for (const auto& [k, v] : a) {
    if (machine_dependent(k)) continue;
    ++compared;
    const auto it = b.find(k);
    if (it == b.end()) {
      ADD_FAILURE() << scenario << ": " << k << " only in the multi-process summary";
    } else {
      EXPECT_EQ(v, it->second) << scenario << ": " << k;
    }
  }
  for (const auto& [k, v] : b)
    EXPECT_TRUE(a.count(k) > 0 || machine_dependent(k)) << scenario << ": " << k << " only in-process";
  EXPECT_GT(compared, 40) << scenario;
}

TEST(HilInProcess, DefaultDemoIsTheSameVoyageInOneProcess) {
  expect_same_voyage("/configs/scenarios/default.yaml", "ip_default");
}

// Two targets, one of them steered by its own autopilot inside the plant.
TEST(HilInProcess, TwoTargetsOneAutopilotedAreTheSameVoyageInOneProcess) {
  expect_same_voyage("/configs/scenarios/two_targets.yaml", "ip_two_targets");
}

// Injected input loss (drop_ratio on VESSEL_STATE, seeded) applied to the components' nodes.
TEST(HilInProcess, StateLossIsTheSameVoyageInOneProcess) {
  expect_same_voyage("/tests/hil/scenarios/state_loss.yaml", "ip_state_loss");
}

// Garbage on every channel, published on the shared LCM, rejected and counted by each component.
TEST(HilInProcess, GarbageIsTheSameVoyageInOneProcess) {
  expect_same_voyage("/tests/hil/scenarios/garbage.yaml", "ip_garbage");
}

// The kill fault in-process: the plant stops stepping and hearing; the autopilot notices SIM_CLOCK
// silence as it does across processes. (Not compared: after the kill the autopilot cycles on wall
// time by design.)
TEST(HilInProcess, KilledPlantPutsTheAutopilotInFallbackInOneProcess) {
  const json s =
      run_scenario_file(kSrc + "/tests/hil/scenarios/kill_plant.yaml", "ip_kill_plant", {"--in-process"});
  ASSERT_EQ(s.value("outcome", ""), "error") << why(s);
  EXPECT_NE(s["error"].get<std::string>().find("plant"), std::string::npos) << why(s);
  ASSERT_TRUE(s["fallback_detected_after_s"].is_number()) << why(s);
  EXPECT_LT(s["fallback_detected_after_s"].get<double>(), 3.0) << why(s);
  EXPECT_EQ(s["process_exit_status"]["plant"], "killed by fault") << why(s);
}

// memq:// is invisible outside the process: a udpm URL in-process is refused before anything starts.
TEST(HilInProcess, InProcessRefusesAUrlOtherProcessesWouldNeed) {
  setenv("BARGEPILOT_BIN_DIR", BARGEPILOT_BIN_DIR, 1);
  const fs::path dir = fs::temp_directory_path() / ("bp_hil_ip_refuse_" + std::to_string(getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  const std::string out = (dir / "cli.out").string();
  ChildProcess p("bargepilot",
                 {find_program("bargepilot"), "run", kSrc + "/configs/scenarios/default.yaml", "--in-process",
                  "--lcm-url", "udpm://239.255.76.67:7667?ttl=0", "--run-dir", (dir / "run").string()},
                 out);
  const auto st = p.wait_for(60);
  ASSERT_TRUE(st.has_value());
  EXPECT_NE(*st, 0);
  EXPECT_NE(slurp(out).find("--in-process runs on memq:// only"), std::string::npos) << slurp(out);
  EXPECT_FALSE(fs::exists(dir / "run" / "plant.yaml")) << "refused after writing the run's configs";
}

}  // namespace
}  // namespace bargepilot::tools::hil
