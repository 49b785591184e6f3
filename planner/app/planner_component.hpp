// PlannerComponent: charts and routes on LCM (the body of bargepilot-planner). It loads its charts
// and builds the waterway graph when constructed, then answers every ROUTE_REQUEST with a ROUTE
// (status ok, or the reason there is none). A bad request gets an answer and the component keeps
// serving; a planner failure never reaches the autopilot except as a route with an error status.
//
// How a host drives it (the component never blocks, never handles LCM itself, holds no global):
//   PlannerComponent planner(lcm, url, cfg, mono, wall);   // loads the charts
//   planner.start();
//   while (!stop) { lcm.handleTimeout(wait_ms); wait_ms = planner.step(); }   // = planner.run(stop)
//   planner.finish();
// Requests are answered inside the LCM handler, on the thread that handles the LCM; step() only
// keeps the heartbeat going. The planner is not part of the lockstep protocol: a route is answered
// whenever its request is handled, so a lockstep host handles the request before the next tick.
#pragma once

#include <functional>
#include <lcm/lcm-cpp.hpp>
#include <memory>
#include <string>

#include "bargepilot/core/clock.hpp"
#include "bargepilot/planner/route_planner.hpp"
#include "bargepilot/route_request_t.hpp"
#include "bargepilot/runtime/heartbeat.hpp"
#include "bargepilot/runtime/lcm_node.hpp"
#include "bargepilot/runtime/scheduler.hpp"

namespace bargepilot::planner_app {

class PlannerComponent {
 public:
  /// `lcm` (opened on `lcm_url`, which is only reported), `mono` and `wall` must outlive the
  /// component; `wall` stamps the routes. Throws when a chart cannot be loaded.
  PlannerComponent(lcm::LCM& lcm, const std::string& lcm_url, const planner::PlannerConfig& cfg,
                   const MonotonicClock& mono, const Clock& wall);

  LcmNode& node() { return node_; }
  const Clock& clock() const { return wall_; }
  const planner::RoutePlanner& planner() const { return *planner_; }

  /// Announces readiness (heartbeat "running": charts loaded and subscribed).
  void start();
  /// Keeps the heartbeat; returns how long the host may wait for input [ms].
  int step();
  std::int64_t answered() const { return answered_; }

  /// The process loop: start(), then handle input and step() until stop_requested(), then finish().
  void run(const std::function<bool()>& stop_requested);
  void finish();

 private:
  void on_request(const route_request_t& q);

  const Clock& wall_;
  LcmNode node_;
  HeartbeatPublisher heartbeat_;
  std::unique_ptr<const planner::RoutePlanner> planner_;
  std::int64_t seq_ = 0, answered_ = 0, failed_ = 0;
  std::string last_detail_;
};

}  // namespace bargepilot::planner_app
