// Route requests: validation, the chosen method (route_method.hpp), post-processing, leg speeds.
#include "bargepilot/planner/route_planner.hpp"

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <exception>
#include <limits>

#include "bargepilot/planner/route_method.hpp"
#include "graph_search.hpp"
#include "path_post.hpp"

namespace bargepilot::planner {

using charts::Chart;
using charts::kViolNone;
using charts::PointInfo;
using charts::SegmentInfo;
using charts::violations;

const char* to_string(RouteStatus s) {
  switch (s) {
    case RouteStatus::kOk:
      return "ok";
    case RouteStatus::kNoRoute:
      return "no_route";
    case RouteStatus::kInvalidRequest:
      return "invalid_request";
    case RouteStatus::kError:
      return "error";
  }
  return "error";
}

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

struct Failure {
  RouteStatus status;
  std::string message;
};

/// The request's numbers, before anything is looked up in the chart.
std::optional<Failure> check_request(const RouteRequest& req) {
  auto bad_geo = [](const GeoPoint& g) {
    return !std::isfinite(g.lat_deg) || !std::isfinite(g.lon_deg) || std::abs(g.lat_deg) > 90.0 ||
           std::abs(g.lon_deg) > 180.0;
  };
  auto invalid = [](std::string m) { return Failure{RouteStatus::kInvalidRequest, std::move(m)}; };
  if (bad_geo(req.start)) return invalid("start " + where(req.start) + " is not a valid latitude/longitude");
  if (bad_geo(req.goal)) return invalid("goal " + where(req.goal) + " is not a valid latitude/longitude");
  auto bad = [](double v, double lo, double hi) { return !std::isfinite(v) || v < lo || v > hi; };
  if (bad(req.draught_m, 1e-3, 30.0)) {
    return invalid(fmt::format("draught {} m is not in (0, 30]", req.draught_m));
  }
  if (req.ukc_m >= 0.0 ? bad(req.ukc_m, 0.0, 10.0) : std::isnan(req.ukc_m)) {
    return invalid(fmt::format("ukc {} m is not in [0, 10]", req.ukc_m));
  }
  if (bad(req.air_draught_m, 0.0, 60.0)) {
    return invalid(fmt::format("air draught {} m is not in [0, 60]", req.air_draught_m));
  }
  if (bad(req.beam_m, 0.0, 80.0)) return invalid(fmt::format("beam {} m is not in [0, 80]", req.beam_m));
  if (bad(req.speed_m_s, 0.0, 15.0)) {
    return invalid(fmt::format("speed {} m/s is not in [0, 15]", req.speed_m_s));
  }
  return std::nullopt;
}

/// The request resolved against the configuration.
RouteProblem make_problem(const RouteRequest& req, const PlannerConfig& cfg, const Chart& chart) {
  RouteProblem p;
  p.start_geo = req.start;
  p.goal_geo = req.goal;
  p.draught_m = req.draught_m;
  p.ukc_m = req.ukc_m >= 0.0 ? req.ukc_m : cfg.default_ukc_m;
  p.air_draught_m = req.air_draught_m;
  p.beam_m = req.beam_m;
  p.speed_m_s = req.speed_m_s > 0.0 ? req.speed_m_s : cfg.speed.nominal_m_s;
  p.c.min_depth_m = p.draught_m + p.ukc_m;
  p.c.allow_unknown_depth = req.allow_unknown_depth || cfg.allow_unknown_depth;
  p.c.allow_unknown_clearance = req.allow_unknown_clearance || cfg.allow_unknown_clearance;
  p.c.min_vertical_clearance_m = p.air_draught_m > 0.0 ? p.air_draught_m + cfg.vertical_margin_m : 0.0;
  p.c.min_horizontal_clearance_m = p.beam_m > 0.0 ? p.beam_m + cfg.horizontal_margin_m : 0.0;
  p.c_margin = p.c;
  p.c_margin.margin_m = cfg.lateral_margin_m + 0.5 * p.beam_m;
  p.start = chart.frame().to_ned(req.start);
  p.goal = chart.frame().to_ned(req.goal);
  return p;
}

std::optional<Failure> check_endpoint(const Chart& chart, const std::string& which, const GeoPoint& g,
                                      NedPoint p, const RouteProblem& job) {
  const PointInfo info = chart.point_info(p);
  if (!info.covered) {
    return Failure{RouteStatus::kInvalidRequest, which + " " + where(g) + " is outside every chart"};
  }
  if (info.land) return Failure{RouteStatus::kInvalidRequest, which + " " + where(g) + " is on land"};
  if (!info.water) {
    return Failure{RouteStatus::kInvalidRequest,
                   which + " " + where(g) + " is not in charted water (no depth area)"};
  }
  if (std::isnan(info.depth_m) && !job.c.allow_unknown_depth) {
    return Failure{RouteStatus::kNoRoute,
                   "no route: " + which + " " + where(g) +
                       " is in water of unknown charted depth (allow unknown depth to accept it)"};
  }
  if (info.depth_m < job.c.min_depth_m) {
    return Failure{
        RouteStatus::kNoRoute,
        fmt::format(
            "no route: {} {} is in water {:.1f} m deep < {:.1f} m required (draught {:.1f} m + UKC {:.1f} m)",
            which, where(g), info.depth_m, job.c.min_depth_m, job.draught_m, job.ukc_m)};
  }
  return std::nullopt;
}

/// Duplicates removed, simplified and smoothed where the margin allows, split at bridge zones.
std::vector<NedPoint> post_process(const Chart& chart, const PlannerConfig& cfg,
                                   const std::vector<NedPoint>& raw, const RouteProblem& p) {
  std::vector<NedPoint> pts = dedupe(raw, cfg.post.dedupe_m);
  pts = simplify(chart, pts, cfg.post.simplify_tolerance_m, p.c_margin);
  pts = smooth(chart, pts, cfg.post.smoothing_cut_m, cfg.post.smoothing_passes, p.c_margin);
  pts = dedupe(pts, cfg.post.dedupe_m);
  if (pts.size() == 1) pts.push_back(p.goal);
  return split_at_bridge_zones(chart, pts, cfg.speed.bridge_zone_m);
}

/// Fills result's waypoints (charted depth, leg speed), length and least depth from the final
/// polyline; a failure if a leg violates the request (which post-processing must never cause).
std::optional<Failure> fill_waypoints(const Chart& chart, const PlannerConfig& cfg,
                                      const std::vector<NedPoint>& pts, const RouteProblem& p,
                                      RouteResult& result) {
  double min_depth = std::numeric_limits<double>::infinity();
  std::vector<double> leg_speed;
  for (std::size_t i = 0; i + 1 < pts.size(); ++i) {
    const SegmentInfo s = chart.segment_info(pts[i], pts[i + 1]);
    if (violations(s, p.c) != kViolNone) {
      return Failure{RouteStatus::kError,
                     fmt::format("internal: post-processed leg {} violates the request", i)};
    }
    min_depth = std::min(min_depth, s.min_depth_m);
    double v = p.speed_m_s;
    const bool shallow = s.unknown_depth || (std::isfinite(s.min_depth_m) &&
                                             s.min_depth_m < cfg.speed.shallow_depth_ratio * p.draught_m);
    if (shallow) v *= cfg.speed.shallow_factor;
    const NedPoint mid{0.5 * (pts[i].north_m + pts[i + 1].north_m),
                       0.5 * (pts[i].east_m + pts[i + 1].east_m)};
    const bool near_bridge = s.under_bridge || chart.distance_to_bridge_m(mid) <= cfg.speed.bridge_zone_m;
    if (near_bridge) v = std::min(v, cfg.speed.bridge_m_s);
    leg_speed.push_back(v);
  }
  for (std::size_t i = 0; i < pts.size(); ++i) {
    RouteWaypoint w;
    w.position = pts[i];
    w.geo = chart.frame().to_geo(pts[i]);
    w.depth_m = chart.point_info(pts[i]).depth_m;
    w.speed_m_s = leg_speed.empty() ? p.speed_m_s : leg_speed[std::min(i, leg_speed.size() - 1)];
    result.waypoints.push_back(w);
  }
  result.length_m = polyline_length_m(pts);
  result.min_depth_m = std::isfinite(min_depth) ? min_depth : kNaN;
  return std::nullopt;
}

}  // namespace

