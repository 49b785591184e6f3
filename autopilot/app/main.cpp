// bargepilot-autopilot: the AutopilotComponent (autopilot_component.hpp) as a process: options,
// config, vessel identification, the chart's grounding cost if configured, LCM, real-time priority
// (wall-clock mode), run.
#include <sched.h>
#include <spdlog/spdlog.h>

#include <cerrno>
#include <cstring>
#include <iostream>

#include "autopilot_component.hpp"
#include "bargepilot/core/config.hpp"
#include "bargepilot/identification/plant_vessel_model.hpp"
#include "bargepilot/runtime/lcm_node.hpp"
#include "bargepilot/runtime/process_main.hpp"
#ifdef BARGEPILOT_HAVE_CHARTS
#include "bargepilot/charts/chart_config.hpp"
#endif

namespace bp = bargepilot;

namespace {

constexpr const char* kInterface =
    "bargepilot-autopilot\n"
    "  subscribes  VESSEL_STATE (vessel_state_t, own ship only), TARGETS (target_list_t), ROUTE (route_t),\n"
    "              SIM_CLOCK (sim_clock_t, lockstep only)\n"
    "  publishes   ACTUATOR_CMD (actuator_cmd_t) and AUTOPILOT_STATUS (autopilot_status_t) every cycle\n"
    "              (rate_hz, default 10 Hz), HEARTBEAT (heartbeat_t) at 1 Hz\n";

std::shared_ptr<const bp::WaterModel> load_water(const bp::autopilot_app::AutopilotComponentConfig& cfg) {
#ifdef BARGEPILOT_HAVE_CHARTS
  if (!cfg.charts.empty()) {
    // The charts library's own loader: the same files and origin give the same chart everywhere.
    bp::charts::ChartConfig chart_cfg;
    chart_cfg.files = cfg.charts;
    chart_cfg.origin = cfg.origin;
    auto chart = bp::charts::load_configured_chart(chart_cfg);
    spdlog::info("grounding cost from {} chart file(s)", cfg.charts.size());
    return chart;
  }
#endif
  (void)cfg;
  return std::make_shared<bp::OpenWater>();
}

// A real autopilot runs its loop at real-time priority so that other work on the computer cannot
// delay a cycle; without the privilege it says so and runs normally.
void set_rt_priority(int priority) {
  sched_param sp{};
  sp.sched_priority = priority;
  if (sched_setscheduler(0, SCHED_FIFO, &sp) != 0) {
    spdlog::warn("clock.rt_priority {}: cannot switch to SCHED_FIFO ({}); running with normal priority",
                 priority, std::strerror(errno));
  } else {
    spdlog::info("loop runs at SCHED_FIFO priority {}", priority);
  }
}

int run_autopilot(const bp::ProcessOptions& opts) {
  if (opts.print_interface) {
    std::cout << kInterface;
    return 0;
  }
  auto doc = bp::ConfigDocument::load_file(opts.config);
  const auto cfg = bp::autopilot_app::load_autopilot_component_config(doc.root());
  doc.finish();
  if (opts.print_config) {
    std::cout << bp::format_param_table(doc.records());
    return 0;
  }
  if (cfg.autopilot.vessel_file.empty())
    throw bp::ConfigError(opts.config + ": vessel_file: required to identify the vessel");
  const auto vessel = bp::identification::identify_vessel_file(cfg.autopilot.vessel_file, cfg.water_depth_m);
  spdlog::info("vessel {}: K'={:.3f} T'={:.3f}, speed-rpm table of {} points", cfg.autopilot.vessel_file,
               vessel.nomoto_k_prime, vessel.nomoto_t_prime, vessel.table_rpm.size());
  const auto water = load_water(cfg);

  const bp::SteadyClock mono;
  const bp::WallClock wall;
  const auto lcm = bp::open_lcm(opts.lcm_url);
  bp::autopilot_app::AutopilotComponent ap(*lcm, opts.lcm_url, cfg, vessel, *water, mono, wall);
  bp::apply_fault_options(opts, ap.node(), ap.clock());
  if (cfg.rt_priority > 0 && !cfg.lockstep) set_rt_priority(cfg.rt_priority);
  ap.run(bp::stop_requested);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  return bp::run_process(argc, argv, "autopilot",
                         "bargepilot-autopilot: LOS guidance, SB-MPC, heading control", run_autopilot);
}
