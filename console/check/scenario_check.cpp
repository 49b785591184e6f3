// bargepilot-console-check: validates a scenario exactly as `bargepilot run` reads it, without
// starting anything, for the console's set-up form.
//
//   bargepilot-console-check SCENARIO.yaml --out DIR [--set KEY=VALUE]...
//
// Loads the scenario with the run's own loader (tools/support/scenario.hpp) and writes the three
// process configs into DIR with the run's own translation (tools/support/run_configs.hpp). The
// console then asks each process to validate its file (`--print-config`), so a bad gain in the
// scenario's `autopilot:` block is refused by the same code that would refuse it at run time.
// Prints one JSON object on stdout: {"ok": true, "plant_config", "planner_config",
// "autopilot_config", "target_autopilot_configs": [...], "origin": {lat, lon}} or
// {"ok": false, "error": "<file>: <key path>: <message>"}. Exit status 0 when valid, 1 otherwise.
#include <CLI/CLI.hpp>
#include <exception>
#include <filesystem>
#include <iostream>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "bargepilot/core/log.hpp"
#include "support/run_configs.hpp"
#include "support/scenario.hpp"

namespace {

namespace fs = std::filesystem;
using nlohmann::json;

json position(const bargepilot::tools::ScenarioPosition& p) {
  json j = json::object();
  if (p.geo) j["geo"] = {{"lat", p.geo->lat_deg}, {"lon", p.geo->lon_deg}};
  if (p.ned) j["ned"] = {{"north_m", p.ned->north_m}, {"east_m", p.ned->east_m}};
  return j;
}

json route(const std::vector<bargepilot::tools::ScenarioPosition>& r) {
  json j = json::array();
  for (const auto& p : r) j.push_back(position(p));
  return j;
}

json check(const std::string& file, const std::vector<std::string>& overrides, const std::string& out_dir) {
  bargepilot::tools::Scenario sc = bargepilot::tools::load_scenario(file, overrides);
  fs::create_directories(out_dir);
  const bool lockstep = sc.sim_mode == "lockstep";
  const bargepilot::tools::RunConfigs rc = bargepilot::tools::write_run_configs(sc, out_dir, lockstep);
  // write_run_configs resolved every position to both frames; the page draws them from these.
  json target_configs = json::array();
  json targets = json::array();
  for (const auto& t : sc.targets) {
    const fs::path p = fs::path(out_dir) / ("autopilot_" + t.id + ".yaml");
    if (t.mode == "autopilot" && fs::exists(p)) {
      target_configs.push_back({{"id", t.id}, {"config", p.string()}});
    }
    json tj{{"id", t.id}, {"mode", t.mode}, {"start", position(t.start.position)}, {"route", route(t.route)}};
    if (t.goal) tj["goal"] = position(*t.goal);
    if (const auto d = rc.target_dims.find(t.id); d != rc.target_dims.end()) {
      tj["length_m"] = d->second.first;
      tj["beam_m"] = d->second.second;
    }
    targets.push_back(std::move(tj));
  }
  json own{{"start", position(sc.own.start.position)},
           {"route", route(sc.own.route)},
           {"length_m", rc.own_length_m},
           {"beam_m", rc.own_beam_m},
           {"draught_m", rc.own_draught_m}};
  if (sc.own.goal) own["goal"] = position(*sc.own.goal);
  return json{{"ok", true},
              {"name", sc.name},
              {"plant_config", rc.plant_config},
              {"planner_config", rc.planner_config},
              {"autopilot_config", rc.autopilot_config},
              {"target_autopilot_configs", target_configs},
              {"own_ship", own},
              {"targets", targets},
              {"charts", sc.charts},
              {"origin", {{"lat", rc.origin.lat_deg}, {"lon", rc.origin.lon_deg}}}};
}

}  // namespace

// The function try block: an exception outside the reply's own try (setting the options up, or
// writing the error reply itself, e.g. a message that is not UTF-8) still ends in one error line.
int main(int argc, char** argv) try {
  CLI::App app{"bargepilot-console-check: validate a scenario as `bargepilot run` reads it, run nothing"};
  std::string file;
  std::string out_dir;
  std::vector<std::string> overrides;
  app.add_option("scenario", file, "scenario file")->required();
  app.add_option("--out", out_dir, "folder for the translated process configs")->required();
  app.add_option("--set", overrides, "override a scenario key: KEY=VALUE (repeatable)");
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  }
  // Log lines (chart loading, warnings) go to stderr, so stdout is exactly one JSON object.
  bargepilot::setup_logging("console-check", "warn");
  try {
    std::cout << check(file, overrides, out_dir).dump() << "\n";
    return 0;
  } catch (const std::exception& e) {
    std::cout << json{{"ok", false}, {"error", e.what()}}.dump() << "\n";
    return 1;
  }
} catch (const std::exception& e) {
  std::cerr << "bargepilot-console-check: error: " << e.what() << "\n";
  return 1;
}
