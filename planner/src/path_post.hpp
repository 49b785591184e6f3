// Private: route post-processing shared by the graph and OMPL methods.
#pragma once

#include <vector>

#include "bargepilot/charts/chart.hpp"
#include "bargepilot/planner/route_planner.hpp"

namespace bargepilot::planner {

/// Removes consecutive points closer than tol_m (keeps the first and the last point).
std::vector<NedPoint> dedupe(const std::vector<NedPoint>& pts, double tol_m);

/// Douglas-Peucker: a span is replaced by its chord only if every point deviates less than tol_m AND
/// the chord's corridor is navigable under c (c.margin_m included); otherwise it is split.
std::vector<NedPoint> simplify(const charts::Chart& chart, const std::vector<NedPoint>& pts, double tol_m,
                               const charts::NavConstraints& c);

/// Cuts corners back by up to cut_m along each leg (halved each pass) where the cut leg's corridor
/// is navigable under c.
std::vector<NedPoint> smooth(const charts::Chart& chart, const std::vector<NedPoint>& pts, double cut_m,
                             int passes, const charts::NavConstraints& c);

/// Inserts waypoints where a leg enters and leaves the zone within zone_m of a bridge (sampled every
/// 5 m), so the bridge speed cap applies to that stretch only and not to the whole leg. The new
/// points lie on the original legs, so navigability is unchanged.
std::vector<NedPoint> split_at_bridge_zones(const charts::Chart& chart, const std::vector<NedPoint>& pts,
                                            double zone_m);

double polyline_length_m(const std::vector<NedPoint>& pts);

}  // namespace bargepilot::planner
