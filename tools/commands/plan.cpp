// `bargepilot plan`: plan one route on one or more charts and print it (text, or --json).
#include <cmath>
#include <fstream>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string>
#include <vector>

#include "bargepilot/core/config.hpp"
#include "bargepilot/planner/route_geojson.hpp"
#include "bargepilot/planner/route_planner.hpp"
#include "command.hpp"

namespace {

using namespace bargepilot;
using namespace bargepilot::planner;

GeoPoint parse_lat_lon(const std::string& s, const char* flag) {
  const auto comma = s.find(',');
  try {
    if (comma == std::string::npos) throw std::invalid_argument("no comma");
    std::size_t a = 0, b = 0;
    const double lat = std::stod(s.substr(0, comma), &a);
    const double lon = std::stod(s.substr(comma + 1), &b);
    if (a != comma || b != s.size() - comma - 1) throw std::invalid_argument("trailing text");
    return {lat, lon};
  } catch (const std::exception&) {
    throw std::runtime_error(std::string(flag) + " '" + s + "' is not LAT,LON in degrees");
  }
}

nlohmann::json num(double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr); }

struct PlanArgs {
  std::vector<std::string> charts;
  std::string config;
  std::string from, to, method, geojson;
  double draught_m = 0, ukc_m = -1, air_draught_m = 0, beam_m = 0, speed_m_s = 0;
  bool allow_unknown_depth = false, allow_unknown_clearance = false, json = false;
};

void run_plan(const PlanArgs& a, int& exit_code) {
  PlannerConfig cfg;
  if (!a.config.empty()) {
    const ConfigDocument doc = ConfigDocument::load_file(a.config);
    cfg = load_planner_config(doc.root("planner"));
    doc.finish();
  }
  if (!a.charts.empty()) cfg.chart.files = a.charts;  // "demo" allowed here too
  const RoutePlanner planner(charts::load_configured_chart(cfg.chart), cfg);
  RouteRequest q;
  q.start = parse_lat_lon(a.from, "--from");
  q.goal = parse_lat_lon(a.to, "--to");
  q.draught_m = a.draught_m;
  q.ukc_m = a.ukc_m;
  q.air_draught_m = a.air_draught_m;
  q.beam_m = a.beam_m;
  q.speed_m_s = a.speed_m_s;
  q.method = a.method;
  q.allow_unknown_depth = a.allow_unknown_depth;
  q.allow_unknown_clearance = a.allow_unknown_clearance;
  const RouteResult r = planner.plan(q);
  if (!a.geojson.empty()) {
    std::ofstream out(a.geojson);
    out << route_to_geojson(planner.chart(), &r, &planner.graph()) << "\n";
    if (!out) throw std::runtime_error("cannot write " + a.geojson);
  }
  if (a.json) {
    nlohmann::json j{
        {"status", to_string(r.status)}, {"method", r.method}, {"planning_time_ms", r.planning_time_ms}};
    if (r.status == RouteStatus::kOk) {
      j["length_m"] = r.length_m;
      j["min_depth_m"] = num(r.min_depth_m);
      if (r.method == "graph") j["graph_length_m"] = r.graph_length_m;
      const GeoPoint o = planner.chart().frame().origin();
      j["origin"] = {{"lat", o.lat_deg}, {"lon", o.lon_deg}};
      j["waypoints"] = nlohmann::json::array();
      for (const auto& w : r.waypoints) {
        // x = north_m, y = east_m in the N frame at "origin" (frames.hpp).
        j["waypoints"].push_back({{"lat", w.geo.lat_deg},
                                  {"lon", w.geo.lon_deg},
                                  {"x", w.position.north_m},
                                  {"y", w.position.east_m},
                                  {"depth_m", num(w.depth_m)},
                                  {"speed_mps", w.speed_m_s}});
      }
    } else {
      j["error"] = r.error;
    }
    std::cout << j.dump(2) << "\n";
    if (r.status != RouteStatus::kOk) {
      std::cerr << "bargepilot plan: " << r.error << "\n";
      exit_code = r.status == RouteStatus::kNoRoute ? 2 : 1;
    }
    return;
  }
  if (r.status != RouteStatus::kOk) {
    std::cerr << "bargepilot plan: " << r.error << "\n";
    exit_code = r.status == RouteStatus::kNoRoute ? 2 : 1;
    return;
  }
  std::printf("method %s, %zu waypoints, length %.1f m, least charted depth %.1f m, planned in %.1f ms\n",
              r.method.c_str(), r.waypoints.size(), r.length_m, r.min_depth_m, r.planning_time_ms);
  std::printf("%4s %12s %12s %10s %10s %8s %8s\n", "#", "lat", "lon", "north_m", "east_m", "depth_m",
              "speed");
  for (std::size_t i = 0; i < r.waypoints.size(); ++i) {
    const auto& w = r.waypoints[i];
    std::printf("%4zu %12.7f %12.7f %10.1f %10.1f %8.1f %8.2f\n", i, w.geo.lat_deg, w.geo.lon_deg,
                w.position.north_m, w.position.east_m, w.depth_m, w.speed_m_s);
  }
}

void register_plan(CLI::App& app, int& exit_code) {
  auto* cmd = app.add_subcommand("plan", "Plan a depth- and clearance-aware route on S-57 charts");
  auto args = std::make_shared<PlanArgs>();
  cmd->add_option("--chart", args->charts, "S-57 cell(s) or OGR dataset(s); \"demo\" = built-in demo chart");
  cmd->add_option("--config", args->config,
                  "planner config (configs/planner.yaml); --chart overrides its charts");
  cmd->add_option("--from", args->from, "start LAT,LON [deg]")->required();
  cmd->add_option("--to", args->to, "goal LAT,LON [deg]")->required();
  cmd->add_option("--draught", args->draught_m, "draught [m]")->required();
  cmd->add_option("--ukc", args->ukc_m, "under-keel clearance [m] (default: config, 0.3)");
  cmd->add_option("--air-draught", args->air_draught_m, "air draught [m] (0/omitted: bridges not checked)");
  cmd->add_option("--beam", args->beam_m, "beam [m] (0/omitted: bridge widths not checked)");
  cmd->add_option("--speed", args->speed_m_s, "nominal speed [m/s] (default: config)");
  cmd->add_flag("--allow-unknown-depth", args->allow_unknown_depth, "accept water of unknown charted depth");
  cmd->add_flag("--allow-unknown-clearance", args->allow_unknown_clearance,
                "accept bridges of unknown clearance");
  cmd->add_option("--method", args->method, "graph | ompl | auto (default: config, graph)")
      ->check(CLI::IsMember({"graph", "ompl", "auto"}));
  cmd->add_flag("--json", args->json, "print one JSON object");
  cmd->add_option("--geojson", args->geojson, "also write chart + route as GeoJSON to this file");
  cmd->callback([args, &exit_code] {
    if (args->charts.empty() && args->config.empty()) {
      throw std::runtime_error("give --chart FILE... or --config FILE");
    }
    run_plan(*args, exit_code);
  });
}

}  // namespace

BARGEPILOT_REGISTER_COMMAND(register_plan);
