// Method "auto": the graph with OMPL legs at ends that cannot attach straight, else all OMPL.
#include "bargepilot/planner/auto_method.hpp"

#include "bargepilot/planner/ompl_method.hpp"
#include "graph_search.hpp"
#include "ompl_planner.hpp"
#include "path_post.hpp"

namespace bargepilot::planner {

namespace {

/// Joins p to the nearest navigable graph vertex (of the 8 nearest) by an OMPL leg, written into
/// `leg` in travel order (p first when p is the start). Empty when OMPL finds no leg to it.
Attachments attach_by_ompl(const PlanningContext& ctx, const RouteProblem& prob, NedPoint p, bool is_start,
                           std::vector<NedPoint>& leg) {
  for (std::size_t v : ctx.graph.nearest_vertices(p, 8)) {
    const NedPoint q = ctx.graph.vertices()[v];
    if (!ctx.chart.point_ok(q, prob.c)) continue;
    const OmplOutcome o = is_start ? plan_ompl(ctx.chart, p, q, prob.c_margin, ctx.config.ompl)
                                   : plan_ompl(ctx.chart, q, p, prob.c_margin, ctx.config.ompl);
    if (!o.solved) return {};
    leg = o.path;
    return {{v, polyline_length_m(o.path)}};
  }
  return {};
}

}  // namespace

RawRoute AutoMethod::solve(const PlanningContext& ctx, const RouteProblem& p) const {
  if (auto local = straight_local_move(ctx, p)) return *local;
  std::string why_s, why_g;  // not reported: an end that cannot attach straight gets an OMPL leg
  Attachments sources = attach_straight(ctx, p.start, p.c, why_s);
  Attachments targets = attach_straight(ctx, p.goal, p.c, why_g);
  std::vector<NedPoint> head, tail;
  if (sources.empty()) sources = attach_by_ompl(ctx, p, p.start, true, head);
  if (targets.empty() && !sources.empty()) targets = attach_by_ompl(ctx, p, p.goal, false, tail);
  // No hybrid possible: plan the whole route in open water.
  if (sources.empty() || targets.empty()) return OmplMethod{}.solve(ctx, p);
  return search_graph(ctx, p, sources, targets, head, tail);
}

}  // namespace bargepilot::planner
