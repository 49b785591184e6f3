// Method "ompl": OMPL's optimising planner (RRT*, Informed RRT*, PRM* or BIT*, planner.ompl) in the
// navigable region (water minus land minus too shallow, bridges that are too low, eroded by the
// lateral margin + half beam), path-length objective within the time budget, then shortcut and
// smoothed (ompl_planner.hpp). Sampling-based: the route differs from run to run.
#pragma once

#include "bargepilot/planner/route_method.hpp"

namespace bargepilot::planner {

class OmplMethod final : public RouteMethod {
 public:
  const char* name() const override { return "ompl"; }
  RawRoute solve(const PlanningContext& ctx, const RouteProblem& problem) const override;
};

}  // namespace bargepilot::planner
