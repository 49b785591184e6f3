// GeoJSON of a chart (charts/geojson_export.hpp) with a planned route and the waterway graph drawn
// over it: the route as layer "route", its waypoints as "waypoint", graph edges as "graph_edge".
#pragma once

#include <string>

#include "bargepilot/charts/chart.hpp"
#include "bargepilot/planner/route_planner.hpp"
#include "bargepilot/planner/waterway_graph.hpp"

namespace bargepilot::planner {

std::string route_to_geojson(const charts::Chart& chart, const RouteResult* route = nullptr,
                             const WaterwayGraph* graph = nullptr);

}  // namespace bargepilot::planner
