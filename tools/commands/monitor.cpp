// `bargepilot monitor`: what is on the bus: each process's heartbeat and every channel's rate.
#include <chrono>
#include <iostream>
#include <thread>

#include "bargepilot/runtime/lcm_node.hpp"
#include "bargepilot/runtime/process_main.hpp"
#include "command.hpp"
#include "support/bus_monitor.hpp"

namespace bargepilot::tools {
namespace {

void register_monitor(CLI::App& app, int& /*exit_code*/) {
  auto* cmd = app.add_subcommand("monitor", "watch the LCM bus: heartbeats and channel rates");
  auto url = std::make_shared<std::string>();
  auto duration = std::make_shared<double>(10.0);
  cmd->add_option("--lcm-url", *url, "LCM URL (default: $LCM_DEFAULT_URL or the udpm default)");
  cmd->add_option("--duration-s", *duration, "how long to watch [s]")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  cmd->callback([url, duration] {
    LcmNode node(*url, "monitor");
    BusMonitor mon(node);
    install_stop_handlers();
    const double end = monotonic_s() + *duration;
    while (!stop_requested() && monotonic_s() < end) node.handle_for(50);
    std::cout << "bus " << node.url() << " over " << *duration << " s\n\n" << mon.report();
  });
}

BARGEPILOT_REGISTER_COMMAND(register_monitor);

}  // namespace
}  // namespace bargepilot::tools
