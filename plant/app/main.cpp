// bargepilot-plant: the simulated vessel and its world over LCM.
//
// Subscribes ACTUATOR_CMD; publishes VESSEL_STATE (own ship, and the true states of the targets
// under their ids, for scoring), TARGETS (AIS-like, with the configured noise) and, in lockstep,
// SIM_CLOCK. Lockstep (core/clock.hpp): at every controller tick k*P the plant publishes the state
// and SIM_CLOCK, then waits for the ACTUATOR_CMD stamped with that tick before integrating on; if it
// does not come within command_timeout_s of wall time the last command is held and the miss counted.
// Wall-clock mode integrates in real time and applies whatever command arrived last. A missing
// command is never a zero command: the last one is held (a real rudder stays where it is).
#include <spdlog/spdlog.h>

#include <cmath>
#include <filesystem>
#include <iostream>
#include <thread>

#include "bargepilot/autopilot/plant_vessel_model.hpp"
#include "bargepilot/core/channels.hpp"
#include "bargepilot/core/config.hpp"
#include "bargepilot/core/heartbeat.hpp"
#include "bargepilot/core/lcm_node.hpp"
#include "bargepilot/core/process_main.hpp"
#include "bargepilot/planner/demo_chart.hpp"
#include "bargepilot/planner/route_planner.hpp"
#include "bargepilot/plant/plant_config.hpp"
#include "target_autopilot.hpp"
#include "translate.hpp"

namespace bp = bargepilot;
using bargepilot::actuator_cmd_t;
using bargepilot::sim_clock_t;
using namespace bargepilot::plant_app;

namespace {

constexpr const char* kInterface =
    "bargepilot-plant\n"
    "  subscribes  ACTUATOR_CMD (actuator_cmd_t)\n"
    "  publishes   VESSEL_STATE (vessel_state_t; own ship and targets' true states, state_rate_hz, default "
    "20 Hz)\n"
    "              TARGETS (target_list_t, targets_rate_hz, default 1 Hz), SIM_CLOCK (sim_clock_t, "
    "lockstep,\n"
    "              every controller tick), HEARTBEAT (heartbeat_t, 1 Hz)\n";

struct TargetAutopilotSpec {
  std::string id;
  std::string config_file;
  bp::autopilot::Route route;
};

struct ShellConfig {
  bool lockstep = false;
  double tick_period_s = 0.1;
  std::optional<bp::GeoPoint> origin;
  std::vector<std::string> charts;
  std::vector<TargetAutopilotSpec> target_autopilots;
};

std::string relative_to(const std::string& file, const std::string& p) {
  if (p == "demo" || std::filesystem::path(p).is_absolute()) return p;
  return (std::filesystem::path(file).parent_path() / p).lexically_normal().string();
}

ShellConfig load_shell_config(const bp::ConfigNode& root, const bp::plant::PlantConfig& pc) {
  ShellConfig s;
  if (auto c = root.optional_child("clock")) {
    s.lockstep = c->string_or("mode", "wallclock", {"wallclock", "lockstep"}) == "lockstep";
    s.tick_period_s =
        c->number_or("tick_period_s", 0.1, bp::positive("s", "controller tick the plant waits for", 10));
    const double steps = s.tick_period_s / pc.dt_s;
    if (std::abs(steps - std::round(steps)) > 1e-9) {
      c->fail_key("tick_period_s", fmt::format("value {:g} s is not a whole number of dt_s = {:g} s steps",
                                               s.tick_period_s, pc.dt_s));
    }
  }
  if (auto o = root.optional_child("origin")) {
    s.origin = bp::GeoPoint{o->number("lat_deg", bp::in_range("deg", -90, 90)),
                            o->number("lon_deg", bp::in_range("deg", -180, 180))};
  }
  if (root.has("charts")) {
    for (const auto& c : root.yaml()["charts"])
      s.charts.push_back(relative_to(root.file(), c.as<std::string>()));
  }
  root.accept_subtree("charts");
  // targets[i].autopilot: {config: FILE, route: [{north_m, east_m, speed_m_s}]} for MMG targets.
  std::size_t i = 0;
  for (const auto& t : root.sequence_or_empty("targets")) {
    const auto a = t.optional_child("autopilot");
    const std::string id = pc.targets.at(i++).id;
    if (!a) continue;
    if (pc.targets.at(i - 1).kind != bp::plant::TargetConfig::Kind::kMmg)
      t.fail_key("autopilot", "only an mmg target can have an autopilot");
    TargetAutopilotSpec spec;
    spec.id = id;
    spec.config_file = relative_to(
        root.file(), a->string_or("config", "autopilot.yaml", {}, "autopilot config of this target"));
    for (const auto& w : a->sequence("route")) {
      spec.route.waypoints.push_back({w.number("north_m", bp::in_range("m", -1e7, 1e7)),
                                      w.number("east_m", bp::in_range("m", -1e7, 1e7)),
                                      w.number("speed_m_s", bp::positive("m/s", "", 15))});
    }
    if (spec.route.waypoints.size() < 2) a->fail_key("route", "needs at least two waypoints");
    s.target_autopilots.push_back(std::move(spec));
  }
  return s;
}

}  // namespace

