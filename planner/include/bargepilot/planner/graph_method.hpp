// Method "graph" (the default): the shortest route on the waterway graph (waterway_graph.hpp) under
// the request's depth (draught + UKC), vertical (air draught + margin) and horizontal (beam + margin)
// constraints. Start and goal attach by straight connectors to the nearest feasible vertices (up to
// snap_candidates within snap_max_m); a local move within snap_max_m whose straight leg keeps the
// lateral margin needs no network. When no path satisfies the request, the smallest set of
// constraint families (depth, vertical, horizontal clearance) whose relaxation finds one is named.
#pragma once

#include "bargepilot/planner/route_method.hpp"

namespace bargepilot::planner {

class GraphMethod final : public RouteMethod {
 public:
  const char* name() const override { return "graph"; }
  RawRoute solve(const PlanningContext& ctx, const RouteProblem& problem) const override;
};

}  // namespace bargepilot::planner