RoutePlanner::RoutePlanner(std::shared_ptr<const Chart> chart, PlannerConfig config)
    : chart_(std::move(chart)),
      config_(std::move(config)),
      graph_(*chart_, config_.graph),
      default_method_(make_route_method(config_.default_method, "planner.method")) {}

RoutePlanner::~RoutePlanner() = default;

RouteResult RoutePlanner::plan(const RouteRequest& req) const {
  const auto t0 = std::chrono::steady_clock::now();
  RouteResult result;
  auto finish = [&](RouteStatus status, std::string error) {
    result.status = status;
    result.error = std::move(error);
    if (status != RouteStatus::kOk) result.waypoints.clear();
    result.planning_time_ms =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    if (status != RouteStatus::kOk) spdlog::warn("route request refused: {}", result.error);
    return result;
  };
  try {
    if (auto f = check_request(req)) return finish(f->status, f->message);
    std::unique_ptr<const RouteMethod> named;  // a method the request names, else the configured one
    if (!req.method.empty()) {
      try {
        named = make_route_method(req.method, "method");
      } catch (const std::invalid_argument& e) {
        return finish(RouteStatus::kInvalidRequest, e.what());
      }
    }
    const RouteMethod& method = named ? *named : *default_method_;
    const RouteProblem p = make_problem(req, config_, *chart_);
    if (auto f = check_endpoint(*chart_, "start", req.start, p.start, p)) {
      return finish(f->status, f->message);
    }
    if (auto f = check_endpoint(*chart_, "goal", req.goal, p.goal, p)) return finish(f->status, f->message);

    const RawRoute raw = method.solve(PlanningContext{*chart_, graph_, config_}, p);
    if (raw.status != RouteStatus::kOk) return finish(raw.status, raw.error);
    result.method = raw.method;
    result.graph_length_m = raw.graph_length_m;
    const std::vector<NedPoint> pts = post_process(*chart_, config_, raw.points, p);
    if (auto f = fill_waypoints(*chart_, config_, pts, p, result)) return finish(f->status, f->message);
    return finish(RouteStatus::kOk, "");
  } catch (const std::exception& e) {
    return finish(RouteStatus::kError, std::string("planner error: ") + e.what());
  }
}

}  // namespace bargepilot::planner
