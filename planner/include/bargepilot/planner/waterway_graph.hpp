// The waterway graph: built once from the chart's waterway axes (Inland ENC wtwaxs), searched per
// route request with Boost Graph Library Dijkstra over the edges that satisfy the request.
//
//   * Vertices at the axis vertices (long segments are split every max_edge_length_m so that start
//     and goal attach close to where they are); vertices closer than merge_tolerance_m are merged,
//     and an axis end point within that tolerance of another axis segment splits the segment there
//     (T-junctions).
//   * Edge weight = edge length in metres (so "shortest" is shortest, not fewest hops).
//   * Each edge carries Chart::segment_info: the least charted depth (min DRVAL1 of the depth areas
//     it crosses; unknown depth flagged), and the least vertical/horizontal clearance of the bridges
//     it passes under (unknown flagged).
//   * Disconnected components are joined by the shortest straight connector that stays in charted
//     water (no land, inside coverage), at most max_connector_m long; joins() reports them.
#pragma once

#include <cstddef>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "bargepilot/charts/chart.hpp"

namespace bargepilot::planner {

struct GraphOptions {
  double merge_tolerance_m = 1.0;
  double max_edge_length_m = 100.0;
  double max_connector_m = 500.0;
};

struct GraphEdge {
  std::size_t u = 0, v = 0;
  double length_m = 0.0;
  charts::SegmentInfo info;
  bool connector = false;  ///< added to join components (not a charted axis)
};

struct GraphJoin {
  std::size_t u = 0, v = 0;
  double length_m = 0.0;
};

class WaterwayGraph {
 public:
  WaterwayGraph(const charts::Chart& chart, const GraphOptions& options);
  ~WaterwayGraph();
  WaterwayGraph(WaterwayGraph&&) noexcept;
  WaterwayGraph& operator=(WaterwayGraph&&) noexcept;

  const std::vector<NedPoint>& vertices() const { return vertices_; }
  const std::vector<GraphEdge>& edges() const { return edges_; }
  const std::vector<GraphJoin>& joins() const { return joins_; }
  /// Connected components after joining (1 for a fully connected network).
  std::size_t component_count() const { return components_; }

  /// Up to k vertices nearest to p, nearest first.
  std::vector<std::size_t> nearest_vertices(NedPoint p, std::size_t k) const;

  struct Path {
    std::vector<std::size_t> vertices;  ///< graph vertices from the chosen source to the chosen target
    double length_m = 0.0;              ///< source cost + edge lengths + target cost
  };
  /// Shortest path (BGL Dijkstra, edge weights in metres) from any source (vertex, cost of reaching
  /// it) to any target (vertex, cost of leaving it), over the edges for which edge_ok is true.
  std::optional<Path> shortest_path(const std::vector<std::pair<std::size_t, double>>& sources,
                                    const std::vector<std::pair<std::size_t, double>>& targets,
                                    const std::function<bool(const GraphEdge&)>& edge_ok) const;

 private:
  struct Index;
  std::vector<NedPoint> vertices_;
  std::vector<GraphEdge> edges_;
  std::vector<GraphJoin> joins_;
  std::size_t components_ = 0;
  std::unique_ptr<Index> index_;
};

}  // namespace bargepilot::planner
