// bargepilot-autopilot: fixed-rate guidance, collision avoidance and heading control over LCM.
//
// Wall-clock mode: cycles on absolute deadlines of the monotonic clock (no drift); a wake-up later
// than one period is a deadline miss and the missed ticks are skipped, never queued.
// Lockstep mode: a cycle runs for every controller tick that SIM_CLOCK time has reached, stamped with
// that tick, so the plant (which waits for it) and the run are deterministic. If SIM_CLOCK stops for
// clock.lockstep_timeout_s of wall time (the plant died or hangs), cycles continue on wall time and the
// library's staleness check puts the autopilot into fallback.
#include <sched.h>
#include <spdlog/spdlog.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <iostream>
#include <limits>
#include <thread>

#include "bargepilot/autopilot/autopilot.hpp"
#include "bargepilot/autopilot/plant_vessel_model.hpp"
#include "bargepilot/core/channels.hpp"
#include "bargepilot/core/config.hpp"
#include "bargepilot/core/heartbeat.hpp"
#include "bargepilot/core/lcm_node.hpp"
#include "bargepilot/core/process_main.hpp"
#include "translate.hpp"
#ifdef BARGEPILOT_HAVE_CHARTS
#include "bargepilot/planner/route_planner.hpp"
#endif

namespace bp = bargepilot;
using namespace bargepilot::autopilot_app;
using bargepilot::route_t;
using bargepilot::sim_clock_t;
using bargepilot::target_list_t;
using bargepilot::vessel_state_t;

namespace {

// In lockstep the cycle's result must not depend on how fast this machine is, so the time budget
// (which decides whether SB-MPC runs and how long the MPC may iterate) is generous; deadline misses
// are a wall-clock notion and are measured in real-time runs.
constexpr double kLockstepBudget_s = 10.0;

constexpr const char* kInterface =
    "bargepilot-autopilot\n"
    "  subscribes  VESSEL_STATE (vessel_state_t, own ship only), TARGETS (target_list_t), ROUTE (route_t),\n"
    "              SIM_CLOCK (sim_clock_t, lockstep only)\n"
    "  publishes   ACTUATOR_CMD (actuator_cmd_t) and AUTOPILOT_STATUS (autopilot_status_t) every cycle\n"
    "              (rate_hz, default 10 Hz), HEARTBEAT (heartbeat_t) at 1 Hz\n";

struct ShellConfig {
  std::string clock_mode;  // wallclock | lockstep
  double lockstep_timeout_s = 0.5;
  int rt_priority = 0;
  std::string own_id = "own";
  std::vector<std::string> charts;
  std::optional<bp::GeoPoint> origin;
  double water_depth_m = std::numeric_limits<double>::infinity();
};

ShellConfig load_shell_config(const bp::ConfigNode& root) {
  ShellConfig s;
  const auto clock = root.optional_child("clock");
  s.clock_mode = clock ? clock->string_or("mode", "wallclock", {"wallclock", "lockstep"}) : "wallclock";
  if (clock) {
    s.lockstep_timeout_s = clock->number_or(
        "lockstep_timeout_s", 0.5, bp::positive("s", "SIM_CLOCK silence before cycling on wall time", 60));
    s.rt_priority = static_cast<int>(clock->integer_or(
        "rt_priority", 0,
        bp::in_range("-", 0, 99, "SCHED_FIFO priority of the loop (0 = normal scheduling)")));
  }
  s.own_id = root.string_or("own_vessel_id", "own", {}, "vessel_id of the own ship in VESSEL_STATE");
  if (auto o = root.optional_child("origin")) {
    s.origin = bp::GeoPoint{o->number("lat_deg", bp::in_range("deg", -90, 90)),
                            o->number("lon_deg", bp::in_range("deg", -180, 180))};
  }
  const std::filesystem::path dir = std::filesystem::path(root.file()).parent_path();
  for (const auto& c : root.yaml()["charts"] ? root.yaml()["charts"] : YAML::Node()) {
    const std::string p = c.as<std::string>();
    s.charts.push_back(
        p == "demo" || std::filesystem::path(p).is_absolute() ? p : (dir / p).lexically_normal().string());
  }
  root.accept_subtree("charts");
  s.water_depth_m =
      root.number_or("water_depth_m", std::numeric_limits<double>::max(),
                     bp::positive("m", "depth used for identification and open water (default deep)"));
  return s;
}

}  // namespace

