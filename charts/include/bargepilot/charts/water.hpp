// What the world knows about the water at a point: the seam between the chart (bargepilot_charts),
// the plant (depth under the hull) and collision avoidance (grounding cost). This header and its
// library (bargepilot_water) need no GDAL: the plant and the autopilot link it alone, the
// chart-backed implementation (charts::Chart) lives in bargepilot_charts, and tests may supply
// simple ones. Namespace bargepilot: the water vocabulary every component shares.
#pragma once

#include <limits>

#include "bargepilot/core/frames.hpp"

namespace bargepilot {

class WaterModel {
 public:
  virtual ~WaterModel() = default;

  /// Least water depth at p [m] (charted depth, or the scenario's constant depth); NaN if unknown,
  /// +inf in open water.
  virtual double depth_m(NedPoint p) const = 0;

  /// True if p is water (not land, not outside the charted area) at least `min_depth_m` deep.
  virtual bool is_navigable(NedPoint p, double min_depth_m) const = 0;

  /// True if the straight segment a->b stays navigable for `min_depth_m` (land and shallows).
  /// The default samples the segment every `step_m`; chart implementations may do better.
  virtual bool segment_navigable(NedPoint a, NedPoint b, double min_depth_m, double step_m = 5.0) const;

  /// True only for water in which nothing can ground a vessel and nothing limits it laterally
  /// (OpenWater): users may skip their grounding predictions, and SB-MPC keeps course-offset
  /// behaviours instead of lateral offsets of the route.
  virtual bool is_open() const { return false; }
};

/// Open water: infinitely deep and navigable everywhere (no chart, no constant depth). What a
/// component sails in when it is given no chart.
class OpenWater final : public WaterModel {
 public:
  double depth_m(NedPoint) const override { return std::numeric_limits<double>::infinity(); }
  bool is_navigable(NedPoint, double) const override { return true; }
  bool segment_navigable(NedPoint, NedPoint, double, double = 5.0) const override { return true; }
  bool is_open() const override { return true; }
};

/// One shared OpenWater (it has no state), for defaults that must outlive their users.
const OpenWater& open_water();

/// Water of one constant depth everywhere (no chart).
class ConstantDepthWater final : public WaterModel {
 public:
  explicit ConstantDepthWater(double depth_m) : depth_m_(depth_m) {}
  double depth_m(NedPoint) const override { return depth_m_; }
  bool is_navigable(NedPoint, double min_depth_m) const override { return depth_m_ >= min_depth_m; }

 private:
  double depth_m_;
};

}  // namespace bargepilot
