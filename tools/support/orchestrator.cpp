#include "orchestrator.hpp"

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include <algorithm>
#include <chrono>
#include <csignal>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <memory>
#include <random>
#include <thread>

#include "bargepilot/analysis/log_reader.hpp"
#include "bargepilot/analysis/performance_indices.hpp"
#include "bargepilot/analysis/summary_json.hpp"
#include "bargepilot/autopilot/hull_geometry.hpp"
#include "bargepilot/core/angles.hpp"
#include "bargepilot/core/channels.hpp"
#include "bargepilot/core/lcm_node.hpp"
#include "bargepilot/core/process_main.hpp"
#include "bus_monitor.hpp"
#include "log_recorder.hpp"
#include "process.hpp"
#include "run_configs.hpp"
#include "scenario.hpp"

namespace bargepilot::tools {

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

std::string timestamp() {
  const auto now = std::chrono::system_clock::now();
  const std::time_t t = std::chrono::system_clock::to_time_t(now);
  std::tm tm{};
  localtime_r(&t, &tm);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y%m%d-%H%M%S", &tm);
  return buf;
}

std::string tail_of(const std::string& file, std::size_t max_lines = 8) {
  std::ifstream in(file);
  std::vector<std::string> lines;
  for (std::string l; std::getline(in, l);) {
    lines.push_back(l);
    if (lines.size() > max_lines) lines.erase(lines.begin());
  }
  std::string out;
  for (const auto& l : lines) out += "    " + l + "\n";
  return out;
}

// What the orchestrator hears on the bus. The RunRecord is built from the raw datagrams by the
// analysis library's RunRecordBuilder, the same decoder `bargepilot analyze` runs on the log, so a
// message means the same thing live and afterwards. Besides the record, the run needs a few live
// fields of its own: the newest autopilot mode and when it arrived (wall clock), scenario time, and
// the newest ROUTE message whatever its status (the record keeps only "ok" routes, without their
// request id).
class LiveRecorder {
 public:
  explicit LiveRecorder(LcmNode& node) : builder_("own") {
    lcm::Subscription* sub = node.raw().subscribeFunction(
        ".*",
        +[](const lcm::ReceiveBuffer* rbuf, const std::string& channel, LiveRecorder* self) {
          self->on_event(channel, rbuf->data, rbuf->data_size);
        },
        this);
    // Same queue as the node's own subscriptions: a lockstep burst must not drop states.
    if (sub != nullptr) sub->setQueueCapacity(LcmNode::kQueueCapacity);
    node.subscribe<route_t>(channels::kRoute, [this](const route_t& m) {
      last_route = m;
      have_route = true;
    });
  }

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
  void on_event(const std::string& channel, const void* data, std::uint32_t size) {
    if (channel == "LCM_SELF_TEST") return;
    const analysis::RunRecord& r = builder_.record();
    const std::size_t own_before = r.own.size();
    const std::size_t status_before = r.autopilot.size();
    if (builder_.add_event(channel, data, size) != analysis::RunRecordBuilder::Result::kDecoded) return;
    if (r.own.size() > own_before) {
      sim_time_s = std::max(sim_time_s, r.own.back().t_s - time_zero_s);
      own_updated = true;
    }
    if (r.autopilot.size() > status_before) {
      last_mode = r.autopilot.back().mode;
      last_status_wall_s = monotonic_s();
    }
  }

  analysis::RunRecordBuilder builder_;
};

struct Proc {
  std::unique_ptr<ChildProcess> child;
  std::string log;
  bool expected_dead = false;  // killed on purpose by a fault
};

}  // namespace

