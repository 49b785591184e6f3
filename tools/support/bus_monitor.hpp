// Watches every channel on an LCM URL: message counts and rates per channel, and the newest
// heartbeat of each process. Used by `bargepilot monitor`, the orchestrator and the HIL tests.
#pragma once

#include <map>
#include <string>

#include "bargepilot/runtime/lcm_node.hpp"

namespace bargepilot::tools {

class BusMonitor {
 public:
  struct ChannelCount {
    std::int64_t messages = 0;
    std::int64_t bytes = 0;
    double first_s = -1;
    double last_s = -1;
    double rate_hz() const {
      return messages > 1 && last_s > first_s ? static_cast<double>(messages - 1) / (last_s - first_s) : 0.0;
    }
  };
  struct ProcessSeen {
    heartbeat_t last;
    std::int64_t heartbeats = 0;
    double first_s = -1;
    double last_s = -1;
  };

  /// Subscribes to every channel of `node` (regex ".*") and to HEARTBEAT through the node.
  explicit BusMonitor(LcmNode& node);

  const std::map<std::string, ChannelCount>& channels() const { return channels_; }
  const std::map<std::string, ProcessSeen>& processes() const { return processes_; }
  bool seen(const std::string& process) const { return processes_.count(process) > 0; }

  /// A table a person reads: one line per process, then one per channel.
  std::string report() const;

 private:
  std::map<std::string, ChannelCount> channels_;
  std::map<std::string, ProcessSeen> processes_;
};

}  // namespace bargepilot::tools
