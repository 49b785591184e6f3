// `bargepilot run`: one scenario, end to end, with the real processes.
//
// Starts the planner, the autopilot(s) and the plant as separate processes on an isolated LCM URL
// (or --lcm-url; or, --in-process, as components in this process on memq://, in_process_stack.hpp),
// records every channel with lcm-logger, obtains the route (planned on ROUTE_REQUEST, or the
// scenario's explicit waypoints published on ROUTE), runs in lockstep (or real time), injects the
// scenario's faults, and ends on arrival, collision, grounding, max_time_s or a process failure.
// Every process it started is stopped (also on Ctrl-C). The live record is scored with the one
// implementation of the performance indices (analysis/performance_indices.hpp).
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace bargepilot::tools {

struct RunOptions {
  std::string scenario_file;
  std::vector<std::string> overrides;  ///< --set KEY=VALUE
  bool realtime = false;               ///< --realtime (overrides sim.mode)
  std::string log_file;                ///< --log; default <run dir>/run.lcmlog
  std::string run_dir;                 ///< default runs/<scenario>-<timestamp> under the cwd
  bool quiet = false;                  ///< no progress lines on stderr
  /// --in-process: the components in this process on memq:// (one LCM, one thread), not processes.
  bool in_process = false;
  /// --lcm-url: the run's LCM URL (default: an isolated udpm URL; memq:// in-process). In-process
  /// only memq:// is accepted: memq delivers within this process, so nothing else could listen.
  std::string lcm_url;
  bool spy = false;  ///< --spy: start lcm-spy (scripts/spy.sh) on the run's URL before the run
};

/// Runs the scenario and returns the summary JSON of issue 6 (scenario, outcome, error, sim_time_s,
/// wall_time_s, kpi, targets, ..., log). Configuration errors throw ConfigError before anything starts;
/// failures while running are reported as outcome "error" with the reason.
nlohmann::json run_scenario(const RunOptions& options);

/// The summary as a table a person reads.
std::string format_summary(const nlohmann::json& summary);

}  // namespace bargepilot::tools