json run_scenario(const RunOptions& options) {
  const double wall_start = monotonic_s();
  Scenario sc = load_scenario(options.scenario_file, options.overrides);
  if (options.realtime) sc.sim_mode = "realtime";
  const bool lockstep = sc.sim_mode == "lockstep";

  const fs::path run_dir = options.run_dir.empty()
                               ? fs::absolute("runs") / fmt::format("{}-{}", sc.name, timestamp())
                               : fs::absolute(options.run_dir);
  fs::create_directories(run_dir);
  const std::string log_file =
      options.log_file.empty() ? (run_dir / "run.lcmlog").string() : fs::absolute(options.log_file).string();
  auto say = [&](const std::string& s) {
    if (!options.quiet) fmt::print(stderr, "[run] {}\n", s);
  };

  // Process configs from the scenario (origin resolved, chart generated if "demo").
  const RunConfigs cfg = write_run_configs(sc, run_dir.string(), lockstep);
  const std::string url = isolated_lcm_url();
  const Micros time_origin_us = WallClock().now_us();
  say(fmt::format("scenario {} ({}), LCM {}, run folder {}", sc.name, sc.sim_mode, url, run_dir.string()));

  LcmNode node(url, "run");
  BusMonitor monitor(node);
  LiveRecorder live(node);
  if (!lockstep) live.time_zero_s = micros_to_s(time_origin_us);

  std::map<std::string, Proc> procs;
  auto start = [&](const std::string& role, const std::string& config, std::vector<std::string> extra = {}) {
    Proc p;
    p.log = (run_dir / (role + ".log")).string();
    // A reused --run-dir must not show an earlier run's lines (ChildProcess appends).
    std::ofstream(p.log, std::ios::trunc).close();
    std::vector<std::string> argv{
        find_program("bargepilot-" + role), "--config", config, "--lcm-url", url, "--time-origin-us",
        std::to_string(time_origin_us)};
    for (auto& e : extra) argv.push_back(std::move(e));
    p.child = std::make_unique<ChildProcess>(role, argv, p.log);
    procs[role] = std::move(p);
  };
  // Injected input loss is applied by every receiver (fault `drop` / `drop_ratio`).
  std::vector<std::string> fault_args{"--fault-seed", std::to_string(sc.seed)};
  for (const auto& f : sc.faults) {
    if (f.kind == ScenarioFault::Kind::kDrop || f.kind == ScenarioFault::Kind::kDropRatio) {
      fault_args.push_back("--fault-drop");
      fault_args.push_back(fmt::format("{},{},{},{}", f.target, f.at_s, f.for_s,
                                       f.kind == ScenarioFault::Kind::kDrop ? 1.0 : f.ratio));
    }
  }

  json summary;
  summary["scenario"] = sc.name;
  summary["outcome"] = "error";
  summary["error"] = nullptr;
  std::string outcome;
  std::string error;
  double voyage_wall_start_s = -1;
  std::vector<std::string> events;

  // Recorder first, so the log holds the whole run.
  auto recorder = std::make_unique<LogRecorder>(node, log_file);

  install_stop_handlers();
  auto wait_until = [&](const std::function<bool()>& cond, double timeout_s) {
    const double end = monotonic_s() + timeout_s;
    while (!cond()) {
      if (monotonic_s() > end || stop_requested()) return false;
      node.handle_for(10);
    }
    return true;
  };
  auto died = [&]() -> std::string {
    for (auto& [role, p] : procs) {
      if (!p.expected_dead && !p.child->running()) {
        return fmt::format("{} exited with status {}; its log ends:\n{}", role,
                           p.child->exit_status().value_or(-1), tail_of(p.log));
      }
    }
    return {};
  };

  try {
    start("planner", cfg.planner_config, fault_args);
    start("autopilot", cfg.autopilot_config, fault_args);
    // "running" (not "starting"): the planner has its charts and both have subscribed.
    auto running = [&](const char* p) {
      return monitor.seen(p) && monitor.processes().at(p).last.state != "starting";
    };
    if (!wait_until([&] { return (running("planner") && running("autopilot")) || !died().empty(); }, 60.0) ||
        !died().empty()) {
      const std::string d = died();
      throw std::runtime_error(d.empty() ? "planner or autopilot not running within 60 s" : d);
    }

    // The route: planned by the planner, or the scenario's own waypoints; none for a trial.
    route_t route = cfg.explicit_route;
    const bool trial = sc.own.manoeuvre.has_value();
    if (trial) {
      say(fmt::format("manoeuvre trial: {} (no route)", sc.own.manoeuvre->type));
    } else if (cfg.route_request) {
      route_request_t q = *cfg.route_request;
      q.utime = WallClock().now_us();
      say("requesting a route from the planner");
      bool answered = false;
      // A datagram can be lost on a busy host: ask again every 5 s (the planner answers each copy).
      for (int attempt = 0; attempt < 24 && !answered; ++attempt) {
        node.publish(channels::kRouteRequest, q);
        answered =
            wait_until([&] { return live.have_route && live.last_route.request_id == q.request_id; }, 5.0);
        if (!died().empty() || stop_requested()) break;
      }
      if (!answered) {
        const std::string d = died();
        throw std::runtime_error(d.empty() ? "the planner did not answer the route request within 120 s" : d);
      }
      route = live.last_route;
      if (route.status != "ok") {
        // A no_route reason reads "no route: <why>" already; other statuses are named.
        throw std::runtime_error(route.status == "no_route" && !route.error.empty()
                                     ? route.error
                                     : fmt::format("the planner answered {}: {}", route.status, route.error));
      }
      say(fmt::format("route: {} waypoints, {:.0f} m, least depth {:.1f} m", route.num_waypoints,
                      route.length_m, route.min_depth_m));
    } else {
      route.utime = WallClock().now_us();
      node.publish(channels::kRoute, route);
    }
    if (!trial) {
      // The autopilot ignores a repeat of the route it has; a second copy covers a lost datagram.
      std::this_thread::sleep_for(std::chrono::milliseconds(100));
      node.publish(channels::kRoute, route);
      node.drain();
    }

    start("plant", cfg.plant_config, fault_args);
    if (!wait_until([&] { return !live.record().own.empty(); }, 15.0)) {
      const std::string d = died();
      throw std::runtime_error(d.empty() ? "the plant published no vessel state within 15 s" : d);
    }
    say("voyage started");
    voyage_wall_start_s = monotonic_s();

    // Faults that the orchestrator performs itself: kill a process, publish garbage.
    std::vector<bool> done(sc.faults.size(), false);
    std::mt19937 garbage_rng(static_cast<unsigned>(sc.seed));
    double plant_killed_wall_s = -1;
    double last_died_check_s = 0;
    double last_progress_s = monotonic_s();
    const autopilot::HullOutline own_hull_dims{{0, 0}, 0, cfg.own_length_m, cfg.own_beam_m};
    std::map<std::string, std::pair<double, double>> target_dims = cfg.target_dims;

    while (outcome.empty()) {
      if (stop_requested()) {
        outcome = "error";
        error = "interrupted (SIGINT/SIGTERM)";
        break;
      }
      // One message at a time, checking the outcome after each (so the decision is taken at the
      // message that decides it), without waiting while messages are queued.
      node.handle_for(5);  // returns at once while messages are queued
      const double t = live.sim_time_s;
      for (std::size_t i = 0; i < sc.faults.size(); ++i) {
        const auto& f = sc.faults[i];
        if (done[i] || t < f.at_s) continue;
        if (f.kind == ScenarioFault::Kind::kKill) {
          auto it = procs.find(f.target);
          if (it != procs.end()) {
            it->second.expected_dead = true;
            it->second.child->signal(SIGKILL);
            events.push_back(fmt::format("t={:.1f} s: killed {}", t, f.target));
            say(events.back());
            if (f.target == "plant") plant_killed_wall_s = monotonic_s();
          }
        } else if (f.kind == ScenarioFault::Kind::kGarbage) {
          std::vector<std::uint8_t> junk;
          for (int k = 0; k < f.count; ++k) {
            junk.resize(1 + garbage_rng() % 200);
            for (auto& b : junk) b = static_cast<std::uint8_t>(garbage_rng());
            node.raw().publish(f.target, junk.data(), static_cast<unsigned>(junk.size()));
          }
          events.push_back(fmt::format("t={:.1f} s: {} garbage packets on {}", t, f.count, f.target));
          say(events.back());
        }
        done[i] = true;
      }

      if (live.own_updated && !live.record().own.empty()) {
        live.own_updated = false;
        const auto& s = live.record().own.back();
        if (s.grounded) {
          outcome = "grounding";
          error = fmt::format("grounded at north {:.1f} m, east {:.1f} m (depth {:.2f} m)", s.north_m,
                              s.east_m, s.water_depth_m);
          break;
        }
        // Collision: the own hull against every target's newest true state (VESSEL_STATE by id).
        autopilot::HullOutline own = own_hull_dims;
        own.center = {s.north_m, s.east_m};
        own.heading_rad = s.heading_rad;
        auto check = [&](const std::string& id, double n, double e, double hdg, double len, double beam) {
          if (!(len > 0 && beam > 0)) return;
          const autopilot::HullOutline other{{n, e}, hdg, len, beam};
          if (autopilot::hulls_touch(own, other)) {
            outcome = "collision";
            error = fmt::format("hull contact with {} at t={:.1f} s", id, s.t_s - live.time_zero_s);
          }
        };
        for (const auto& v : live.record().other_vessels) {
          if (v.samples.empty()) continue;
          const auto& o = v.samples.back();
          auto dims = target_dims.count(v.id) ? target_dims[v.id] : std::make_pair(0.0, 0.0);
          check(v.id, o.north_m, o.east_m, o.heading_rad, dims.first, dims.second);
        }
        if (!outcome.empty()) break;
        if (t >= sc.max_time_s) {
          outcome = "timeout";
          error = fmt::format("max_time_s {} reached", sc.max_time_s);
          break;
        }
        last_progress_s = monotonic_s();
      }
      if (live.last_mode == analysis::AutopilotMode::kArrived) {
        outcome = "arrived";
        break;
      }
      if (live.last_mode == analysis::AutopilotMode::kManoeuvreDone) {
        outcome = "completed";
        break;
      }
      if (plant_killed_wall_s > 0) {
        // The autopilot must notice on its own; the run is over either way.
        const bool fallback = live.last_mode == analysis::AutopilotMode::kFallback;
        if (fallback || monotonic_s() - plant_killed_wall_s > 3.0) {
          outcome = "error";
          error = fallback ? fmt::format("plant killed by fault; autopilot in fallback after {:.2f} s",
                                         live.last_status_wall_s - plant_killed_wall_s)
                           : "plant killed by fault; autopilot did not report fallback within 3 s";
          summary["fallback_detected_after_s"] =
              fallback ? json(live.last_status_wall_s - plant_killed_wall_s) : json(nullptr);
          break;
        }
      }
      // Process liveness is a few syscalls: check it every 50 ms of wall time, not per message.
      if (monotonic_s() - last_died_check_s > 0.05) {
        last_died_check_s = monotonic_s();
        if (const std::string d = died(); !d.empty()) {
          outcome = "error";
          error = d;
          break;
        }
      }
      if (monotonic_s() - last_progress_s > 20.0) {
        outcome = "error";
        error = "no vessel state for 20 s of wall time: the simulation is stalled";
        break;
      }
    }
  } catch (const std::exception& e) {
    outcome = "error";
    error = e.what();
  }

  // The voyage is decided: stop the simulation at once (so simulated time ends here), then linger
  // half a second so that the deciding messages (e.g. the first "arrived" status) reach the
  // log before anything stops.
  const double decided_sim_time_s = live.sim_time_s;
  const double voyage_wall_s = voyage_wall_start_s > 0 ? monotonic_s() - voyage_wall_start_s : 0.0;
  if (auto it = procs.find("plant"); it != procs.end()) it->second.child->signal(SIGTERM);
  {
    const double linger_end = monotonic_s() + 0.5;
    while (monotonic_s() < linger_end) node.handle_for(10);
  }
  // Stop everything we started, listening meanwhile so that each process's final "stopping"
  // heartbeat (with its complete counters) is heard and logged; SIGKILL after 2 s.
  node.drain();
  json exits = json::object();
  for (auto& [role, p] : procs) p.child->signal(SIGTERM);
  const double stop_deadline = monotonic_s() + 2.0;
  auto any_running = [&] {
    for (auto& [role, p] : procs)
      if (p.child->running()) return true;
    return false;
  };
  while (any_running() && monotonic_s() < stop_deadline) node.handle_for(10);
  node.drain();
  for (auto& [role, p] : procs) {
    exits[role] = p.child->running() ? p.child->terminate(0.1) : p.child->exit_status().value_or(-1);
    if (p.expected_dead) exits[role] = "killed by fault";
  }
  node.drain();
  const std::int64_t logged_events = recorder->events();
  recorder->close();

  // Score the voyage with the one implementation of the indices, on the recorded log (so that
  // `bargepilot analyze` on the same log with the same options gives the same figures); the live record
  // is the fallback if the log cannot be read.
  analysis::IndexOptions io;
  io.nominal_speed_m_s = sc.own.speed_m_s;
  io.own_draught_m = cfg.own_draught_m;
  io.own_length_m = cfg.own_length_m;
  io.own_beam_m = cfg.own_beam_m;
  io.vessel_file = sc.own.vessel_file;
  std::string record_source = "log";
  analysis::RunRecord record;
  try {
    analysis::LogReadResult lr = analysis::read_log(log_file, "own");
    if (!lr.record.own.empty()) {
      record = std::move(lr.record);
    } else {
      record_source = "live (log has no own-ship states)";
    }
  } catch (const std::exception& e) {
    record_source = std::string("live (log unreadable: ") + e.what() + ")";
  }
  if (record_source != "log") record = live.take_record();
  const analysis::PerformanceIndices idx = analysis::compute_indices(record, io);
  json j = analysis::to_json(idx);
  for (auto& [k, v] : j.items()) summary[k] = v;
  summary["outcome"] = outcome.empty() ? "error" : outcome;
  summary["error"] = error.empty() ? json(nullptr) : json(error);
  // Simulated voyage time: to the arrival (the first "arrived" status) when there was one, else to
  // the moment the run was decided.
  const json& arr = summary["kpi"].contains("arrival_time_s") ? summary["kpi"]["arrival_time_s"] : json();
  summary["sim_time_s"] = outcome == "arrived" && arr.is_number() ? arr.get<double>() : decided_sim_time_s;
  // A trial's end is its first "manoeuvre_done", where the voyage window of the indices ends too.
  if (outcome == "completed" && summary["kpi"]["actual_time_s"].is_number()) {
    summary["sim_time_s"] = summary["kpi"]["actual_time_s"];
  }
  summary["wall_time_s"] = monotonic_s() - wall_start;
  summary["voyage_wall_time_s"] = voyage_wall_s;  // from the plant's first state to the decision
  summary["real_time_factor"] = voyage_wall_s > 0 ? json(decided_sim_time_s / voyage_wall_s) : json(nullptr);
  summary["log"] = log_file;
  summary["indices_from"] = record_source;
  summary["log_events"] = logged_events;
  summary["analyze_command"] =
      fmt::format("bargepilot analyze {} --nominal-speed-mps {} --vessel {} --draught-m {}", log_file,
                  sc.own.speed_m_s, sc.own.vessel_file, cfg.own_draught_m);
  summary["run_dir"] = run_dir.string();
  summary["mode"] = sc.sim_mode;
  summary["events"] = events;
  summary["process_exit_status"] = exits;
  json procs_seen = json::object();
  for (const auto& [name, p] : monitor.processes()) {
    procs_seen[name] = {{"state", p.last.state},
                        {"detail", p.last.detail},
                        {"msgs_received", p.last.msgs_received},
                        {"msgs_rejected", p.last.msgs_rejected}};
  }
  summary["processes"] = procs_seen;
  std::ofstream(run_dir / "summary.json") << summary.dump(2) << "\n";
  return summary;
}

