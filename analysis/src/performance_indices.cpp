#include "bargepilot/analysis/performance_indices.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <stdexcept>

#include "bargepilot/analysis/geometry.hpp"
#include "bargepilot/autopilot/hull_geometry.hpp"
#include "bargepilot/core/angles.hpp"
#include "bargepilot/core/water.hpp"

namespace bargepilot::analysis {
namespace {

using autopilot::hull_clearance_m;
using autopilot::HullOutline;

constexpr double kInf = std::numeric_limits<double>::infinity();

bool finite_pos(double n, double e) { return std::isfinite(n) && std::isfinite(e); }

double lerp(double a, double b, double s) { return a + s * (b - a); }

// Angle interpolation the short way round; NaN if either end is NaN.
double lerp_angle(double a, double b, double s) {
  if (!std::isfinite(a) || !std::isfinite(b)) return kNaN;
  return wrap_pi(a + s * angle_diff(b, a));
}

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

// Index of the last sample with t <= t_s in a time-ordered series, or -1.
template <typename S>
std::ptrdiff_t last_at_or_before(const std::vector<S>& v, double t_s) {
  auto it = std::upper_bound(v.begin(), v.end(), t_s, [](double t, const S& s) { return t < s.t_s; });
  return (it - v.begin()) - 1;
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

std::optional<HullOutline> hull_of(const Kin& k) {
  const double psi = std::isfinite(k.heading_rad) ? k.heading_rad : k.course_rad;
  if (!std::isfinite(psi) || !std::isfinite(k.length_m) || !std::isfinite(k.beam_m) || k.length_m <= 0.0 ||
      k.beam_m <= 0.0) {
    return std::nullopt;
  }
  return HullOutline{k.p, psi, k.length_m, k.beam_m};
}

// Routes with at least one finite waypoint, as polylines, in time order.
struct RoutePolyline {
  double t_s;
  std::vector<NedPoint> points;
  std::vector<double> speeds_m_s;  // planned speed towards each point
};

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

// Trapezoid rule over consecutive finite pairs, skipping intervals longer than max_gap_s.
struct Integral {
  double value = 0.0;
  double duration_s = 0.0;
  int pairs = 0;
  int gaps = 0;
  double gap_s = 0.0;
};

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

// Sum of increments of a counter that resets to 0 when its process restarts.
std::int64_t counter_total(const std::vector<std::int64_t>& v) {
  if (v.empty()) return 0;
  std::int64_t total = std::max<std::int64_t>(v.front(), 0);
  for (std::size_t i = 1; i < v.size(); ++i) {
    if (v[i] >= v[i - 1]) {
      total += v[i] - v[i - 1];
    } else {
      total += std::max<std::int64_t>(v[i], 0);  // restart
    }
  }
  return total;
}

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

// Walks own ship vs one target over the merged time grid. For each grid interval where both are
// known at both ends, calls seg(ta, tb, own_a, tgt_a, own_b, tgt_b).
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

TargetIndices target_indices(const std::vector<OwnShipSample>& own, const TargetTrack& track,
                             const IndexOptions& opt, double t0, std::vector<std::string>& notes) {
  TargetIndices ti;
  ti.id = track.id;
  const auto tgt = valid_target(track);
  if (tgt.empty()) {
    notes.push_back(fmt::format("target {}: no report with a finite time and position", track.id));
    return ti;
  }
  ti.first_seen_s = tgt.front().t_s - t0;

  // Situation at first detection: at the first report inside the encounter's relevant range (where
  // the autopilot starts classifying the target; a first report kilometres away is mostly 'none' or
  // 'diverging'), else at the first report. A report slightly before the first own state uses that
  // state.
  auto own_for = [&](double t) {
    std::optional<Kin> o = own_at(own, t, opt.max_gap_s, opt.own_length_m, opt.own_beam_m);
    if (!o && !own.empty() && t < own.front().t_s && own.front().t_s - t <= opt.max_gap_s) {
      o = own_at(own, own.front().t_s, opt.max_gap_s, opt.own_length_m, opt.own_beam_m);
    }
    return o;
  };
  const TargetSample* classified = nullptr;
  std::optional<Kin> own_then;
  for (const TargetSample& r : tgt) {
    std::optional<Kin> o = own_for(r.t_s);
    if (o && std::hypot(r.north_m - o->p.north_m, r.east_m - o->p.east_m) <= opt.encounter.relevant_range_m) {
      classified = &r;
      own_then = o;
      break;
    }
  }
  if (classified == nullptr) {
    classified = &tgt.front();
    own_then = own_for(classified->t_s);
  }
  if (own_then) {
    const Kin& o = *own_then;
    const TargetSample& r = *classified;
    ti.situation =
        classify_encounter({o.p, o.heading_rad, o.course_rad, o.speed_m_s},
                           {{r.north_m, r.east_m}, r.heading_rad, r.course_rad, r.sog_m_s}, opt.encounter);
    ti.situation_time_s = r.t_s - t0;
    ti.situation_range_m = std::hypot(r.north_m - o.p.north_m, r.east_m - o.p.east_m);
  }

  double best = kInf;
  double best_hull = kInf;
  bool in_contact = false;
  bool any_hull = false;
  auto consider_hull = [&](double t, const Kin& ok, const Kin& gk) {
    auto c = clearance(ok, gk);
    if (!c) return;
    any_hull = true;
    if (*c < best_hull) {
      best_hull = *c;
      ti.time_of_min_hull_clearance_s = t - t0;
    }
    const bool touching = *c <= 0.0;
    if (touching && !in_contact) ++ti.contacts;
    in_contact = touching;
  };
  auto consider_centre = [&](double t, const Kin& ok, const Kin& gk) {
    const NedPoint d = rel(ok, gk);
    const double dist = std::hypot(d.north_m, d.east_m);
    if (dist < best) {
      best = dist;
      ti.time_of_min_distance_s = t - t0;
      ti.own_at_cpa = ok.p;
      ti.target_at_cpa = gk.p;
    }
  };
  bool first_point = true;
  walk_pair(
      own, tgt, opt,
      [&](double t, const Kin& ok, const Kin& gk) {
        if (first_point) {  // later points are handled at the end of each interval
          consider_centre(t, ok, gk);
          consider_hull(t, ok, gk);
          first_point = false;
        }
      },
      [&](double ta, double tb, const Kin& oa, const Kin& ga, const Kin& ob, const Kin& gb) {
        const auto m = min_distance_on_interval(rel(oa, ga), rel(ob, gb));
        if (m.s > 0.0 && m.s < 1.0) {
          const double t = ta + m.s * (tb - ta);
          const Kin om = lerp_kin(oa, ob, m.s);
          const Kin gm = lerp_kin(ga, gb, m.s);
          consider_centre(t, om, gm);
          // The hulls can touch between grid points only near the centre CPA.
          const double reach =
              0.5 * (std::hypot(oa.length_m, oa.beam_m) + std::hypot(ga.length_m, ga.beam_m));
          if (!(m.distance_m > reach)) consider_hull(t, om, gm);
        }
        consider_centre(tb, ob, gb);
        consider_hull(tb, ob, gb);
      });

  if (std::isfinite(best)) {
    ti.min_distance_m = best;
  } else {
    notes.push_back(
        fmt::format("target {}: its reports do not overlap the own-ship track in time", track.id));
  }
  if (any_hull) {
    ti.min_hull_clearance_m = best_hull;
  } else if (std::isfinite(best)) {
    notes.push_back(
        fmt::format("target {}: hull clearance and contacts not computed (own or target length/beam "
                    "unknown)",
                    track.id));
  }
  return ti;
}

// A vessel's track as the series the pair walk takes: its true states when the record has them
// (VESSEL_STATE under its id), else its TARGETS reports; hull size from the reports.
struct VesselSeries {
  std::vector<OwnShipSample> as_own;
  std::vector<TargetSample> as_target;
  double length_m = kNaN, beam_m = kNaN;
};

VesselSeries vessel_series(const RunRecord& r, const TargetTrack& reports) {
  VesselSeries v;
  for (const TargetSample& s : reports.samples) {
    if (std::isnan(v.length_m) && std::isfinite(s.length_m)) v.length_m = s.length_m;
    if (std::isnan(v.beam_m) && std::isfinite(s.beam_m)) v.beam_m = s.beam_m;
  }
  const VesselTrack* truth = nullptr;
  for (const VesselTrack& t : r.other_vessels) {
    if (t.id == reports.id && !t.samples.empty()) truth = &t;
  }
  if (truth != nullptr) {
    for (const OwnShipSample& s : truth->samples) {
      if (!std::isfinite(s.t_s) || !finite_pos(s.north_m, s.east_m)) continue;
      if (!v.as_own.empty() && s.t_s <= v.as_own.back().t_s) continue;
      v.as_own.push_back(s);
      v.as_target.push_back(
          {s.t_s, s.north_m, s.east_m, s.course_rad, s.sog_m_s, s.heading_rad, v.length_m, v.beam_m});
    }
  } else {
    v.as_target = valid_target(reports);
    for (const TargetSample& s : v.as_target) {
      OwnShipSample o;
      o.t_s = s.t_s;
      o.north_m = s.north_m;
      o.east_m = s.east_m;
      o.heading_rad = s.heading_rad;
      o.course_rad = s.course_rad;
      o.sog_m_s = s.sog_m_s;
      v.as_own.push_back(o);
    }
  }
  return v;
}

// Axis-aligned box of a track grown by half the hull's diagonal: two tracks whose boxes do not
// meet cannot have touching hulls, and their closest approach is not of interest.
struct Box {
  double n0 = kInf, n1 = -kInf, e0 = kInf, e1 = -kInf;
};
Box box_of(const VesselSeries& v) {
  Box b;
  for (const OwnShipSample& s : v.as_own) {
    b.n0 = std::min(b.n0, s.north_m);
    b.n1 = std::max(b.n1, s.north_m);
    b.e0 = std::min(b.e0, s.east_m);
    b.e1 = std::max(b.e1, s.east_m);
  }
  const double r = std::isfinite(v.length_m)
                       ? 0.5 * std::hypot(v.length_m, std::isfinite(v.beam_m) ? v.beam_m : 0.0)
                       : 0.0;
  b.n0 -= r;
  b.n1 += r;
  b.e0 -= r;
  b.e1 += r;
  return b;
}

std::vector<TargetPairIndices> target_pair_indices(const RunRecord& record, const IndexOptions& opt,
                                                   double t0) {
  std::vector<const TargetTrack*> tracks;
  for (const TargetTrack& t : record.targets) {
    if (!t.samples.empty()) tracks.push_back(&t);
  }
  std::sort(tracks.begin(), tracks.end(),
            [](const TargetTrack* x, const TargetTrack* y) { return x->id < y->id; });
  std::vector<VesselSeries> series;
  std::vector<Box> boxes;
  for (const TargetTrack* t : tracks) {
    series.push_back(vessel_series(record, *t));
    boxes.push_back(box_of(series.back()));
  }
  std::vector<TargetPairIndices> out;
  std::vector<std::string> ignored_notes;  // the pair walk's notes repeat the per-target ones
  for (std::size_t i = 0; i < tracks.size(); ++i) {
    for (std::size_t j = i + 1; j < tracks.size(); ++j) {
      const Box &bi = boxes[i], &bj = boxes[j];
      if (bi.n0 > bj.n1 || bj.n0 > bi.n1 || bi.e0 > bj.e1 || bj.e0 > bi.e1) continue;
      IndexOptions o = opt;
      o.own_length_m = series[i].length_m;
      o.own_beam_m = series[i].beam_m;
      o.max_gap_s = std::max(opt.max_gap_s, opt.target_max_gap_s);  // reports may be 1 Hz or slower
      o.encounter.relevant_range_m = kInf;
      TargetTrack tj{tracks[j]->id, series[j].as_target};
      const TargetIndices ti = target_indices(series[i].as_own, tj, o, t0, ignored_notes);
      if (!std::isfinite(ti.min_distance_m)) continue;  // never seen at the same time
      out.push_back({tracks[i]->id, tracks[j]->id, ti.min_distance_m, ti.time_of_min_distance_s,
                     ti.min_hull_clearance_m, ti.contacts});
    }
  }
  return out;
}

}  // namespace

DistanceToLandFn distance_to_land_from(const WaterModel& water, double max_range_m, int rays, double step_m,
                                       double tolerance_m) {
  if (!(max_range_m > 0.0) || rays < 4 || !(step_m > 0.0) || !(tolerance_m > 0.0)) {
    throw std::invalid_argument(
        "distance_to_land_from: need max_range_m > 0, rays >= 4, step_m > 0, tolerance_m > 0");
  }
  const WaterModel* w = &water;
  return [w, max_range_m, rays, step_m, tolerance_m](NedPoint p) {
    auto land = [w](NedPoint q) { return !w->is_navigable(q, 0.0); };
    if (land(p)) return 0.0;
    double best = kInf;
    for (int k = 0; k < rays; ++k) {
      const double a = kTwoPi * k / rays;
      const double cn = std::cos(a), ce = std::sin(a);
      double inside = 0.0;
      // Stop a ray once it is past the best hit so far, but test the step that crosses it.
      while (inside < std::min(max_range_m, best)) {
        const double r = std::min(inside + step_m, max_range_m);
        if (land({p.north_m + r * cn, p.east_m + r * ce})) {
          double lo = inside, hi = r;
          while (hi - lo > tolerance_m) {
            const double mid = 0.5 * (lo + hi);
            (land({p.north_m + mid * cn, p.east_m + mid * ce}) ? hi : lo) = mid;
          }
          best = std::min(best, hi);
          break;
        }
        inside = r;
      }
    }
    return best;
  };
}

std::vector<double> route_distance_series(const RunRecord& record) {
  const auto routes = route_polylines(record);
  std::vector<double> out;
  out.reserve(record.own.size());
  for (const auto& s : record.own) {
    const auto* poly = route_at(routes, s.t_s);
    out.push_back(poly && finite_pos(s.north_m, s.east_m)
                      ? distance_to_polyline_m({s.north_m, s.east_m}, *poly)
                      : kNaN);
  }
  return out;
}

std::vector<TargetDistanceSample> target_distance_series(const RunRecord& record, const TargetTrack& target,
                                                         const IndexOptions& options) {
  const auto own = valid_own(record);
  const auto tgt = valid_target(target);
  std::vector<TargetDistanceSample> out;
  walk_pair(
      own, tgt, options,
      [&](double t, const Kin& ok, const Kin& gk) {
        const NedPoint d = rel(ok, gk);
        auto c = clearance(ok, gk);
        out.push_back({t, std::hypot(d.north_m, d.east_m), c ? *c : kNaN});
      },
      [](double, double, const Kin&, const Kin&, const Kin&, const Kin&) {});
  return out;
}

PerformanceIndices compute_indices(const RunRecord& record, const IndexOptions& opt) {
  if (opt.nominal_speed_m_s && !(std::isfinite(*opt.nominal_speed_m_s) && *opt.nominal_speed_m_s > 0.0)) {
    throw std::invalid_argument(
        fmt::format("nominal speed must be finite and > 0 m/s, got {}", *opt.nominal_speed_m_s));
  }
  if (!(opt.max_gap_s > 0.0) || !(opt.target_max_gap_s > 0.0)) {
    throw std::invalid_argument("max_gap_s and target_max_gap_s must be > 0");
  }
  if (!(opt.encounter.relevant_range_m > 0.0)) {
    throw std::invalid_argument(
        fmt::format("encounter.relevant_range_m must be > 0 m, got {}", opt.encounter.relevant_range_m));
  }
  if (!(opt.energy_reference_rpm > 0.0)) {
    throw std::invalid_argument(
        fmt::format("energy_reference_rpm must be > 0, got {}", opt.energy_reference_rpm));
  }
  PerformanceIndices out;
  auto& notes = out.notes;
  const auto own = valid_own(record);
  if (own.size() < record.own.size()) {
    notes.push_back(fmt::format("{} own-ship state(s) without a finite, increasing time and position ignored",
                                record.own.size() - own.size()));
  }

  // --- nominal voyage ----------------------------------------------------------------------------
  const auto routes = route_polylines(record);
  if (routes.empty()) {
    notes.push_back("no route in the record: nominal distance/time and cross-track error not computed");
  } else {
    const auto& first = routes.front().points;
    out.nominal_distance_m = polyline_length_m(first);
    if (opt.nominal_speed_m_s) {
      out.nominal_time_s = out.nominal_distance_m / *opt.nominal_speed_m_s;
      out.nominal_speed_source = "option";
    } else {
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
        notes.push_back(
            "nominal time not computed: no nominal speed given and the route has waypoints without a "
            "positive speed");
      }
    }
  }

