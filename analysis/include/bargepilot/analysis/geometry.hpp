// Plane geometry in the N frame used by the indices: polylines, point-to-route distance, and the
// closest approach of two points moving linearly over one interval.
#pragma once

#include <span>
#include <vector>

#include "bargepilot/core/frames.hpp"

namespace bargepilot::analysis {

/// Length of the polyline through `points` [m] (0 for fewer than two points).
double polyline_length_m(std::span<const NedPoint> points);

/// Distance from p to segment a-b [m]; a degenerate segment (a == b) is a point.
double distance_to_segment_m(NedPoint p, NedPoint a, NedPoint b);

/// Unsigned distance from p to the nearest point of the polyline [m]: the paper's CXTE integrand
/// (../shared/reference/autobargesim-paper.tex §4.2, "points of the desired path at the closest distance"),
/// not the toolbox's distance to the active segment's infinite line. One point = distance to that point. NaN
/// for an empty polyline.
double distance_to_polyline_m(NedPoint p, std::span<const NedPoint> polyline);

/// Minimum of |d0 + (d1 - d0) s| for s in [0, 1]: the closest approach over an interval in which a
/// relative position moves linearly from d0 to d1. Returns the distance [m] and s.
struct SegmentMinimum {
  double distance_m;
  double s;
};
SegmentMinimum min_distance_on_interval(NedPoint d0, NedPoint d1);

}  // namespace bargepilot::analysis