std::string format_summary(const json& s) {
  auto num = [](const json& v, const char* fmtstr = "{:.1f}") -> std::string {
    if (v.is_null()) return "n/a";
    if (v.is_number()) return fmt::format(fmt::runtime(fmtstr), v.get<double>());
    return v.dump();
  };
  std::string out;
  out += fmt::format("scenario   {}\noutcome    {}{}\n", s.value("scenario", ""), s.value("outcome", ""),
                     s["error"].is_null() ? "" : "  (" + s["error"].get<std::string>() + ")");
  out += fmt::format("time       {} s simulated in {} s wall\n", num(s["sim_time_s"]),
                     num(s["wall_time_s"], "{:.2f}"));
  if (s.contains("kpi")) {
    const auto& k = s["kpi"];
    out += "\nperformance indices\n";
    for (const auto& [key, v] : k.items()) out += fmt::format("  {:<34} {}\n", key, num(v, "{:.2f}"));
  }
  if (s.contains("targets") && !s["targets"].empty()) {
    out += "\ntargets\n";
    for (const auto& t : s["targets"]) {
      out += fmt::format("  {:<8} closest {} m at t={} s, situation {}", t.value("id", "?"),
                         num(t["min_distance_m"]), num(t["time_of_min_distance_s"]),
                         t.contains("situation") ? t["situation"].dump() : "?");
      if (t.contains("situation_range_m") && t["situation_range_m"].is_number()) {
        out += fmt::format(" (at {} m, t={} s)", num(t["situation_range_m"], "{:.0f}"),
                           num(t["situation_time_s"]));
      }
      out += "\n";
    }
  }
  for (const auto& p : s.value("target_pairs", json::array())) {
    out += fmt::format("  {} / {}  closest {} m at t={} s{}\n", p.value("a", "?"), p.value("b", "?"),
                       num(p["min_distance_m"]), num(p["time_of_min_distance_s"]),
                       p.value("contacts", 0) > 0
                           ? fmt::format(", {} CONTACT(S) between them", p.value("contacts", 0))
                           : "");
  }
  for (const char* key : {"min_target_distance_m", "collisions", "target_collisions", "groundings",
                          "min_under_keel_clearance_m"}) {
    if (s.contains(key)) out += fmt::format("{:<36} {}\n", key, num(s[key], "{:.2f}"));
  }
  if (s.contains("manoeuvre") && s["manoeuvre"].is_object()) {
    const auto& m = s["manoeuvre"];
    out += fmt::format("\nmanoeuvre  {}{}\n", m.value("type", "?"),
                       m.value("completed", false) ? "" : " (not completed)");
    for (const auto& [key, v] : m.items()) {
      if (key == "type" || key == "completed" || key == "imo" || key == "imo_pass" ||
          key == "execute_times_s")
        continue;
      out += fmt::format("  {:<34} {}\n", key, num(v, "{:.2f}"));
    }
    for (const auto& c : m["imo"]) {
      out +=
          fmt::format("  IMO {:<50} {} (limit {}) {}\n", c.value("criterion", ""), num(c["value"], "{:.2f}"),
                      num(c["limit"], "{:.2f}"), c.value("pass", false) ? "pass" : "FAIL");
    }
  }
  if (s.contains("autopilot")) {
    out += "\nautopilot\n";
    for (const auto& [key, v] : s["autopilot"].items())
      out += fmt::format("  {:<34} {}\n", key, num(v, "{:.2f}"));
  }
  if (s.contains("events") && !s["events"].empty()) {
    out += "\nevents\n";
    for (const auto& e : s["events"]) out += "  " + e.get<std::string>() + "\n";
  }
  out += fmt::format("\nlog        {}\n", s.value("log", ""));
  return out;
}

}  // namespace bargepilot::tools
