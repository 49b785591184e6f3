// Private: the waterway-graph steps the graph and auto methods share (attachment, search,
// infeasibility diagnosis).
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "bargepilot/planner/route_method.hpp"

namespace bargepilot::planner {

/// Graph vertices an end attaches to, each with the length of its straight connector [m].
using Attachments = std::vector<std::pair<std::size_t, double>>;

/// "(lat, lon)" with 6 decimals, for messages.
std::string where(const GeoPoint& g);

/// The straight leg start-goal when it is within snap_max_m and keeps the lateral margin: the
/// shortest route there is, no network needed (method "graph").
std::optional<RawRoute> straight_local_move(const PlanningContext& ctx, const RouteProblem& p);

/// Up to snap_candidates vertices within snap_max_m reachable from p by a straight segment that
/// satisfies p's constraints (no margin); empty with `why` set when there is none.
Attachments attach_straight(const PlanningContext& ctx, NedPoint p, const charts::NavConstraints& c,
                            std::string& why);

/// Shortest graph path from the source to the target attachments, framed by the start and goal (or
/// by the OMPL legs head/tail when given: head ends at the source vertex, tail starts at the target
/// vertex). On failure, a kNoRoute naming the constraints every path violates.
RawRoute search_graph(const PlanningContext& ctx, const RouteProblem& p, const Attachments& sources,
                      const Attachments& targets, const std::vector<NedPoint>& head,
                      const std::vector<NedPoint>& tail);

}  // namespace bargepilot::planner