int main(int argc, char** argv) {
  return bp::run_process(
      argc, argv, "plant", "bargepilot-plant: MMG vessel simulation",
      [](const bp::ProcessOptions& opts) -> int {
        if (opts.print_interface) {
          std::cout << kInterface;
          return 0;
        }
        auto doc = bp::ConfigDocument::load_file(opts.config);
        const bp::ConfigNode root = doc.root();
        const bp::plant::PlantConfig pc = bp::plant::load_plant_config(root);
        const ShellConfig shell = load_shell_config(root, pc);
        doc.finish();
        if (opts.print_config) {
          std::cout << bp::format_param_table(doc.records());
          return 0;
        }

        // The water: a chart if configured (the same files and origin as the planner and autopilot).
        std::shared_ptr<const bp::planner::Chart> chart;
        if (!shell.charts.empty()) {
          bp::planner::PlannerConfig chart_cfg;  // the planner library's own loader ("demo" included)
          chart_cfg.charts = shell.charts;
          chart_cfg.origin = shell.origin;
          chart = bp::planner::load_configured_chart(chart_cfg);
        }
        const bp::GeoFrame frame =
            chart ? chart->frame() : bp::GeoFrame(shell.origin.value_or(bp::planner::demo::kOrigin));

        bp::plant::Simulation sim(pc);
        if (chart) sim.set_water(chart.get());

        std::vector<std::unique_ptr<TargetAutopilot>> steering;
        for (const auto& spec : shell.target_autopilots) {
          auto tdoc = bp::ConfigDocument::load_file(spec.config_file);
          // Not finished here: the same file is validated whole by bargepilot-autopilot; the plant reads only
          // the autopilot part of it.
          const auto acfg = bp::autopilot::load_autopilot_config(tdoc.root());
          const auto it = std::find_if(pc.targets.begin(), pc.targets.end(),
                                       [&](const auto& t) { return t.id == spec.id; });
          const double depth =
              std::isfinite(pc.water.depth_m) ? pc.water.depth_m : std::numeric_limits<double>::infinity();
          auto info = bp::autopilot::identify_vessel_file(
              acfg.vessel_file.empty() ? it->vessel->source_file : acfg.vessel_file, depth);
          steering.push_back(
              std::make_unique<TargetAutopilot>(spec.id, acfg, info, chart.get(), spec.route, sim));
          sim.set_target_steering(spec.id, steering.back().get());
        }

        bp::WallClock wall;
        bp::LockstepClock simclock;
        const bp::Clock& clock = shell.lockstep ? static_cast<const bp::Clock&>(simclock) : wall;
        bp::LcmNode node(opts.lcm_url, "plant");
        bp::apply_fault_options(opts, node, clock);
        bp::HeartbeatPublisher heartbeat(node, clock, "plant");
        heartbeat.update("starting", "", true);

        actuator_cmd_t last_cmd;
        bool have_cmd = false;
        double last_cmd_wall_s = -1;
        node.subscribe<actuator_cmd_t>(bp::channels::kActuatorCmd, [&](const actuator_cmd_t& c) {
          last_cmd = c;
          have_cmd = true;
          last_cmd_wall_s = bp::monotonic_s();
          if (!shell.lockstep) sim.set_command(c.rudder_rad, c.propeller_rpm);
        });

        const bp::Micros dt_us = bp::s_to_micros(pc.dt_s);
        const bp::Micros tick_us = bp::s_to_micros(shell.tick_period_s);
        std::int64_t state_seq = 0, targets_seq = 0, clock_seq = 0, missed_ticks = 0;
        bool grounded_reported = false;
        std::int64_t truth_count = 0;
        const std::int64_t truth_every = std::max<std::int64_t>(1, std::llround(pc.state_rate_hz / 5.0));
        auto now_us = [&] { return shell.lockstep ? sim.step_count() * dt_us : wall.now_us(); };
        auto publish_state = [&] {
          const bp::Micros t = now_us();
          // What the own ship's sensors report (equal to the truth while own_noise is off).
          const auto own = sim.own_measured();
          node.publish(bp::channels::kVesselState, to_message(own, pc.own_id, frame, t, state_seq++));
          if (own.grounded && !grounded_reported) {
            spdlog::warn("own ship grounded at north {:.1f} m, east {:.1f} m, depth {:.2f} m", own.north_m,
                         own.east_m, own.water_depth_m);
            grounded_reported = true;
          }
          // Targets' true states (for scoring and collision checks) at about 5 Hz: at inland closing
          // speeds (< 8 m/s) that is < 2 m between samples, and it keeps the bus light.
          if (truth_count++ % truth_every != 0) return;
          const auto truth = sim.target_truth();
          for (std::size_t i = 0; i < truth.size() && i < pc.targets.size(); ++i) {
            node.publish(bp::channels::kVesselState,
                         to_message(truth[i], pc.targets[i].id, frame, t, state_seq++));
          }
        };
        auto detail = [&]() -> std::string {
          std::string d;
          if (!have_cmd)
            d = "no ACTUATOR_CMD yet: initial command held";
          else if (bp::monotonic_s() - last_cmd_wall_s > pc.command_timeout_s)
            d = fmt::format("no ACTUATOR_CMD for {:.1f} s: last command held",
                            bp::monotonic_s() - last_cmd_wall_s);
          if (missed_ticks > 0)
            d += fmt::format("{}{} lockstep ticks without a command", d.empty() ? "" : "; ", missed_ticks);
          const auto& c = sim.counters();
          if (c.rudder_clamped + c.rpm_clamped > 0)
            d += fmt::format("{}clamped commands: rudder {}, rpm {}", d.empty() ? "" : "; ", c.rudder_clamped,
                             c.rpm_clamped);
          if (sim.own_state().grounded) d += std::string(d.empty() ? "" : "; ") + "GROUNDED";
          return d;
        };

        const double wall_start_s = bp::monotonic_s();
        bp::Micros next_tick_us = 0;
        while (!bp::stop_requested()) {
          simclock.set(sim.step_count() * dt_us);
          bool state_sent = false;
          if (sim.state_due()) {
            publish_state();
            state_sent = true;
          }
          if (sim.targets_due() && !pc.targets.empty()) {
            node.publish(bp::channels::kTargets, to_message(sim.targets(), frame, now_us(), targets_seq++));
          }
          if (shell.lockstep && sim.step_count() * dt_us >= next_tick_us) {
            if (!state_sent) publish_state();
            sim_clock_t sc;
            sc.utime = next_tick_us;
            sc.tick_period_us = tick_us;
            sc.waiting = true;
            const double wait_start_s = bp::monotonic_s();
            double last_clock_pub_s = -1;
            while (!bp::stop_requested() && !(have_cmd && last_cmd.utime >= next_tick_us)) {
              const double w = bp::monotonic_s();
              if (w - last_clock_pub_s > 0.2) {
                // Re-announce (state first, then the clock): a late subscriber or a lost datagram must
                // delay the run, never stall it or change it.
                if (last_clock_pub_s > 0) publish_state();
                sc.seq = clock_seq++;
                node.publish(bp::channels::kSimClock, sc);
                last_clock_pub_s = w;
              }
              if (w - wait_start_s > pc.command_timeout_s) {
                ++missed_ticks;
                break;
              }
              node.handle_for(5);
              heartbeat.update("running", detail());
            }
            if (have_cmd) sim.set_command(last_cmd.rudder_rad, last_cmd.propeller_rpm);
            next_tick_us += tick_us;
          } else if (!shell.lockstep) {
            // Real time: integrate when the wall clock reaches the next step, handling input meanwhile.
            const double due_s = wall_start_s + static_cast<double>(sim.step_count() + 1) * pc.dt_s;
            double w = bp::monotonic_s();
            while (w < due_s && !bp::stop_requested()) {
              node.handle_for(std::max(0, static_cast<int>((due_s - w) * 1000.0)));
              w = bp::monotonic_s();
            }
          } else {
            node.drain();
          }
          sim.step();
          heartbeat.update("running", detail());
        }
        heartbeat.update("stopping", detail(), true);
        spdlog::info("stopped at t = {:.1f} s simulated after {:.1f} s wall", sim.time_s(),
                     bp::monotonic_s() - wall_start_s);
        return 0;
      });
}