  if (own.empty()) {
    notes.push_back("no own-ship state (VESSEL_STATE with the own vessel id): voyage indices not computed");
  }

  // --- voyage window -----------------------------------------------------------------------------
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
    if (std::isfinite(t_trial_done) && t_trial_done >= out.t0_s)
      out.t_end_s = std::min(t_trial_done, own.back().t_s);
    if (std::isfinite(t_arrival) && t_arrival >= out.t0_s) {
      out.arrived = true;
      out.t_end_s = std::min(t_arrival, own.back().t_s);
      out.arrival_time_s = t_arrival - out.t0_s;
    }
  }
  const double t0 = std::isfinite(out.t0_s) ? out.t0_s : record.reference_time_s();

  std::vector<OwnShipSample> win;
  for (const auto& s : own) {
    if (s.t_s <= out.t_end_s) win.push_back(s);
  }

  if (!win.empty()) {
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

  // --- heading error (on the autopilot's cycle) --------------------------------------------------
  {
    std::vector<double> t, e;
    for (const auto& s : record.autopilot) {
      if (!std::isfinite(s.t_s)) continue;
      if (!t.empty() && s.t_s <= t.back()) continue;
      if (std::isfinite(out.t_end_s) && s.t_s > out.t_end_s) break;
      double err = kNaN;
      const bool steering = s.mode == AutopilotMode::kTrack || s.mode == AutopilotMode::kColav;
      if (steering && std::isfinite(s.heading_ref_rad) && s.t_s >= out.t0_s) {
        auto o = own_at(own, s.t_s, opt.max_gap_s, kNaN, kNaN);
        if (o && std::isfinite(o->heading_rad))
          err = std::abs(rad_to_deg(angle_diff(o->heading_rad, s.heading_ref_rad)));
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

  // --- safety over the whole record --------------------------------------------------------------
  bool was_grounded = false;
  for (const auto& s : record.own) {
    if (s.grounded && !was_grounded) ++out.groundings;
    was_grounded = s.grounded;
  }
  if (std::isfinite(opt.own_draught_m)) {
    double best = kInf;
    for (const auto& s : own) {
      if (!std::isfinite(s.water_depth_m)) continue;
      const double ukc = s.water_depth_m - opt.own_draught_m;
      if (ukc < best) {
        best = ukc;
        out.time_of_min_under_keel_clearance_s = s.t_s - t0;
      }
    }
    if (std::isfinite(best)) {
      out.min_under_keel_clearance_m = best;
    } else {
      notes.push_back("under-keel clearance not computed: no finite water depth in VESSEL_STATE");
    }
  } else {
    notes.push_back("under-keel clearance not computed: own draught unknown");
  }
  if (opt.distance_to_land && !own.empty()) {
    double best = kInf;
    double since = kInf;
    for (std::size_t i = 0; i < own.size(); ++i) {
      if (i > 0) since += std::hypot(own[i].north_m - own[i - 1].north_m, own[i].east_m - own[i - 1].east_m);
      if (since >= opt.land_sample_spacing_m || i + 1 == own.size()) {
        best = std::min(best, opt.distance_to_land({own[i].north_m, own[i].east_m}));
        since = 0.0;
      }
    }
    out.min_distance_to_land_m = best;
  }

  double min_all = kInf;
  for (const auto& track : record.targets) {
    out.targets.push_back(target_indices(own, track, opt, t0, notes));
    const auto& ti = out.targets.back();
    if (std::isfinite(ti.min_distance_m)) min_all = std::min(min_all, ti.min_distance_m);
    out.collisions += ti.contacts;
  }
  if (std::isfinite(min_all)) out.min_target_distance_m = min_all;
  out.target_pairs = target_pair_indices(record, opt, t0);
  for (const TargetPairIndices& p : out.target_pairs) {
    out.target_collisions += p.contacts;
    if (p.contacts > 0) {
      notes.push_back(
          fmt::format("targets {} and {} touched ({} contact(s), closest at t = {:.1f} s): not the own "
                      "ship's collision, but the scenario's traffic was not collision-free",
                      p.a, p.b, p.contacts, p.time_of_min_distance_s));
    }
  }

  // --- autopilot health --------------------------------------------------------------------------
  {
    auto& ap = out.autopilot;
    std::vector<std::int64_t> misses, rejected, fallbacks;
    double prev_t = kNaN;
    AutopilotMode prev_mode = AutopilotMode::kUnknown;
    int gaps = 0;
    for (const auto& s : record.autopilot) {
      if (!std::isfinite(s.t_s)) continue;
      ++ap.status_samples;
      misses.push_back(s.deadline_misses);
      rejected.push_back(s.rejected_inputs);
      fallbacks.push_back(s.controller_fallbacks);
      if (std::isfinite(s.cycle_time_ms) && !(s.cycle_time_ms <= ap.max_cycle_ms))
        ap.max_cycle_ms = s.cycle_time_ms;
      if (std::isfinite(prev_t) && prev_mode == AutopilotMode::kFallback) {
        const double dt = s.t_s - prev_t;
        if (dt > 0.0 && dt <= opt.max_gap_s) {
          // Inside the voyage window only: after the last own state (or the arrival) a run that is
          // being stopped shows the autopilot noticing that its vessel data ended, which is not
          // time the voyage spent in fallback.
          const double lo = std::isfinite(out.t0_s) ? std::max(prev_t, out.t0_s) : prev_t;
          const double hi = std::isfinite(out.t_end_s) ? std::min(s.t_s, out.t_end_s) : s.t_s;
          if (hi > lo) ap.fallback_s += hi - lo;
        } else if (dt > opt.max_gap_s) {
          ++gaps;
        }
      }
      prev_t = s.t_s;
      prev_mode = s.mode;
    }
    ap.deadline_misses = counter_total(misses);
    ap.rejected_inputs = counter_total(rejected);
    ap.controller_fallbacks = counter_total(fallbacks);
    if (gaps > 0) {
      notes.push_back(
          fmt::format("time in fallback: {} status gap(s) longer than max_gap_s not counted", gaps));
    }
    if (ap.status_samples == 0) notes.push_back("no AUTOPILOT_STATUS in the record");
  }

  out.manoeuvre = manoeuvre_indices(record, opt.vessel_file);
  if (out.manoeuvre) {
    for (const std::string& n : out.manoeuvre->notes) notes.push_back("manoeuvre: " + n);
  }
  return out;
}

}  // namespace bargepilot::analysis
