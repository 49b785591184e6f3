// Method "auto": the graph method, except that an end which cannot attach to the graph in a straight
// line (a harbour basin, a wide river) is joined to the nearest navigable graph vertex by an OMPL leg
// (the result's method is then "graph+ompl"); if even that fails, the whole route is planned by the
// OMPL method.
#pragma once

#include "bargepilot/planner/route_method.hpp"

namespace bargepilot::planner {

class AutoMethod final : public RouteMethod {
 public:
  const char* name() const override { return "auto"; }
  RawRoute solve(const PlanningContext& ctx, const RouteProblem& problem) const override;
};

}  // namespace bargepilot::planner
