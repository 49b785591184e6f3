// The record as the index stages read it (private to analysis/src): validated, time-ordered own and
// target series, their interpolation, the routes in force, hull outlines, the trapezoid integral
// with its gap rule, and the walk of own ship vs one target over the merged time grid.
#pragma once

#include <algorithm>
#include <cstddef>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "bargepilot/analysis/performance_indices.hpp"
#include "bargepilot/analysis/run_record.hpp"
#include "bargepilot/core/frames.hpp"
#include "bargepilot/marine/hull_geometry.hpp"

namespace bargepilot::analysis::detail {

constexpr double kInf = std::numeric_limits<double>::infinity();

bool finite_pos(double n, double e);

// Kinematic state of a vessel at one instant (interpolated).
struct Kin {
  NedPoint p;
  double heading_rad;
  double course_rad;
  double speed_m_s;
  double length_m;
  double beam_m;
};

// Own-ship states with a finite time and position, in strictly increasing time.
std::vector<OwnShipSample> valid_own(const RunRecord& r);
std::vector<TargetSample> valid_target(const TargetTrack& tr);

// Linear interpolation inside [first, last]; none across an interval longer than max_gap_s.
std::optional<Kin> own_at(const std::vector<OwnShipSample>& own, double t, double max_gap_s, double length_m,
                          double beam_m);
std::optional<Kin> target_at(const std::vector<TargetSample>& v, double t, double max_gap_s);

std::optional<marine::HullOutline> hull_of(const Kin& k);

// Target position relative to own ship.
NedPoint rel(const Kin& own, const Kin& tgt);
Kin lerp_kin(const Kin& a, const Kin& b, double s);
// Hull clearance, or none if a hull's size is unknown.
std::optional<double> clearance(const Kin& own, const Kin& tgt);

// Routes with at least one finite waypoint, as polylines, in time order.
struct RoutePolyline {
  double t_s;
  std::vector<NedPoint> points;
  std::vector<double> speeds_m_s;  // planned speed towards each point
};
std::vector<RoutePolyline> route_polylines(const RunRecord& r);

// The route in force at t: the last received at or before t, else the first one.
const std::vector<NedPoint>* route_at(const std::vector<RoutePolyline>& routes, double t);

// Trapezoid rule over consecutive finite pairs, skipping intervals longer than max_gap_s.
struct Integral {
  double value = 0.0;
  double duration_s = 0.0;
  int pairs = 0;
  int gaps = 0;
  double gap_s = 0.0;
};
Integral trapezoid(const std::vector<double>& t, const std::vector<double>& v, double max_gap_s);
void note_gaps(std::vector<std::string>& notes, const char* what, const Integral& in, double max_gap_s);

// Walks own ship vs one target over the merged time grid. For each grid time where both are
// known calls point(t, own, tgt); for each grid interval where both are known at both ends, calls
// seg(ta, tb, own_a, tgt_a, own_b, tgt_b).
template <typename SegFn, typename PointFn>
void walk_pair(const std::vector<OwnShipSample>& own, const std::vector<TargetSample>& tgt,
               const IndexOptions& opt, PointFn&& point, SegFn&& seg) {
  if (own.empty() || tgt.empty()) return;
  const double lo = std::max(own.front().t_s, tgt.front().t_s);
  const double hi = std::min(own.back().t_s, tgt.back().t_s);
  if (lo > hi) return;
  std::vector<double> grid;
  grid.reserve(own.size() + tgt.size());
  for (const auto& s : own) {
    if (s.t_s >= lo && s.t_s <= hi) grid.push_back(s.t_s);
  }
  for (const auto& s : tgt) {
    if (s.t_s >= lo && s.t_s <= hi) grid.push_back(s.t_s);
  }
  std::sort(grid.begin(), grid.end());
  grid.erase(std::unique(grid.begin(), grid.end()), grid.end());
  std::optional<Kin> prev_own, prev_tgt;
  double prev_t = kNaN;
  for (double t : grid) {
    auto o = own_at(own, t, opt.max_gap_s, opt.own_length_m, opt.own_beam_m);
    auto g = target_at(tgt, t, opt.target_max_gap_s);
    if (o && g) {
      point(t, *o, *g);
      if (prev_own && prev_tgt) seg(prev_t, t, *prev_own, *prev_tgt, *o, *g);
    }
    prev_own = o;
    prev_tgt = g;
    prev_t = t;
  }
}

}  // namespace bargepilot::analysis::detail
