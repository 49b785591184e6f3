// bargepilot-planner: the PlannerComponent (planner_component.hpp) as a process: options, config,
// LCM, run.
#include <iostream>

#include "bargepilot/core/config.hpp"
#include "bargepilot/runtime/lcm_node.hpp"
#include "bargepilot/runtime/process_main.hpp"
#include "planner_component.hpp"

namespace bp = bargepilot;

namespace {

constexpr const char* kInterface =
    "bargepilot-planner\n"
    "  subscribes  ROUTE_REQUEST (route_request_t)\n"
    "  publishes   ROUTE (route_t, one answer per request, same request_id), HEARTBEAT (heartbeat_t, 1 Hz)\n";

int run_planner(const bp::ProcessOptions& opts) {
  if (opts.print_interface) {
    std::cout << kInterface;
    return 0;
  }
  auto doc = bp::ConfigDocument::load_file(opts.config);
  const bp::planner::PlannerConfig cfg = bp::planner::load_planner_config(doc.root());
  doc.finish();
  if (opts.print_config) {
    std::cout << bp::format_param_table(doc.records());
    return 0;
  }
  const bp::SteadyClock mono;
  const bp::WallClock wall;
  const auto lcm = bp::open_lcm(opts.lcm_url);
  bp::planner_app::PlannerComponent planner(*lcm, opts.lcm_url, cfg, mono, wall);
  bp::apply_fault_options(opts, planner.node(), planner.clock());
  planner.run(bp::stop_requested);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  return bp::run_process(argc, argv, "planner", "bargepilot-planner: charts and routes", run_planner);
}
