// What `bargepilot run` hears on the bus while a voyage runs. The RunRecord is built from the raw
// datagrams by the analysis library's RunRecordBuilder, the same decoder `bargepilot analyze` runs on
// the log, so a message means the same thing live and afterwards. Besides the record, the run needs
// a few live fields of its own: the newest autopilot mode and when it arrived (wall clock), scenario
// time, and the newest ROUTE message whatever its status (the record keeps only "ok" routes, without
// their request id).
#pragma once

#include <cstdint>
#include <string>

#include "bargepilot/analysis/log_reader.hpp"
#include "bargepilot/route_t.hpp"
#include "bargepilot/runtime/lcm_node.hpp"

namespace bargepilot::tools {

class LiveRecorder {
 public:
  /// Subscribes to every channel of `node` (which must outlive the recorder).
  explicit LiveRecorder(LcmNode& node);

  const analysis::RunRecord& record() const { return builder_.record(); }
  analysis::RunRecord take_record() { return builder_.take_record(); }

  analysis::AutopilotMode last_mode = analysis::AutopilotMode::kUnknown;
  double last_status_wall_s = -1;
  /// Scenario time 0 on the message clock: 0 in lockstep, the run's start (wall) in real time.
  double time_zero_s = 0.0;
  double sim_time_s = 0.0;
  /// A new own-ship state was recorded since the flag was last cleared.
  bool own_updated = false;
  bool have_route = false;
  route_t last_route;

 private:
  void on_event(const std::string& channel, const void* data, std::uint32_t size);

  analysis::RunRecordBuilder builder_;
};

}  // namespace bargepilot::tools
