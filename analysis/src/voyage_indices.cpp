#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "bargepilot/analysis/geometry.hpp"
#include "bargepilot/core/angles.hpp"
#include "index_series.hpp"
#include "index_stages.hpp"

namespace bargepilot::analysis {
namespace detail {
namespace {

int count_reversals(const std::vector<double>& delta, double deadband) {
  int dir = 0;
  int reversals = 0;
  double hi = kNaN, lo = kNaN, ext = kNaN;
  for (double d : delta) {
    if (!std::isfinite(d)) continue;
    if (!std::isfinite(hi)) {
      hi = lo = d;
      continue;
    }
    if (dir == 0) {
      hi = std::max(hi, d);
      lo = std::min(lo, d);
      if (hi - lo > deadband) {
        dir = (d == hi) ? 1 : -1;
        ext = d;
      }
    } else if (dir > 0) {
      if (d > ext) {
        ext = d;
      } else if (ext - d > deadband) {
        ++reversals;
        dir = -1;
        ext = d;
      }
    } else {
      if (d < ext) {
        ext = d;
      } else if (d - ext > deadband) {
        ++reversals;
        dir = 1;
        ext = d;
      }
    }
  }
  return reversals;
}

}  // namespace

void nominal_voyage(const std::vector<RoutePolyline>& routes, const IndexOptions& opt,
                    PerformanceIndices& out) {
  if (routes.empty()) {
    out.notes.push_back("no route in the record: nominal distance/time and cross-track error not computed");
    return;
  }
  const auto& first = routes.front().points;
  out.nominal_distance_m = polyline_length_m(first);
  if (opt.nominal_speed_m_s) {
    out.nominal_time_s = out.nominal_distance_m / *opt.nominal_speed_m_s;
    out.nominal_speed_source = "option";
    return;
  }
  const auto& speeds = routes.front().speeds_m_s;
  bool ok = true;
  double t = 0.0;
  for (std::size_t i = 1; ok && i < first.size(); ++i) {
    const double len =
        std::hypot(first[i].north_m - first[i - 1].north_m, first[i].east_m - first[i - 1].east_m);
    const double u = speeds[i];
    if (len == 0.0) continue;
    if (!(std::isfinite(u) && u > 0.0)) {
      ok = false;
      break;
    }
    t += len / u;
  }
  if (ok) {
    out.nominal_time_s = t;
    out.nominal_speed_source = "waypoints";
  } else {
    out.notes.push_back(
        "nominal time not computed: no nominal speed given and the route has waypoints without a "
        "positive speed");
  }
}

double voyage_window(const RunRecord& record, const std::vector<OwnShipSample>& own, const IndexOptions& opt,
                     PerformanceIndices& out) {
  double t_arrival = kNaN;
  if (opt.arrival_time_s) {
    t_arrival = *opt.arrival_time_s;
  } else {
    for (const auto& s : record.autopilot) {
      if (s.mode == AutopilotMode::kArrived && std::isfinite(s.t_s)) {
        t_arrival = s.t_s;
        break;
      }
    }
  }
  // A manoeuvring trial ends at its first "manoeuvre_done" (not an arrival): what the vessel does
  // while the run is being stopped is not part of it.
  double t_trial_done = kNaN;
  for (const auto& s : record.autopilot) {
    if (s.mode == AutopilotMode::kManoeuvreDone && std::isfinite(s.t_s)) {
      t_trial_done = s.t_s;
      break;
    }
  }
  if (!own.empty()) {
    out.t0_s = own.front().t_s;
    out.t_end_s = own.back().t_s;
    if (std::isfinite(t_trial_done) && t_trial_done >= out.t0_s) {
      out.t_end_s = std::min(t_trial_done, own.back().t_s);
    }
    if (std::isfinite(t_arrival) && t_arrival >= out.t0_s) {
      out.arrived = true;
      out.t_end_s = std::min(t_arrival, own.back().t_s);
      out.arrival_time_s = t_arrival - out.t0_s;
    }
  }
  return std::isfinite(out.t0_s) ? out.t0_s : record.reference_time_s();
}

void track_indices(const std::vector<OwnShipSample>& own, const std::vector<RoutePolyline>& routes,
                   const IndexOptions& opt, PerformanceIndices& out) {
  auto& notes = out.notes;
  std::vector<OwnShipSample> win;
  for (const auto& s : own) {
    if (s.t_s <= out.t_end_s) win.push_back(s);
  }

  if (win.empty()) return;
  out.actual_time_s = out.t_end_s - out.t0_s;
  double d = 0.0;
  for (std::size_t i = 1; i < win.size(); ++i) {
    d += std::hypot(win[i].north_m - win[i - 1].north_m, win[i].east_m - win[i - 1].east_m);
  }
  out.actual_distance_m = d;

  std::vector<double> t(win.size()), xte(win.size()), rud(win.size()), rud_deg(win.size()),
      energy(win.size());
  for (std::size_t i = 0; i < win.size(); ++i) {
    const auto& s = win[i];
    t[i] = s.t_s;
    const auto* poly = route_at(routes, s.t_s);
    xte[i] = poly ? distance_to_polyline_m({s.north_m, s.east_m}, *poly) : kNaN;
    rud[i] = s.rudder_rad;
    rud_deg[i] = std::abs(rad_to_deg(s.rudder_rad));
    energy[i] = std::pow(std::abs(s.propeller_rpm) / opt.energy_reference_rpm, 3.0);
  }
  if (!routes.empty()) {
    const Integral x = trapezoid(t, xte, opt.max_gap_s);
    note_gaps(notes, "cross-track error", x, opt.max_gap_s);
    out.cumulative_cross_track_error_m_s = x.value;
    double mx = kNaN;
    for (double v : xte) {
      if (std::isfinite(v) && !(v <= mx)) mx = v;
    }
    out.max_cross_track_error_m = mx;
  }
  const Integral ru = trapezoid(t, rud_deg, opt.max_gap_s);
  if (ru.pairs > 0) {
    out.rudder_usage_deg_s = ru.value;
    out.rudder_reversals = count_reversals(rud, opt.rudder_reversal_deadband_rad);
  } else {
    notes.push_back("rudder usage not computed: no finite actual rudder angle in VESSEL_STATE");
  }
  const Integral en = trapezoid(t, energy, opt.max_gap_s);
  if (en.pairs > 0) {
    out.propulsion_energy_proxy_s = en.value;
  } else {
    notes.push_back("propulsion energy proxy not computed: no finite propeller speed in VESSEL_STATE");
  }
}

void heading_error_indices(const RunRecord& record, const std::vector<OwnShipSample>& own,
                           const IndexOptions& opt, PerformanceIndices& out) {
  auto& notes = out.notes;
  std::vector<double> t, e;
  for (const auto& s : record.autopilot) {
    if (!std::isfinite(s.t_s)) continue;
    if (!t.empty() && s.t_s <= t.back()) continue;
    if (std::isfinite(out.t_end_s) && s.t_s > out.t_end_s) break;
    double err = kNaN;
    const bool steering = s.mode == AutopilotMode::kTrack || s.mode == AutopilotMode::kColav;
    if (steering && std::isfinite(s.heading_ref_rad) && s.t_s >= out.t0_s) {
      auto o = own_at(own, s.t_s, opt.max_gap_s, kNaN, kNaN);
      if (o && std::isfinite(o->heading_rad)) {
        err = std::abs(rad_to_deg(angle_diff(o->heading_rad, s.heading_ref_rad)));
      }
    }
    t.push_back(s.t_s);
    e.push_back(err);
  }
  const Integral h = trapezoid(t, e, opt.max_gap_s);
  note_gaps(notes, "heading error", h, opt.max_gap_s);
  if (h.pairs > 0) {
    out.cumulative_heading_error_deg_s = h.value;
    out.heading_error_time_s = h.duration_s;
  } else {
    notes.push_back(
        "heading error not computed: no consecutive AUTOPILOT_STATUS samples in mode track/colav with "
        "a heading reference and an own-ship heading");
  }
}

}  // namespace detail

std::vector<double> route_distance_series(const RunRecord& record) {
  const auto routes = detail::route_polylines(record);
  std::vector<double> out;
  out.reserve(record.own.size());
  for (const auto& s : record.own) {
    const auto* poly = detail::route_at(routes, s.t_s);
    out.push_back(poly && detail::finite_pos(s.north_m, s.east_m)
                      ? distance_to_polyline_m({s.north_m, s.east_m}, *poly)
                      : kNaN);
  }
  return out;
}

}  // namespace bargepilot::analysis
