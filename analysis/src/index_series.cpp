#include "index_series.hpp"

#include <fmt/format.h>

#include <cmath>

#include "bargepilot/core/angles.hpp"

namespace bargepilot::analysis::detail {
namespace {

using marine::hull_clearance_m;

double lerp(double a, double b, double s) { return a + s * (b - a); }

// Angle interpolation the short way round; NaN if either end is NaN.
double lerp_angle(double a, double b, double s) {
  if (!std::isfinite(a) || !std::isfinite(b)) return kNaN;
  return wrap_pi(a + s * angle_diff(b, a));
}

// Index of the last sample with t <= t_s in a time-ordered series, or -1.
template <typename S>
std::ptrdiff_t last_at_or_before(const std::vector<S>& v, double t_s) {
  auto it = std::upper_bound(v.begin(), v.end(), t_s, [](double t, const S& s) { return t < s.t_s; });
  return (it - v.begin()) - 1;
}

}  // namespace

bool finite_pos(double n, double e) { return std::isfinite(n) && std::isfinite(e); }

std::vector<OwnShipSample> valid_own(const RunRecord& r) {
  std::vector<OwnShipSample> out;
  out.reserve(r.own.size());
  for (const auto& s : r.own) {
    if (!std::isfinite(s.t_s) || !finite_pos(s.north_m, s.east_m)) continue;
    if (!out.empty() && s.t_s <= out.back().t_s) continue;
    out.push_back(s);
  }
  return out;
}

std::vector<TargetSample> valid_target(const TargetTrack& tr) {
  std::vector<TargetSample> out;
  out.reserve(tr.samples.size());
  for (const auto& s : tr.samples) {
    if (!std::isfinite(s.t_s) || !finite_pos(s.north_m, s.east_m)) continue;
    if (!out.empty() && s.t_s <= out.back().t_s) continue;  // repeated report of the same fix
    out.push_back(s);
  }
  return out;
}

// Linear interpolation inside [first, last]; none across an interval longer than max_gap_s.
std::optional<Kin> own_at(const std::vector<OwnShipSample>& own, double t, double max_gap_s, double length_m,
                          double beam_m) {
  if (own.empty() || t < own.front().t_s || t > own.back().t_s) return std::nullopt;
  std::ptrdiff_t i = last_at_or_before(own, t);
  const auto& a = own[static_cast<std::size_t>(i)];
  if (a.t_s == t || static_cast<std::size_t>(i) + 1 == own.size()) {
    return Kin{{a.north_m, a.east_m}, a.heading_rad, a.course_rad, a.sog_m_s, length_m, beam_m};
  }
  const auto& b = own[static_cast<std::size_t>(i) + 1];
  if (b.t_s - a.t_s > max_gap_s) return std::nullopt;
  const double s = (t - a.t_s) / (b.t_s - a.t_s);
  return Kin{{lerp(a.north_m, b.north_m, s), lerp(a.east_m, b.east_m, s)},
             lerp_angle(a.heading_rad, b.heading_rad, s),
             lerp_angle(a.course_rad, b.course_rad, s),
             lerp(a.sog_m_s, b.sog_m_s, s),
             length_m,
             beam_m};
}

std::optional<Kin> target_at(const std::vector<TargetSample>& v, double t, double max_gap_s) {
  if (v.empty() || t < v.front().t_s || t > v.back().t_s) return std::nullopt;
  std::ptrdiff_t i = last_at_or_before(v, t);
  const auto& a = v[static_cast<std::size_t>(i)];
  auto dims = [](const TargetSample& x, const TargetSample& y, double TargetSample::*f) {
    return std::isfinite(x.*f) ? x.*f : y.*f;
  };
  if (a.t_s == t || static_cast<std::size_t>(i) + 1 == v.size()) {
    return Kin{{a.north_m, a.east_m}, a.heading_rad, a.course_rad, a.sog_m_s, a.length_m, a.beam_m};
  }
  const auto& b = v[static_cast<std::size_t>(i) + 1];
  if (b.t_s - a.t_s > max_gap_s) return std::nullopt;
  const double s = (t - a.t_s) / (b.t_s - a.t_s);
  return Kin{{lerp(a.north_m, b.north_m, s), lerp(a.east_m, b.east_m, s)},
             lerp_angle(a.heading_rad, b.heading_rad, s),
             lerp_angle(a.course_rad, b.course_rad, s),
             lerp(a.sog_m_s, b.sog_m_s, s),
             dims(a, b, &TargetSample::length_m),
             dims(a, b, &TargetSample::beam_m)};
}

std::optional<marine::HullOutline> hull_of(const Kin& k) {
  const double psi = std::isfinite(k.heading_rad) ? k.heading_rad : k.course_rad;
  if (!std::isfinite(psi) || !std::isfinite(k.length_m) || !std::isfinite(k.beam_m) || k.length_m <= 0.0 ||
      k.beam_m <= 0.0) {
    return std::nullopt;
  }
  return marine::HullOutline{k.p, psi, k.length_m, k.beam_m};
}

NedPoint rel(const Kin& own, const Kin& tgt) {
  return {tgt.p.north_m - own.p.north_m, tgt.p.east_m - own.p.east_m};
}

Kin lerp_kin(const Kin& a, const Kin& b, double s) {
  return Kin{{lerp(a.p.north_m, b.p.north_m, s), lerp(a.p.east_m, b.p.east_m, s)},
             lerp_angle(a.heading_rad, b.heading_rad, s),
             lerp_angle(a.course_rad, b.course_rad, s),
             lerp(a.speed_m_s, b.speed_m_s, s),
             a.length_m,
             a.beam_m};
}

std::optional<double> clearance(const Kin& own, const Kin& tgt) {
  auto ho = hull_of(own);
  auto ht = hull_of(tgt);
  if (!ho || !ht) return std::nullopt;
  return hull_clearance_m(*ho, *ht);
}

std::vector<RoutePolyline> route_polylines(const RunRecord& r) {
  std::vector<RoutePolyline> out;
  for (const auto& route : r.routes) {
    RoutePolyline p{route.t_s, {}, {}};
    for (const auto& w : route.waypoints) {
      if (!finite_pos(w.north_m, w.east_m)) continue;
      p.points.push_back({w.north_m, w.east_m});
      p.speeds_m_s.push_back(w.speed_m_s);
    }
    if (!p.points.empty()) out.push_back(std::move(p));
  }
  std::stable_sort(out.begin(), out.end(), [](const RoutePolyline& a, const RoutePolyline& b) {
    return (std::isfinite(a.t_s) ? a.t_s : -kInf) < (std::isfinite(b.t_s) ? b.t_s : -kInf);
  });
  return out;
}

// The route in force at t: the last received at or before t, else the first one.
const std::vector<NedPoint>* route_at(const std::vector<RoutePolyline>& routes, double t) {
  if (routes.empty()) return nullptr;
  const RoutePolyline* best = &routes.front();
  for (const auto& r : routes) {
    if (std::isfinite(r.t_s) && r.t_s <= t) best = &r;
  }
  return &best->points;
}

Integral trapezoid(const std::vector<double>& t, const std::vector<double>& v, double max_gap_s) {
  Integral out;
  for (std::size_t i = 1; i < t.size(); ++i) {
    if (!std::isfinite(v[i]) || !std::isfinite(v[i - 1])) continue;
    const double dt = t[i] - t[i - 1];
    if (!(dt > 0.0)) continue;
    if (dt > max_gap_s) {
      ++out.gaps;
      out.gap_s += dt;
      continue;
    }
    out.value += 0.5 * (v[i] + v[i - 1]) * dt;
    out.duration_s += dt;
    ++out.pairs;
  }
  return out;
}

void note_gaps(std::vector<std::string>& notes, const char* what, const Integral& in, double max_gap_s) {
  if (in.gaps > 0) {
    notes.push_back(
        fmt::format("{}: {} interval(s) longer than max_gap_s={} s ({:.1f} s in all) not integrated", what,
                    in.gaps, max_gap_s, in.gap_s));
  }
}

}  // namespace bargepilot::analysis::detail
