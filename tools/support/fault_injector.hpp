// The scenario faults that `bargepilot run` performs itself, at their scenario time: `kill` (a
// component ends at once, as SIGKILL would) and `garbage` (random bytes published on a channel).
// Input loss (`drop`, `drop_ratio`) is applied by every receiver instead (--fault-drop, or the same
// entries given to the in-process components' nodes).
#pragma once

#include <cstdint>
#include <random>
#include <string>
#include <vector>

#include "bargepilot/runtime/lcm_node.hpp"
#include "run_stack.hpp"
#include "scenario.hpp"

namespace bargepilot::tools {

class FaultInjector {
 public:
  FaultInjector(std::vector<ScenarioFault> faults, unsigned seed);

  /// Performs every kill/garbage fault whose time `t_s` (scenario seconds) has come and that has not
  /// run yet. Returns one line per fault performed, for the summary's events.
  std::vector<std::string> apply_due(double t_s, LcmNode& node, RunStack& stack);

  /// Wall time (monotonic_s) the plant was killed by a fault; < 0 if it was not.
  double plant_killed_wall_s() const { return plant_killed_wall_s_; }

 private:
  std::vector<ScenarioFault> faults_;
  std::vector<bool> done_;
  std::mt19937 garbage_rng_;
  double plant_killed_wall_s_ = -1;
};

/// The input-loss faults as --fault-drop entries (CHANNEL,AT_S,FOR_S,RATIO; apply_fault_options).
std::vector<std::string> receiver_fault_drops(const std::vector<ScenarioFault>& faults);
/// The --fault-seed / --fault-drop arguments that make every receiver apply the input-loss faults.
std::vector<std::string> receiver_fault_args(const std::vector<ScenarioFault>& faults, std::int64_t seed);

}  // namespace bargepilot::tools
