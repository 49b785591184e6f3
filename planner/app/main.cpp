// bargepilot-planner: loads its charts at start and answers every ROUTE_REQUEST with a ROUTE
// (status ok, or the reason there is none). A bad request gets an answer and the process keeps
// serving; a planner failure never reaches the autopilot except as a route with an error status.
#include <spdlog/spdlog.h>

#include <cmath>
#include <iostream>

#include "bargepilot/core/channels.hpp"
#include "bargepilot/core/config.hpp"
#include "bargepilot/core/heartbeat.hpp"
#include "bargepilot/core/lcm_node.hpp"
#include "bargepilot/core/process_main.hpp"
#include "bargepilot/planner/route_planner.hpp"

namespace bp = bargepilot;
using bargepilot::route_request_t;
using bargepilot::route_t;
using bargepilot::waypoint_t;

namespace {

constexpr const char* kInterface =
    "bargepilot-planner\n"
    "  subscribes  ROUTE_REQUEST (route_request_t)\n"
    "  publishes   ROUTE (route_t, one answer per request, same request_id), HEARTBEAT (heartbeat_t, 1 Hz)\n";

bp::planner::RouteRequest to_request(const route_request_t& m) {
  bp::planner::RouteRequest r;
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

route_t to_message(const bp::planner::RouteResult& res, std::int64_t request_id, bp::Micros utime,
                   std::int64_t seq) {
  route_t m;
  m.utime = utime;
  m.seq = seq;
  m.request_id = request_id;
  m.status = bp::planner::to_string(res.status);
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

int main(int argc, char** argv) {
  return bp::run_process(
      argc, argv, "planner", "bargepilot-planner: charts and routes",
      [](const bp::ProcessOptions& opts) -> int {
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
        bp::WallClock wall;
        bp::LcmNode node(opts.lcm_url, "planner");
        bp::apply_fault_options(opts, node, wall);
        bp::HeartbeatPublisher heartbeat(node, wall, "planner");
        heartbeat.update("starting", "loading charts", true);

        const double t0 = bp::monotonic_s();
        const bp::planner::RoutePlanner planner(bp::planner::load_configured_chart(cfg), cfg);
        spdlog::info("charts loaded and graph built in {:.2f} s: {} cells, {} graph vertices",
                     bp::monotonic_s() - t0, planner.chart().cells().size(),
                     planner.graph().vertices().size());

        std::int64_t seq = 0, answered = 0, failed = 0;
        std::string last_detail = fmt::format("{} cells loaded", planner.chart().cells().size());
        node.subscribe<route_request_t>(bp::channels::kRouteRequest, [&](const route_request_t& q) {
          bp::planner::RouteResult res;
          try {
            res = planner.plan(to_request(q));
          } catch (const std::exception& e) {  // the library returns statuses; this is a last line of defence
            res.status = bp::planner::RouteStatus::kError;
            res.error = e.what();
          }
          const route_t m = to_message(res, q.request_id, wall.now_us(), seq++);
          node.publish(bp::channels::kRoute, m);
          ++answered;
          if (res.status != bp::planner::RouteStatus::kOk) ++failed;
          last_detail =
              fmt::format("{} requests answered ({} without route); last: {} {}", answered, failed, m.status,
                          res.status == bp::planner::RouteStatus::kOk
                              ? fmt::format("{:.0f} m in {:.1f} ms", res.length_m, res.planning_time_ms)
                              : res.error);
          spdlog::info("request {}: {}", q.request_id, last_detail);
        });

        heartbeat.update("running", last_detail, true);  // charts loaded and subscribed: ready now
        while (!bp::stop_requested()) {
          node.handle_for(50);
          heartbeat.update("running", last_detail);
        }
        heartbeat.update("stopping", last_detail, true);
        return 0;
      });
}
