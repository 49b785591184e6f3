// Method "ompl": the whole route from OMPL in the navigable region.
#include "bargepilot/planner/ompl_method.hpp"

#include "ompl_planner.hpp"

namespace bargepilot::planner {

RawRoute OmplMethod::solve(const PlanningContext& ctx, const RouteProblem& p) const {
  const OmplOutcome o = plan_ompl(ctx.chart, p.start, p.goal, p.c_margin, ctx.config.ompl);
  if (!o.solved) return RawRoute::failure(RouteStatus::kNoRoute, "no route: " + o.message);
  RawRoute r;
  r.method = name();
  r.points = o.path;
  return r;
}

}  // namespace bargepilot::planner
