// Route requests: validation, graph search with infeasibility diagnosis, OMPL, post-processing.
#include "bargepilot/planner/route_planner.hpp"

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <exception>

#include "ompl_planner.hpp"
#include "path_post.hpp"

namespace bargepilot::planner {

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

double dist(NedPoint a, NedPoint b) { return std::hypot(a.north_m - b.north_m, a.east_m - b.east_m); }

struct Failure {
  RouteStatus status;
  std::string message;
};

/// Everything derived from one request.
struct Job {
  NedPoint start, goal;
  NavConstraints c;         // no lateral margin: what the graph edges and attachments must satisfy
  NavConstraints c_margin;  // with the lateral margin: post-processing and OMPL
  double draught_m = 0, ukc_m = 0, air_draught_m = 0, beam_m = 0, speed_m_s = 0;
  std::string method;
};

std::string where(const GeoPoint& g) { return fmt::format("({:.6f}, {:.6f})", g.lat_deg, g.lon_deg); }

std::optional<Failure> check_endpoint(const Chart& chart, const std::string& which, const GeoPoint& g,
                                      NedPoint p, const Job& job) {
  const PointInfo info = chart.point_info(p);
  if (!info.covered)
    return Failure{RouteStatus::kInvalidRequest, which + " " + where(g) + " is outside every chart"};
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

/// Human-readable text for the violated constraint families of a relaxed path.
std::string explain(unsigned families, const std::vector<const GraphEdge*>& path_edges, const Job& job) {
  std::vector<std::string> parts;
  double depth = std::numeric_limits<double>::infinity(), vert = depth, horiz = depth;
  bool unknown_depth = false, unknown_vert = false, unknown_horiz = false;
  for (const GraphEdge* e : path_edges) {
    const unsigned v = violations(e->info, job.c);
    if (v & kViolDepth) depth = std::min(depth, e->info.min_depth_m);
    if (v & kViolUnknownDepth) unknown_depth = true;
    if (v & kViolVertical) vert = std::min(vert, e->info.min_vertical_clearance_m);
    if (v & kViolUnknownVertical) unknown_vert = true;
    if (v & kViolHorizontal) horiz = std::min(horiz, e->info.min_horizontal_clearance_m);
    if (v & kViolUnknownHorizontal) unknown_horiz = true;
  }
  if ((families & 1u) && std::isfinite(depth)) {
    parts.push_back(
        fmt::format("crosses water {:.1f} m deep < {:.1f} m required (draught {:.1f} m + UKC {:.1f} m)",
                    depth, job.c.min_depth_m, job.draught_m, job.ukc_m));
  }
  if ((families & 1u) && unknown_depth) parts.push_back("crosses water of unknown charted depth");
  if ((families & 2u) && std::isfinite(vert)) {
    parts.push_back(
        fmt::format("passes a bridge with {:.1f} m clearance < {:.1f} m air draught (+ {:.1f} m margin)",
                    vert, job.air_draught_m, job.c.min_vertical_clearance_m - job.air_draught_m));
  }
  if ((families & 2u) && unknown_vert) parts.push_back("passes a bridge of unknown vertical clearance");
  if ((families & 4u) && std::isfinite(horiz)) {
    parts.push_back(
        fmt::format("passes a bridge with {:.1f} m horizontal clearance < {:.1f} m beam (+ {:.1f} m margin)",
                    horiz, job.beam_m, job.c.min_horizontal_clearance_m - job.beam_m));
  }
  if ((families & 4u) && unknown_horiz) parts.push_back("passes a bridge of unknown horizontal clearance");
  std::string s;
  for (std::size_t i = 0; i < parts.size(); ++i) s += (i ? " and " : "") + parts[i];
  return s;
}

/// Inserts waypoints where a leg enters and leaves the zone within zone_m of a bridge (sampled every
/// 5 m), so the bridge speed cap applies to that stretch only and not to the whole leg. The new
/// points lie on the original legs, so navigability is unchanged.
std::vector<NedPoint> split_at_bridge_zones(const Chart& chart, const std::vector<NedPoint>& pts,
                                            double zone_m) {
  if (pts.size() < 2 || zone_m <= 0.0) return pts;
  constexpr double kStep_m = 5.0;
  constexpr double kMinPiece_m = 10.0;
  std::vector<NedPoint> out{pts.front()};
  for (std::size_t i = 0; i + 1 < pts.size(); ++i) {
    const NedPoint a = pts[i], b = pts[i + 1];
    const double len = dist(a, b);
    const int n = std::max(1, static_cast<int>(std::ceil(len / kStep_m)));
    auto at = [&](double t) {
      return NedPoint{a.north_m + t * (b.north_m - a.north_m), a.east_m + t * (b.east_m - a.east_m)};
    };
    bool prev_in = chart.distance_to_bridge_m(a) <= zone_m;
    for (int k = 1; k <= n; ++k) {
      const double t = static_cast<double>(k) / n;
      const bool in = chart.distance_to_bridge_m(at(t)) <= zone_m;
      if (in != prev_in) {
        const NedPoint p = at(in ? t : static_cast<double>(k - 1) / n);  // keep the zone side inclusive
        if (dist(p, out.back()) >= kMinPiece_m && dist(p, b) >= kMinPiece_m) out.push_back(p);
      }
      prev_in = in;
    }
    out.push_back(b);
  }
  return out;
}

unsigned family_mask(unsigned families) {
  unsigned m = 0;
  if (families & 1u) m |= kViolDepth | kViolUnknownDepth;
  if (families & 2u) m |= kViolVertical | kViolUnknownVertical;
  if (families & 4u) m |= kViolHorizontal | kViolUnknownHorizontal;
  return m;
}

}  // namespace

RoutePlanner::RoutePlanner(std::shared_ptr<const Chart> chart, PlannerConfig config)
    : chart_(std::move(chart)), config_(std::move(config)), graph_(*chart_, config_.graph) {}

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
    // --- validate ------------------------------------------------------------------------------
    auto bad_geo = [](const GeoPoint& g) {
      return !std::isfinite(g.lat_deg) || !std::isfinite(g.lon_deg) || std::abs(g.lat_deg) > 90.0 ||
             std::abs(g.lon_deg) > 180.0;
    };
    if (bad_geo(req.start))
      return finish(RouteStatus::kInvalidRequest,
                    "start " + where(req.start) + " is not a valid latitude/longitude");
    if (bad_geo(req.goal))
      return finish(RouteStatus::kInvalidRequest,
                    "goal " + where(req.goal) + " is not a valid latitude/longitude");
    auto bad = [](double v, double lo, double hi) { return !std::isfinite(v) || v < lo || v > hi; };
    if (bad(req.draught_m, 1e-3, 30.0))
      return finish(RouteStatus::kInvalidRequest,
                    fmt::format("draught {} m is not in (0, 30]", req.draught_m));
    if (req.ukc_m >= 0.0 ? bad(req.ukc_m, 0.0, 10.0) : std::isnan(req.ukc_m)) {
      return finish(RouteStatus::kInvalidRequest, fmt::format("ukc {} m is not in [0, 10]", req.ukc_m));
    }
    if (bad(req.air_draught_m, 0.0, 60.0))
      return finish(RouteStatus::kInvalidRequest,
                    fmt::format("air draught {} m is not in [0, 60]", req.air_draught_m));
    if (bad(req.beam_m, 0.0, 80.0))
      return finish(RouteStatus::kInvalidRequest, fmt::format("beam {} m is not in [0, 80]", req.beam_m));
    if (bad(req.speed_m_s, 0.0, 15.0))
      return finish(RouteStatus::kInvalidRequest,
                    fmt::format("speed {} m/s is not in [0, 15]", req.speed_m_s));
    Job job;
    job.method = req.method.empty() ? config_.default_method : req.method;
    if (job.method != "graph" && job.method != "ompl" && job.method != "auto") {
      return finish(RouteStatus::kInvalidRequest, "method '" + req.method + "' is not graph, ompl or auto");
    }
    job.draught_m = req.draught_m;
    job.ukc_m = req.ukc_m >= 0.0 ? req.ukc_m : config_.default_ukc_m;
    job.air_draught_m = req.air_draught_m;
    job.beam_m = req.beam_m;
    job.speed_m_s = req.speed_m_s > 0.0 ? req.speed_m_s : config_.speed.nominal_m_s;
    job.c.min_depth_m = job.draught_m + job.ukc_m;
    job.c.allow_unknown_depth = req.allow_unknown_depth || config_.allow_unknown_depth;
    job.c.allow_unknown_clearance = req.allow_unknown_clearance || config_.allow_unknown_clearance;
    job.c.min_vertical_clearance_m =
        job.air_draught_m > 0.0 ? job.air_draught_m + config_.vertical_margin_m : 0.0;
    job.c.min_horizontal_clearance_m = job.beam_m > 0.0 ? job.beam_m + config_.horizontal_margin_m : 0.0;
    job.c_margin = job.c;
    job.c_margin.margin_m = config_.lateral_margin_m + 0.5 * job.beam_m;
    job.start = chart_->frame().to_ned(req.start);
    job.goal = chart_->frame().to_ned(req.goal);
    if (auto f = check_endpoint(*chart_, "start", req.start, job.start, job))
      return finish(f->status, f->message);
    if (auto f = check_endpoint(*chart_, "goal", req.goal, job.goal, job))
      return finish(f->status, f->message);

