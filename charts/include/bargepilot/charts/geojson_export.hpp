// GeoJSON (RFC 7946, WGS84 lon/lat) of a loaded chart, for QGIS or a browser. Every feature has
// "layer" (its object class) and its chart attributes (depths and clearances null when unknown).
// Layers drawn over the chart (a route, the planner's graph) add features with the helpers below
// (planner/route_geojson.hpp).
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "bargepilot/charts/chart.hpp"

namespace bargepilot::charts {

/// The whole chart as one FeatureCollection.
std::string chart_to_geojson(const Chart& chart);

namespace geojson {
/// The chart's features (areas, axes and bridge lines, extra features), in that order.
nlohmann::json chart_features(const Chart& chart);
/// A Feature from its geometry and properties.
nlohmann::json feature(nlohmann::json geometry, nlohmann::json properties);
/// LineString coordinates [[lon, lat], ...] of N-frame points.
nlohmann::json line_coords(const Chart& chart, const std::vector<NedPoint>& pts);
/// The value, or null when not finite (unknown depth or clearance).
nlohmann::json number_or_null(double v);
/// The FeatureCollection of `features`, serialised.
std::string collection(nlohmann::json features);
}  // namespace geojson

}  // namespace bargepilot::charts
