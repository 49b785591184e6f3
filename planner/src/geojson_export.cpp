#include "bargepilot/planner/geojson_export.hpp"

#include <cmath>
#include <nlohmann/json.hpp>

namespace bargepilot::planner {

namespace {
using nlohmann::json;

json number_or_null(double v) { return std::isfinite(v) ? json(v) : json(nullptr); }

json coord(const Chart& chart, NedPoint p) {
  const GeoPoint g = chart.frame().to_geo(p);
  return json::array({g.lon_deg, g.lat_deg});
}

json line_coords(const Chart& chart, const std::vector<NedPoint>& pts) {
  json a = json::array();
  for (const auto& p : pts) a.push_back(coord(chart, p));
  return a;
}

json polygon_coords(const Chart& chart, const ChartPolygon& poly) {
  json rings = json::array();
  for (const auto& ring : poly.rings) {
    json r = line_coords(chart, ring);
    if (!ring.empty()) r.push_back(coord(chart, ring.front()));  // GeoJSON rings are closed
    rings.push_back(std::move(r));
  }
  return rings;
}

json feature(json geometry, json properties) {
  return json{{"type", "Feature"}, {"geometry", std::move(geometry)}, {"properties", std::move(properties)}};
}
}  // namespace

std::string chart_to_geojson(const Chart& chart, const RouteResult* route, const WaterwayGraph* graph) {
  json features = json::array();
  for (const auto& a : chart.areas()) {
    json props{{"layer", a.object_class}, {"kind", to_string(a.kind)}, {"cell", a.cell}};
    if (!a.name.empty()) props["OBJNAM"] = a.name;
    if (a.kind == AreaKind::kDepth || a.kind == AreaKind::kDredged) {
      props["DRVAL1"] = number_or_null(a.drval1_m);
      props["DRVAL2"] = number_or_null(a.drval2_m);
    }
    if (a.kind == AreaKind::kBridge) {
      props["VERCLR"] = number_or_null(a.vertical_clearance_m);
      props["HORCLR"] = number_or_null(a.horizontal_clearance_m);
    }
    features.push_back(
        feature({{"type", "Polygon"}, {"coordinates", polygon_coords(chart, a.polygon)}}, props));
  }
  for (const auto* lines : {&chart.axes(), &chart.bridge_lines()}) {
    for (const auto& l : *lines) {
      json props{{"layer", l.object_class}, {"cell", l.cell}};
      if (!l.name.empty()) props["OBJNAM"] = l.name;
      if (lines == &chart.bridge_lines()) {
        props["VERCLR"] = number_or_null(l.vertical_clearance_m);
        props["HORCLR"] = number_or_null(l.horizontal_clearance_m);
      }
      features.push_back(
          feature({{"type", "LineString"}, {"coordinates", line_coords(chart, l.points)}}, props));
    }
  }
  for (const auto& e : chart.extra_features()) {
    json props{{"layer", e.object_class}, {"cell", e.cell}};
    for (const auto& [k, v] : e.attributes) props[k] = v;
    if (e.polygon) {
      features.push_back(
          feature({{"type", "Polygon"}, {"coordinates", polygon_coords(chart, *e.polygon)}}, props));
    } else if (e.points.size() == 1) {
      features.push_back(
          feature({{"type", "Point"}, {"coordinates", coord(chart, e.points.front())}}, props));
    } else if (e.points.size() > 1) {
      features.push_back(
          feature({{"type", "LineString"}, {"coordinates", line_coords(chart, e.points)}}, props));
    }
  }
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
  return json{{"type", "FeatureCollection"}, {"features", std::move(features)}}.dump();
}

}  // namespace bargepilot::planner
