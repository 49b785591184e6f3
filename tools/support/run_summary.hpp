// The summary of a `bargepilot run` voyage: the performance indices scored on the recorded log
// (so that `bargepilot analyze` on the same log with the same options gives the same figures; the
// live record is the fallback if the log cannot be read), the outcome, times and what each process
// reported. Written as <run_dir>/summary.json and printed by format_summary (orchestrator.hpp).
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "bus_monitor.hpp"
#include "live_recorder.hpp"
#include "run_configs.hpp"
#include "scenario.hpp"

namespace bargepilot::tools {

/// What the voyage's run loop found out, for the summary.
struct VoyageResult {
  std::string outcome;  ///< empty = undecided (reported as "error")
  std::string error;
  double decided_sim_time_s = 0;  ///< scenario time when the outcome was decided
  double voyage_wall_s = 0;       ///< wall time from the plant's first state to the decision
  double wall_start_s = 0;        ///< monotonic_s() when the run began
  std::vector<std::string> events;
  nlohmann::json exits = nlohmann::json::object();
  std::int64_t logged_events = 0;
};

/// Scores the log and fills `summary` (which may hold fields set while running) with everything
/// the run reports; `live` gives the record if the log cannot be read.
void summarise_voyage(const Scenario& sc, const RunConfigs& cfg, const std::string& log_file,
                      const std::string& run_dir, const VoyageResult& result, LiveRecorder& live,
                      const BusMonitor& monitor, nlohmann::json& summary);

}  // namespace bargepilot::tools
