// Private: the OMPL open-water method.
#pragma once

#include <string>
#include <vector>

#include "bargepilot/charts/chart.hpp"
#include "bargepilot/planner/route_planner.hpp"

namespace bargepilot::planner {

struct OmplOutcome {
  bool solved = false;
  std::vector<NedPoint> path;  ///< start .. goal, shortcut and smoothed
  std::string message;         ///< why not solved
};

/// Plans from start to goal in the region where Chart::point_ok/corridor_ok hold under c (c.margin_m
/// erodes the navigable region). 2-D (north, east) state space with a path-length objective:
/// position-only planning keeps clear of the Dubins-space aborts (../shared/reference/nlopt_ompl.md §2); the
/// path is smoothed afterwards instead. Never throws.
OmplOutcome plan_ompl(const charts::Chart& chart, NedPoint start, NedPoint goal,
                      const charts::NavConstraints& c, const OmplOptions& options);

}  // namespace bargepilot::planner