    std::vector<NedPoint> raw;
    // A local move (within the attachment distance) whose straight leg keeps the lateral margin
    // needs no network: the straight line is the shortest route there is.
    if ((job.method == "graph" || job.method == "auto") && dist(job.start, job.goal) <= config_.snap_max_m &&
        chart_->corridor_ok(job.start, job.goal, job.c_margin)) {
      raw = {job.start, job.goal};
      job.method = "graph";
      result.graph_length_m = dist(job.start, job.goal);
    }
    if (raw.empty() && (job.method == "graph" || job.method == "auto")) {
      // --- attach start and goal -------------------------------------------------------------
      auto attach = [&](NedPoint p, std::string& why) {
        std::vector<std::pair<std::size_t, double>> out;
        double nearest = std::numeric_limits<double>::infinity();
        for (std::size_t v :
             graph_.nearest_vertices(p, 4 * static_cast<std::size_t>(config_.snap_candidates))) {
          const double d = dist(p, graph_.vertices()[v]);
          nearest = std::min(nearest, d);
          if (d > config_.snap_max_m) break;
          if (!chart_->segment_ok(p, graph_.vertices()[v], job.c)) continue;
          out.emplace_back(v, d);
          if (out.size() >= static_cast<std::size_t>(config_.snap_candidates)) break;
        }
        if (out.empty()) {
          why = std::isfinite(nearest)
                    ? fmt::format(
                          "is not within {:.0f} m of a waterway-axis vertex reachable in a straight line "
                          "(nearest vertex {:.0f} m); try method ompl",
                          config_.snap_max_m, nearest)
                    : "cannot attach: the chart has no waterway axes; use method ompl";
        }
        return out;
      };
      std::string why_s, why_g;
      auto sources = attach(job.start, why_s);
      auto targets = attach(job.goal, why_g);
      // auto: an end that cannot attach in a straight line (harbour basin, wide river) is joined to
      // the nearest navigable graph vertex by an OMPL leg; the rest of the route stays on the graph.
      std::vector<NedPoint> ompl_head, ompl_tail;
      std::string ompl_why;
      auto ompl_attach = [&](NedPoint p, bool is_start, std::vector<NedPoint>& leg) {
        for (std::size_t v : graph_.nearest_vertices(p, 8)) {
          const NedPoint q = graph_.vertices()[v];
          if (!chart_->point_ok(q, job.c)) continue;
          const OmplOutcome o = is_start ? plan_ompl(*chart_, p, q, job.c_margin, config_.ompl)
                                         : plan_ompl(*chart_, q, p, job.c_margin, config_.ompl);
          if (!o.solved) {
            ompl_why = o.message;
            return std::vector<std::pair<std::size_t, double>>{};
          }
          leg = o.path;
          return std::vector<std::pair<std::size_t, double>>{{v, polyline_length_m(o.path)}};
        }
        ompl_why = "no navigable graph vertex near it";
        return std::vector<std::pair<std::size_t, double>>{};
      };
      if (job.method == "auto" && sources.empty()) sources = ompl_attach(job.start, true, ompl_head);
      if (job.method == "auto" && targets.empty() && !sources.empty())
        targets = ompl_attach(job.goal, false, ompl_tail);
      if ((sources.empty() || targets.empty()) && job.method == "auto") {
        job.method = "ompl";  // no hybrid possible: plan the whole route in open water
      } else if (sources.empty()) {
        return finish(RouteStatus::kNoRoute, "no route: start " + where(req.start) + " " + why_s);
      } else if (targets.empty()) {
        return finish(RouteStatus::kNoRoute, "no route: goal " + where(req.goal) + " " + why_g);
      } else {
        job.method = (ompl_head.empty() && ompl_tail.empty()) ? "graph" : "graph+ompl";
        // --- search; on failure find the smallest set of constraint families to blame ----------
        auto run = [&](unsigned relaxed) {
          const unsigned mask = ~family_mask(relaxed);
          return graph_.shortest_path(
              sources, targets, [&](const GraphEdge& e) { return (violations(e.info, job.c) & mask) == 0; });
        };
        auto path = run(0);
        if (!path) {
          std::vector<std::string> reasons;
          for (const unsigned size : {1u, 2u, 3u}) {
            for (unsigned fam = 1; fam < 8; ++fam) {
              if (static_cast<unsigned>(__builtin_popcount(fam)) != size) continue;
              auto relaxed = run(fam);
              if (!relaxed) continue;
              std::vector<const GraphEdge*> edges;
              for (std::size_t i = 1; i < relaxed->vertices.size(); ++i) {
                const std::size_t a = relaxed->vertices[i - 1], b = relaxed->vertices[i];
                const GraphEdge* best = nullptr;
                for (const auto& e : graph_.edges()) {
                  if ((e.u == a && e.v == b) || (e.u == b && e.v == a)) {
                    if (!best || e.length_m < best->length_m) best = &e;
                  }
                }
                if (best) edges.push_back(best);
              }
              const std::string text = explain(fam, edges, job);
              if (!text.empty()) reasons.push_back(text);
            }
            if (!reasons.empty()) break;
          }
          std::string msg = "no route: ";
          if (reasons.empty()) {
            msg += "start and goal are not connected by charted waterways";
          } else {
            msg += "every path " + reasons.front();
            for (std::size_t i = 1; i < reasons.size(); ++i) msg += ", or " + reasons[i];
          }
          return finish(RouteStatus::kNoRoute, msg);
        }
        result.graph_length_m = path->length_m;
        if (ompl_head.empty()) {
          raw.push_back(job.start);
        } else {
          raw.insert(raw.end(), ompl_head.begin(), ompl_head.end() - 1);
        }
        for (std::size_t v : path->vertices) raw.push_back(graph_.vertices()[v]);
        if (ompl_tail.empty()) {
          raw.push_back(job.goal);
        } else {
          raw.insert(raw.end(), ompl_tail.begin() + 1, ompl_tail.end());
        }
      }
    }
    if (raw.empty() && job.method == "ompl") {
      const OmplOutcome o = plan_ompl(*chart_, job.start, job.goal, job.c_margin, config_.ompl);
      if (!o.solved) return finish(RouteStatus::kNoRoute, "no route: " + o.message);
      raw = o.path;
    }
    result.method = job.method;

