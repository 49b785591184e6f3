#include "bargepilot/runtime/component_loop.hpp"

namespace bargepilot {

void run_component_loop(LcmNode& node, const std::function<int()>& step,
                        const std::function<bool()>& stop_requested) {
  while (!stop_requested()) {
    const int wait_ms = step();
    if (stop_requested()) break;
    node.handle_for(wait_ms);
  }
}

}  // namespace bargepilot
