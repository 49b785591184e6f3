// A route planning method behind one interface, in OMPL's style: one object per method, chosen by
// name (`planner.method`, or a request's `method`) through make_route_method. RoutePlanner validates
// the request, resolves it into a RouteProblem, asks the method for the raw polyline start..goal,
// then post-processes it the same way for every method (path_post.hpp).
//
// Adding a method: a class deriving RouteMethod in its own header/source pair (graph_method.hpp is
// the pattern), one line in make_route_method and its name in route_method_names().
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "bargepilot/charts/chart.hpp"
#include "bargepilot/core/frames.hpp"
#include "bargepilot/planner/route_planner.hpp"
#include "bargepilot/planner/waterway_graph.hpp"

namespace bargepilot::planner {

/// One route request resolved against the configuration: what every method plans for.
struct RouteProblem {
  GeoPoint start_geo, goal_geo;  ///< as requested (for messages)
  NedPoint start, goal;
  charts::NavConstraints c;         ///< no lateral margin: graph edges and attachments
  charts::NavConstraints c_margin;  ///< with the lateral margin: OMPL and post-processing
  double draught_m = 0.0, ukc_m = 0.0, air_draught_m = 0.0, beam_m = 0.0, speed_m_s = 0.0;
};

/// What a method hands back: the raw polyline start..goal, before post-processing.
struct RawRoute {
  RouteStatus status = RouteStatus::kOk;
  std::string error;   ///< why, when status != kOk
  std::string method;  ///< what produced it: "graph", "ompl" or "graph+ompl"
  std::vector<NedPoint> points;
  double graph_length_m = 0.0;  ///< graph search: path length incl. attachments (0 otherwise)

  static RawRoute failure(RouteStatus status, std::string error) {
    RawRoute r;
    r.status = status;
    r.error = std::move(error);
    return r;
  }
};

/// What a method may use; everything outlives the call.
struct PlanningContext {
  const charts::Chart& chart;
  const WaterwayGraph& graph;
  const PlannerConfig& config;
};

class RouteMethod {
 public:
  virtual ~RouteMethod() = default;
  /// The name make_route_method knows it by.
  virtual const char* name() const = 0;
  /// The raw route for `problem` (start and goal already checked to be in water deep enough). A
  /// request the method cannot serve is a status, not an exception; may throw on internal errors
  /// (RoutePlanner::plan reports them as kError).
  virtual RawRoute solve(const PlanningContext& ctx, const RouteProblem& problem) const = 0;
};

/// The known method names: graph, ompl, auto.
const std::vector<std::string>& route_method_names();

/// The method called `name`. Throws std::invalid_argument naming `key` and the value, e.g.
/// "method 'teleport' is not a route method (graph, ompl or auto)".
std::unique_ptr<const RouteMethod> make_route_method(const std::string& name, const std::string& key);

}  // namespace bargepilot::planner
