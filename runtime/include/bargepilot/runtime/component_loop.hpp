// The loop a process runs around one component: handle input for as long as the component allows,
// then let it do what is due, until the shell's stop flag is set. A host that drives several
// components on one LCM writes its own loop (handle everything queued, then step each component).
#pragma once

#include <functional>

#include "bargepilot/runtime/lcm_node.hpp"

namespace bargepilot {

/// step() does the component's due work without blocking and returns how long the loop may wait
/// for input [ms]; stop_requested() is checked before each wait and before each step, so nothing
/// runs once a stop was requested.
void run_component_loop(LcmNode& node, const std::function<int()>& step,
                        const std::function<bool()>& stop_requested);

}  // namespace bargepilot
