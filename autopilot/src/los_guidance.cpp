#include "bargepilot/autopilot/los_guidance.hpp"

#include <spdlog/spdlog.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "bargepilot/core/angles.hpp"

namespace bargepilot::autopilot {
namespace {

NedPoint pos(const Waypoint& w) { return {w.north_m, w.east_m}; }

// True when the leg a->b is finished for a vessel at p (file header: acceptance radius or pass angle).
bool leg_done(NedPoint a, NedPoint b, NedPoint p, double radius_m, double cos_pass) {
  const double dn = b.north_m - p.north_m;
  const double de = b.east_m - p.east_m;
  const double dist = std::hypot(dn, de);
  if (dist <= radius_m) return true;
  const double ln = b.north_m - a.north_m;
  const double le = b.east_m - a.east_m;
  const double len = std::hypot(ln, le);
  if (len < 1e-9) return true;  // zero-length leg: nothing to steer along
  return (ln * dn + le * de) / (len * dist) < cos_pass;
}

// Course of the leg ending at route[i] (i >= 1).
double leg_course(const std::vector<Waypoint>& r, std::size_t i) {
  return std::atan2(r[i].east_m - r[i - 1].east_m, r[i].north_m - r[i - 1].north_m);
}

double leg_length(const std::vector<Waypoint>& r, std::size_t i) {
  return std::hypot(r[i].east_m - r[i - 1].east_m, r[i].north_m - r[i - 1].north_m);
}

}  // namespace

double wheel_over_distance(double turn_radius_m, double course_change_rad, double max_m) {
  if (!(turn_radius_m > 0.0)) return 0.0;
  const double half = 0.5 * std::min(std::abs(course_change_rad), kPi);
  // tan(half) -> infinity at a U-turn; the cap takes over long before.
  if (half >= 0.5 * kPi - 1e-6) return max_m;
  return std::min(turn_radius_m * std::tan(half), max_m);
}

std::optional<LosGuidance::Corner> LosGuidance::coming_corner(NedPoint p, double speed_m_s) const {
  if (route_.size() < 2 || active_ + 1 >= route_.size()) return std::nullopt;
  const std::size_t k = active_;
  const std::size_t last = route_.size() - 1;
  const double r_turn = cfg_.turn_radius_m;
  const double cap = cfg_.wheel_over_max_m;
  auto turn_at = [&](std::size_t i) { return angle_diff(leg_course(route_, i + 1), leg_course(route_, i)); };
  // Merge the legs of a fillet too tight to line up on (header: len < d_wo at both of its ends).
  std::size_t m = k;
  double group_len_m = 0.0;
  while (m + 1 < last) {
    const double len = leg_length(route_, m + 1);
    if (len >=
        wheel_over_distance(r_turn, turn_at(m), cap) + wheel_over_distance(r_turn, turn_at(m + 1), cap)) {
      break;
    }
    group_len_m += len;
    ++m;
  }
  Corner c;
  c.last = m;
  const double chi_in = leg_course(route_, k);
  const double chi_out = leg_course(route_, m + 1);
  c.turn_rad = angle_diff(chi_out, chi_in);
  const double reach_m =
      r_turn > 0.0 && std::isfinite(speed_m_s) ? std::max(speed_m_s, 0.0) * cfg_.turn_lag_s : 0.0;
  c.wheel_over_m = std::min(wheel_over_distance(r_turn, c.turn_rad, cap) + reach_m, cap);
  // Corner point: along-track position t beyond w_k of the intersection of the incoming leg's line
  // with the outgoing leg's line (w_k itself for a single waypoint or nearly parallel outer legs).
  double t = 0.0;
  if (m > k) {
    const double un = std::cos(chi_in), ue = std::sin(chi_in);
    const double vn = std::cos(chi_out), ve = std::sin(chi_out);
    const double cross_uv = un * ve - ue * vn;
    if (std::abs(cross_uv) > std::sin(deg_to_rad(10.0))) {
      const double dn = route_[m].north_m - route_[k].north_m;
      const double de = route_[m].east_m - route_[k].east_m;
      t = (dn * ve - de * vn) / cross_uv;
      t = std::clamp(t, -cap, group_len_m);
    }
  }
  const TrackError te = track_error(pos(route_[k - 1]), pos(route_[k]), p);
  c.distance_m = leg_length(route_, k) + t - te.along_m;
  return c;
}

TrackError track_error(NedPoint a, NedPoint b, NedPoint p) {
  TrackError t;
  t.path_angle_rad = std::atan2(b.east_m - a.east_m, b.north_m - a.north_m);
  const double c = std::cos(t.path_angle_rad);
  const double s = std::sin(t.path_angle_rad);
  const double dn = p.north_m - a.north_m;
  const double de = p.east_m - a.east_m;
  t.along_m = dn * c + de * s;
  t.cross_m = -dn * s + de * c;
  return t;
}

LosGuidance::LosGuidance(const LosConfig& cfg) : cfg_(cfg) {
  auto need = [](bool ok, const char* what) {
    if (!ok) throw std::invalid_argument(std::string("LosConfig: ") + what);
  };
  need(std::isfinite(cfg.lookahead_m) && cfg.lookahead_m > 0.0, "lookahead_m must be > 0");
  need(std::isfinite(cfg.acceptance_radius_m) && cfg.acceptance_radius_m > 0.0,
       "acceptance_radius_m must be > 0");
  need(std::isfinite(cfg.arrival_radius_m) && cfg.arrival_radius_m > 0.0, "arrival_radius_m must be > 0");
  need(cfg.pass_angle_rad > 0.0 && cfg.pass_angle_rad <= kPi, "pass_angle_rad must be in (0, pi]");
  need(std::isfinite(cfg.ilos_sigma) && cfg.ilos_sigma >= 0.0, "ilos_sigma must be >= 0");
  need(cfg.ilos_max_integral_m > 0.0, "ilos_max_integral_m must be > 0");
  need(std::isfinite(cfg.alos_gain) && cfg.alos_gain >= 0.0, "alos_gain must be >= 0");
  need(cfg.alos_max_crab_rad > 0.0 && cfg.alos_max_crab_rad < kPi / 2,
       "alos_max_crab_rad must be in (0, pi/2)");
  need(std::isfinite(cfg.turn_radius_m) && cfg.turn_radius_m >= 0.0, "turn_radius_m must be >= 0");
  need(std::isfinite(cfg.turn_lag_s) && cfg.turn_lag_s >= 0.0, "turn_lag_s must be >= 0");
  need(std::isfinite(cfg.wheel_over_max_m) && cfg.wheel_over_max_m >= 0.0, "wheel_over_max_m must be >= 0");
  need(cfg.turn_slow_angle_rad >= 0.0 && cfg.turn_slow_angle_rad <= kPi,
       "turn_slow_angle_rad must be in [0, pi]");
  need(cfg.turn_speed_factor > 0.0 && cfg.turn_speed_factor <= 1.0, "turn_speed_factor must be in (0, 1]");
  need(std::isfinite(cfg.turn_slow_distance_m) && cfg.turn_slow_distance_m >= 0.0,
       "turn_slow_distance_m must be >= 0");
}

void LosGuidance::set_route(const Route& route) {
  // Drop consecutive duplicates: a zero-length leg has no direction (and a zero-length last leg
  // would count as arrived at once).
  route_.clear();
  for (const Waypoint& w : route.waypoints) {
    if (!route_.empty() &&
        std::hypot(w.north_m - route_.back().north_m, w.east_m - route_.back().east_m) < 1e-3) {
      continue;
    }
    route_.push_back(w);
  }
  need_start_ = route_.size() == 1;
  active_ = 1;
  arrived_ = false;
  integral_ = 0.0;
}

void LosGuidance::clear_route() {
  route_.clear();
  need_start_ = false;
  arrived_ = false;
  integral_ = 0.0;
}

GuidanceOutput LosGuidance::update(const OwnState& st, double dt_s) {
  GuidanceOutput out;
  if (route_.empty()) return out;
  const NedPoint p{st.north_m, st.east_m};
  if (need_start_) {
    // Single-waypoint route: the leg starts where the vessel is when it first steers it.
    route_.insert(route_.begin(), Waypoint{p.north_m, p.east_m, route_.front().speed_m_s});
    need_start_ = false;
  }
  out.has_route = true;
  advance(p, st.sog_m_s);
  const TrackError te = track_error(pos(route_[active_ - 1]), pos(route_[active_]), p);
  out.active_waypoint = static_cast<int>(active_);
  out.arrived = arrived_;
  out.cross_track_m = te.cross_m;
  out.along_track_m = te.along_m;
  out.path_angle_rad = te.path_angle_rad;
  out.speed_ref_m_s = arrived_ ? 0.0 : route_[active_].speed_m_s;
  corner_speed(st, p, te, &out);
  steer(st, te, dt_s, &out);
  out.integral_state = integral_;
  return out;
}

void LosGuidance::advance(NedPoint p, double sog_m_s) {
  const double cos_pass = std::cos(cfg_.pass_angle_rad);
  const std::size_t last = route_.size() - 1;

  // Advance over every finished leg (several may finish at once, e.g. closely spaced waypoints); every
  // pass increases active_, so the loop ends.
  while (!arrived_ && active_ < last) {
    if (leg_done(pos(route_[active_ - 1]), pos(route_[active_]), p, cfg_.acceptance_radius_m, cos_pass)) {
      ++active_;
    } else if (const auto c = cfg_.turn_radius_m > 0.0 ? coming_corner(p, sog_m_s) : std::nullopt;
               c && c->wheel_over_m > 0.0 && c->distance_m <= c->wheel_over_m) {
      // Wheel-over point reached: steer the leg after the (merged) corner now.
      active_ = c->last + 1;
      spdlog::debug("guidance: wheel-over {:.1f} m before a {:.0f} deg corner", c->distance_m,
                    rad_to_deg(c->turn_rad));
    } else {
      break;
    }
    integral_ = 0.0;  // the drift estimate belongs to the leg direction; restart it per leg
    spdlog::debug("guidance: switched to waypoint {}", active_);
  }
  const NedPoint a = pos(route_[active_ - 1]);
  const NedPoint b = pos(route_[active_]);
  if (!arrived_) {
    const double to_goal = std::hypot(b.north_m - p.north_m, b.east_m - p.east_m);
    if (active_ == last &&
        (to_goal <= cfg_.arrival_radius_m || leg_done(a, b, p, cfg_.arrival_radius_m, cos_pass))) {
      arrived_ = true;
      spdlog::info("guidance: arrived ({:.1f} m from the last waypoint)", to_goal);
    }
  }
}

void LosGuidance::corner_speed(const OwnState& st, NedPoint p, const TrackError& te,
                               GuidanceOutput* out) const {
  if (!arrived_ && cfg_.turn_radius_m > 0.0) {
    if (const auto c = coming_corner(p, st.sog_m_s)) {
      out->next_turn_rad = c->turn_rad;
      out->to_wheel_over_m = c->distance_m - c->wheel_over_m;
    }
  }
  if (!arrived_ && cfg_.turn_speed_factor < 1.0) {
    // Slow before a sharp corner (header) and stay slow while still turning onto the new leg.
    const bool approaching = std::abs(out->next_turn_rad) > cfg_.turn_slow_angle_rad &&
                             out->to_wheel_over_m <= cfg_.turn_slow_distance_m;
    const bool turning =
        st.sog_m_s >= cfg_.crab_min_speed_m_s &&
        std::abs(angle_diff(te.path_angle_rad, st.course_rad)) > 0.5 * cfg_.turn_slow_angle_rad;
    if (approaching || turning) out->speed_ref_m_s *= cfg_.turn_speed_factor;
  }
}

void LosGuidance::steer(const OwnState& st, const TrackError& te, double dt_s, GuidanceOutput* out) {
  const double delta = cfg_.lookahead_m;
  const double y = te.cross_m;
  const double alpha = te.path_angle_rad;
  const bool integrate = dt_s > 0.0 && !arrived_;
  const bool moving = st.sog_m_s >= cfg_.crab_min_speed_m_s;
  const double measured_crab = moving ? angle_diff(st.course_rad, st.heading_rad) : 0.0;

  switch (cfg_.method) {
    case LosMethod::kLos:
      out->course_ref_rad = wrap_pi(alpha - std::atan(y / delta));
      out->crab_rad = cfg_.crab_compensation ? measured_crab : 0.0;
      out->heading_ref_rad = wrap_pi(out->course_ref_rad - out->crab_rad);
      break;
    case LosMethod::kIlos: {
      const double ye = y + cfg_.ilos_sigma * integral_;
      out->course_ref_rad = wrap_pi(alpha - std::atan(ye / delta));
      if (integrate) {
        integral_ += dt_s * delta * y / (delta * delta + ye * ye);
        integral_ = std::clamp(integral_, -cfg_.ilos_max_integral_m, cfg_.ilos_max_integral_m);
      }
      out->crab_rad = cfg_.crab_compensation ? measured_crab : 0.0;
      out->heading_ref_rad = wrap_pi(out->course_ref_rad - out->crab_rad);
      break;
    }
    case LosMethod::kAlos: {
      out->course_ref_rad = wrap_pi(alpha - std::atan(y / delta));
      out->crab_rad = integral_;
      out->heading_ref_rad = wrap_pi(out->course_ref_rad - integral_);
      if (integrate && moving) {
        integral_ += dt_s * cfg_.alos_gain * delta * y / std::sqrt(delta * delta + y * y);
        integral_ = std::clamp(integral_, -cfg_.alos_max_crab_rad, cfg_.alos_max_crab_rad);
      }
      break;
    }
  }
}

}  // namespace bargepilot::autopilot