    // --- post-process ----------------------------------------------------------------------------
    std::vector<NedPoint> pts = dedupe(raw, config_.post.dedupe_m);
    pts = simplify(*chart_, pts, config_.post.simplify_tolerance_m, job.c_margin);
    pts = smooth(*chart_, pts, config_.post.smoothing_cut_m, config_.post.smoothing_passes, job.c_margin);
    pts = dedupe(pts, config_.post.dedupe_m);
    if (pts.size() == 1) pts.push_back(job.goal);

    pts = split_at_bridge_zones(*chart_, pts, config_.speed.bridge_zone_m);

    double min_depth = std::numeric_limits<double>::infinity();
    std::vector<double> leg_speed;
    for (std::size_t i = 0; i + 1 < pts.size(); ++i) {
      const SegmentInfo s = chart_->segment_info(pts[i], pts[i + 1]);
      if (violations(s, job.c) != kViolNone) {
        return finish(RouteStatus::kError,
                      fmt::format("internal: post-processed leg {} violates the request", i));
      }
      min_depth = std::min(min_depth, s.min_depth_m);
      double v = job.speed_m_s;
      const bool shallow =
          s.unknown_depth ||
          (std::isfinite(s.min_depth_m) && s.min_depth_m < config_.speed.shallow_depth_ratio * job.draught_m);
      if (shallow) v *= config_.speed.shallow_factor;
      const NedPoint mid{0.5 * (pts[i].north_m + pts[i + 1].north_m),
                         0.5 * (pts[i].east_m + pts[i + 1].east_m)};
      const bool near_bridge =
          s.under_bridge || chart_->distance_to_bridge_m(mid) <= config_.speed.bridge_zone_m;
      if (near_bridge) v = std::min(v, config_.speed.bridge_m_s);
      leg_speed.push_back(v);
    }
    for (std::size_t i = 0; i < pts.size(); ++i) {
      RouteWaypoint w;
      w.position = pts[i];
      w.geo = chart_->frame().to_geo(pts[i]);
      w.depth_m = chart_->point_info(pts[i]).depth_m;
      w.speed_m_s = leg_speed.empty() ? job.speed_m_s : leg_speed[std::min(i, leg_speed.size() - 1)];
      result.waypoints.push_back(w);
    }
    result.length_m = polyline_length_m(pts);
    result.min_depth_m = std::isfinite(min_depth) ? min_depth : kNaN;
    return finish(RouteStatus::kOk, "");
  } catch (const std::exception& e) {
    return finish(RouteStatus::kError, std::string("planner error: ") + e.what());
  }
}

}  // namespace bargepilot::planner
