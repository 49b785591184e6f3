#include "planner_component.hpp"

#include <spdlog/spdlog.h>

#include <cmath>

#include "bargepilot/messages/channels.hpp"
#include "bargepilot/route_t.hpp"
#include "bargepilot/runtime/component_loop.hpp"

namespace bargepilot::planner_app {

namespace {

// Input is handled in slices of this length [ms] between heartbeats.
constexpr int kWaitMs = 50;

planner::RouteRequest to_request(const route_request_t& m) {
  planner::RouteRequest r;
  r.start = {m.start_lat_deg, m.start_lon_deg};
  r.goal = {m.goal_lat_deg, m.goal_lon_deg};
  r.draught_m = m.draught_m;
  r.ukc_m = m.ukc_m;
  r.air_draught_m = m.air_draught_m;
  r.beam_m = m.beam_m;
  r.speed_m_s = m.speed_m_s;
  r.method = m.method;
  // OR'ed with the process-wide planner.allow_unknown_* switches by the planner library.
  r.allow_unknown_depth = m.allow_unknown_depth;
  r.allow_unknown_clearance = m.allow_unknown_clearance;
  return r;
}

route_t to_message(const planner::RouteResult& res, std::int64_t request_id, Micros utime, std::int64_t seq) {
  route_t m;
  m.utime = utime;
  m.seq = seq;
  m.request_id = request_id;
  m.status = planner::to_string(res.status);
  m.error = res.error;
  m.length_m = std::isfinite(res.length_m) ? res.length_m : 0.0;
  m.min_depth_m = res.min_depth_m;
  for (std::size_t i = 0; i < res.waypoints.size(); ++i) {
    const auto& w = res.waypoints[i];
    waypoint_t o;
    o.north_m = w.position.north_m;
    o.east_m = w.position.east_m;
    o.lat_deg = w.geo.lat_deg;
    o.lon_deg = w.geo.lon_deg;
    o.charted_depth_m = w.depth_m;
    // The library gives the speed of the leg starting at a waypoint; the contract carries the
    // speed towards it, i.e. of the leg ending there.
    o.speed_m_s = res.waypoints[i == 0 ? 0 : i - 1].speed_m_s;
    m.waypoints.push_back(o);
  }
  m.num_waypoints = static_cast<std::int32_t>(m.waypoints.size());
  return m;
}

}  // namespace

PlannerComponent::PlannerComponent(lcm::LCM& lcm, const std::string& lcm_url,
                                   const planner::PlannerConfig& cfg, const MonotonicClock& mono,
                                   const Clock& wall)
    : wall_(wall), node_(lcm, lcm_url, "planner"), heartbeat_(node_, wall, "planner") {
  heartbeat_.update("starting", "loading charts", true);
  const double t0 = mono.now_s();
  planner_ = std::make_unique<const planner::RoutePlanner>(charts::load_configured_chart(cfg.chart), cfg);
  spdlog::info("charts loaded and graph built in {:.2f} s: {} cells, {} graph vertices", mono.now_s() - t0,
               planner_->chart().cells().size(), planner_->graph().vertices().size());
  last_detail_ = fmt::format("{} cells loaded", planner_->chart().cells().size());
  node_.subscribe<route_request_t>(channels::kRouteRequest,
                                   [this](const route_request_t& q) { on_request(q); });
}

void PlannerComponent::on_request(const route_request_t& q) {
  planner::RouteResult res;
  try {
    res = planner_->plan(to_request(q));
  } catch (const std::exception& e) {  // the library returns statuses; this is a last line of defence
    res.status = planner::RouteStatus::kError;
    res.error = e.what();
  }
  const route_t m = to_message(res, q.request_id, wall_.now_us(), seq_++);
  node_.publish(channels::kRoute, m);
  ++answered_;
  if (res.status != planner::RouteStatus::kOk) ++failed_;
  last_detail_ =
      fmt::format("{} requests answered ({} without route); last: {} {}", answered_, failed_, m.status,
                  res.status == planner::RouteStatus::kOk
                      ? fmt::format("{:.0f} m in {:.1f} ms", res.length_m, res.planning_time_ms)
                      : res.error);
  spdlog::info("request {}: {}", q.request_id, last_detail_);
}

void PlannerComponent::start() { heartbeat_.update("running", last_detail_, true); }

int PlannerComponent::step() {
  heartbeat_.update("running", last_detail_);
  return kWaitMs;
}

void PlannerComponent::run(const std::function<bool()>& stop_requested) {
  start();
  run_component_loop(
      node_, [this] { return step(); }, stop_requested);
  finish();
}

void PlannerComponent::finish() { heartbeat_.update("stopping", last_detail_, true); }

}  // namespace bargepilot::planner_app
