// A route and the waterway graph over the chart, as GeoJSON.
#include "bargepilot/planner/route_geojson.hpp"

#include "bargepilot/charts/geojson_export.hpp"

namespace bargepilot::planner {

using charts::geojson::feature;
using charts::geojson::line_coords;
using charts::geojson::number_or_null;
using nlohmann::json;

std::string route_to_geojson(const charts::Chart& chart, const RouteResult* route,
                             const WaterwayGraph* graph) {
  json features = charts::geojson::chart_features(chart);
  if (graph) {
    for (const auto& e : graph->edges()) {
      json props{{"layer", "graph_edge"},
                 {"length_m", e.length_m},
                 {"connector", e.connector},
                 {"min_depth_m", number_or_null(e.info.min_depth_m)},
                 {"unknown_depth", e.info.unknown_depth},
                 {"min_vertical_clearance_m", number_or_null(e.info.min_vertical_clearance_m)}};
      features.push_back(
          feature({{"type", "LineString"},
                   {"coordinates", line_coords(chart, {graph->vertices()[e.u], graph->vertices()[e.v]})}},
                  props));
    }
  }
  if (route && route->status == RouteStatus::kOk) {
    std::vector<NedPoint> pts;
    for (const auto& w : route->waypoints) pts.push_back(w.position);
    features.push_back(feature({{"type", "LineString"}, {"coordinates", line_coords(chart, pts)}},
                               {{"layer", "route"},
                                {"method", route->method},
                                {"length_m", route->length_m},
                                {"min_depth_m", number_or_null(route->min_depth_m)}}));
    for (std::size_t i = 0; i < route->waypoints.size(); ++i) {
      const auto& w = route->waypoints[i];
      features.push_back(
          feature({{"type", "Point"}, {"coordinates", json::array({w.geo.lon_deg, w.geo.lat_deg})}},
                  {{"layer", "waypoint"},
                   {"index", i},
                   {"depth_m", number_or_null(w.depth_m)},
                   {"speed_mps", w.speed_m_s}}));
    }
  }
  return charts::geojson::collection(std::move(features));
}

}  // namespace bargepilot::planner