int main(int argc, char** argv) {
  return bp::run_process(
      argc, argv, "autopilot", "bargepilot-autopilot: LOS guidance, SB-MPC, heading control",
      [](const bp::ProcessOptions& opts) -> int {
        if (opts.print_interface) {
          std::cout << kInterface;
          return 0;
        }
        auto doc = bp::ConfigDocument::load_file(opts.config);
        const bp::ConfigNode root = doc.root();
        const bp::autopilot::AutopilotConfig cfg = bp::autopilot::load_autopilot_config(root);
        const ShellConfig shell = load_shell_config(root);
        doc.finish();
        if (opts.print_config) {
          std::cout << bp::format_param_table(doc.records());
          return 0;
        }
        if (cfg.vessel_file.empty())
          throw bp::ConfigError(opts.config + ": vessel_file: required to identify the vessel");
        const double ident_depth =
            shell.water_depth_m > 1e6 ? std::numeric_limits<double>::infinity() : shell.water_depth_m;
        const bp::autopilot::VesselModelInfo vessel =
            bp::autopilot::identify_vessel_file(cfg.vessel_file, ident_depth);
        spdlog::info("vessel {}: K'={:.3f} T'={:.3f}, speed-rpm table of {} points", cfg.vessel_file,
                     vessel.nomoto_k_prime, vessel.nomoto_t_prime, vessel.table_rpm.size());

        std::shared_ptr<const bp::WaterModel> water;
#ifdef BARGEPILOT_HAVE_CHARTS
        if (!shell.charts.empty()) {
          // The planner library's own loader: the same files and origin give the same chart everywhere.
          bp::planner::PlannerConfig chart_cfg;
          chart_cfg.charts = shell.charts;
          chart_cfg.origin = shell.origin;
          water = bp::planner::load_configured_chart(chart_cfg);
          spdlog::info("grounding cost from {} chart file(s)", shell.charts.size());
        }
#endif
        bp::autopilot::Autopilot ap(cfg, vessel, water.get());

        bp::WallClock wall;
        bp::LockstepClock sim;
        const bool lockstep = shell.clock_mode == "lockstep";
        const bp::Clock& clock = lockstep ? static_cast<const bp::Clock&>(sim) : wall;
        bp::LcmNode node(opts.lcm_url, "autopilot");
        bp::apply_fault_options(opts, node, clock);
        bp::HeartbeatPublisher heartbeat(node, clock, "autopilot");
        heartbeat.update("starting", "", true);

        route_t last_route;
        bool have_route = false;
        bp::Micros last_own_utime = -1;
        node.subscribe<vessel_state_t>(bp::channels::kVesselState, [&](const vessel_state_t& m) {
          if (m.vessel_id != shell.own_id) return;
          last_own_utime = std::max(last_own_utime, m.utime);
          ap.on_own_state(to_own_state(m), lockstep ? std::max(sim.now_us(), m.utime) : clock.now_us());
        });
        node.subscribe<target_list_t>(bp::channels::kTargets, [&](const target_list_t& m) {
          ap.on_targets(to_targets(m), clock.now_us());
        });
        node.subscribe<route_t>(bp::channels::kRoute, [&](const route_t& m) {
          // A repeat of the route in force (same sender stamp and content) must not restart tracking.
          if (have_route && m.utime == last_route.utime && m.request_id == last_route.request_id &&
              m.num_waypoints == last_route.num_waypoints) {
            return;
          }
          if (ap.on_route(to_route(m))) {
            last_route = m;
            have_route = true;
            spdlog::info("route {} ({}): {} waypoints, {:.0f} m", m.request_id, m.status, m.num_waypoints,
                         m.length_m);
          }
        });

        const bp::Micros period_us = bp::s_to_micros(ap.period_s());
        std::string state = "running";
        std::string detail;
        // The newest cycle's output is kept: in lockstep a lost command is re-sent from it.
        bp::autopilot::CycleOutput last_out;
        bool have_out = false;
        auto run_cycle = [&](bp::Micros now, double budget_s) {
          last_out = ap.cycle(now, budget_s);
          have_out = true;
          node.publish(bp::channels::kActuatorCmd, to_actuator_cmd(last_out));
          node.publish(bp::channels::kAutopilotStatus, to_status(last_out));
          state = last_out.mode == "fallback" ? "fallback" : "running";
          detail = last_out.detail;
        };

        // Lockstep: ticks k * period that SIM_CLOCK has reached. The cycle of a tick waits for the own
        // state stamped with that tick (the plant publishes it just before SIM_CLOCK), so a late or lost
        // datagram delays the run instead of changing it; after lockstep_timeout_s it runs anyway.
        bp::Micros next_tick = -1;
        // A state discarded by an injected fault (scenario `drop`/`drop_ratio`) is a loss the run must
        // live with; the tick's state is published just before its SIM_CLOCK, so a drop counted since
        // the previous SIM_CLOCK means "it came and was discarded": cycle on the last good state.
        std::int64_t drops_at_prev_clock = 0;
        bool injected_loss = false;
        double last_clock_wall_s = -1;
        double tick_due_since_s = -1;
        if (lockstep) {
          node.subscribe<sim_clock_t>(bp::channels::kSimClock, [&](const sim_clock_t& c) {
            sim.set(c.utime);
            last_clock_wall_s = bp::monotonic_s();
            const std::int64_t drops = node.stats(bp::channels::kVesselState).dropped;
            if (drops > drops_at_prev_clock) injected_loss = true;
            drops_at_prev_clock = drops;
            if (next_tick < 0) next_tick = ((c.utime + period_us - 1) / period_us) * period_us;
            if (c.utime >= next_tick) {
              if (tick_due_since_s < 0) tick_due_since_s = last_clock_wall_s;
            } else if (have_out && c.waiting && last_out.utime == c.utime) {
              // The plant asks again for a tick we served: our command was lost. Send it again.
              node.publish(bp::channels::kActuatorCmd, to_actuator_cmd(last_out));
            }
          });
        }
        auto serve_due_ticks = [&] {
          while (tick_due_since_s >= 0 && next_tick <= sim.now_us()) {
            const bool fresh = last_own_utime >= next_tick || injected_loss;
            spdlog::debug("tick {} due (sim {}), own state {}, fresh {}", next_tick, sim.now_us(),
                          last_own_utime, fresh);
            if (!fresh && bp::monotonic_s() - tick_due_since_s < shell.lockstep_timeout_s) return;
            run_cycle(next_tick, kLockstepBudget_s);
            next_tick += period_us;
            tick_due_since_s = next_tick <= sim.now_us() ? bp::monotonic_s() : -1;
            injected_loss = false;
          }
        };

        if (shell.rt_priority > 0 && !lockstep) {
          // A real autopilot runs its loop at real-time priority so that other work on the computer
          // cannot delay a cycle; without the privilege it says so and runs normally.
          sched_param sp{};
          sp.sched_priority = shell.rt_priority;
          if (sched_setscheduler(0, SCHED_FIFO, &sp) != 0) {
            spdlog::warn(
                "clock.rt_priority {}: cannot switch to SCHED_FIFO ({}); running with normal priority",
                shell.rt_priority, std::strerror(errno));
          } else {
            spdlog::info("loop runs at SCHED_FIFO priority {}", shell.rt_priority);
          }
        }
        heartbeat.update("running", "subscribed; waiting for state and route", true);  // ready: say so now
        const double start_s = bp::monotonic_s();
        std::vector<double> lateness_s;
        double next_deadline_s = start_s + ap.period_s();
        double wall_fallback_next_s = -1;
        while (!bp::stop_requested()) {
          heartbeat.update(state, detail);
          if (lockstep) {
            node.handle_for(tick_due_since_s >= 0 ? 1 : 20);
            serve_due_ticks();
            const double now_s = bp::monotonic_s();
            const bool clock_silent =
                last_clock_wall_s > 0 && now_s - last_clock_wall_s > shell.lockstep_timeout_s;
            if (clock_silent) {
              // The plant is gone: keep cycling on wall time from the last simulation time.
              if (wall_fallback_next_s < 0) wall_fallback_next_s = now_s;
              if (now_s >= wall_fallback_next_s) {
                const bp::Micros t = sim.now_us() + bp::s_to_micros(now_s - last_clock_wall_s);
                run_cycle(t, ap.period_s());
                wall_fallback_next_s += ap.period_s();
                if (detail.empty()) detail = "SIM_CLOCK silent: simulation stopped";
              }
            } else {
              wall_fallback_next_s = -1;
            }
            continue;
          }
          // Wall clock: wait for the next absolute deadline, handling messages meanwhile.
          // Sleep in LCM's handler until ~2 ms before the deadline (its millisecond timeout and the
          // scheduler oversleep by up to ~1 ms), then poll without blocking: start jitter stays well
          // under a millisecond for ~2 % of one core.
          double now_s = bp::monotonic_s();
          while (now_s < next_deadline_s && !bp::stop_requested()) {
            const double remaining_s = next_deadline_s - now_s;
            if (remaining_s > 0.002) {
              node.handle_for(std::min(50, static_cast<int>((remaining_s - 0.002) * 1000.0) + 1));
            } else {
              node.handle_for(0);
            }
            now_s = bp::monotonic_s();
          }
          if (bp::stop_requested()) break;
          const double late_s = now_s - next_deadline_s;
          if (lateness_s.size() < 10'000'000) lateness_s.push_back(late_s);
          if (late_s > ap.period_s()) {
            ap.count_deadline_miss();
            next_deadline_s += std::floor(late_s / ap.period_s()) * ap.period_s();  // skip, never queue
          }
          run_cycle(wall.now_us(), std::max(0.0, ap.period_s() - late_s));
          next_deadline_s += ap.period_s();
        }
        heartbeat.update("stopping", "", true);
        if (!lateness_s.empty()) {
          // Loop jitter: how late each cycle started after its absolute deadline (wall-clock mode).
          std::sort(lateness_s.begin(), lateness_s.end());
          auto pct = [&](double q) {
            return 1e3 * lateness_s[static_cast<std::size_t>(q * (lateness_s.size() - 1))];
          };
          spdlog::info("loop jitter over {} cycles at {:g} Hz: p50 {:.3f} ms, p99 {:.3f} ms, max {:.3f} ms",
                       lateness_s.size(), 1.0 / ap.period_s(), pct(0.5), pct(0.99), 1e3 * lateness_s.back());
        }
        spdlog::info("stopped after {:.1f} s", bp::monotonic_s() - start_s);
        return 0;
      });
}
