// The chart as GeoJSON.
#include "bargepilot/charts/geojson_export.hpp"

#include <cmath>
#include <nlohmann/json.hpp>

namespace bargepilot::charts {

namespace geojson {
using nlohmann::json;

json number_or_null(double v) { return std::isfinite(v) ? json(v) : json(nullptr); }

namespace {
json coord(const Chart& chart, NedPoint p) {
  const GeoPoint g = chart.frame().to_geo(p);
  return json::array({g.lon_deg, g.lat_deg});
}

}  // namespace

json line_coords(const Chart& chart, const std::vector<NedPoint>& pts) {
  json a = json::array();
  for (const auto& p : pts) a.push_back(coord(chart, p));
  return a;
}

namespace {
json polygon_coords(const Chart& chart, const ChartPolygon& poly) {
  json rings = json::array();
  for (const auto& ring : poly.rings) {
    json r = line_coords(chart, ring);
    if (!ring.empty()) r.push_back(coord(chart, ring.front()));  // GeoJSON rings are closed
    rings.push_back(std::move(r));
  }
  return rings;
}
}  // namespace

json feature(json geometry, json properties) {
  return json{{"type", "Feature"}, {"geometry", std::move(geometry)}, {"properties", std::move(properties)}};
}

json chart_features(const Chart& chart) {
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
  return features;
}

std::string collection(json features) {
  return json{{"type", "FeatureCollection"}, {"features", std::move(features)}}.dump();
}

}  // namespace geojson

std::string chart_to_geojson(const Chart& chart) {
  return geojson::collection(geojson::chart_features(chart));
}

}  // namespace bargepilot::charts
