#include "bargepilot/autopilot/autopilot.hpp"

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "bargepilot/core/angles.hpp"
#include "bargepilot/core/clock.hpp"

namespace bargepilot::autopilot {
namespace {

RudderLimits rudder_limits(const VesselModelInfo& v) { return {v.max_rudder_rad, v.max_rudder_rate_rad_s}; }

MpcConfig mpc_for_vessel(const AutopilotConfig& cfg, const VesselModelInfo& v) {
  MpcConfig m = cfg.mpc;
  m.length_m = v.length_m;
  if (cfg.mpc_model_from_vessel) {
    if (cfg.mpc.model.order == 2) {
      if (!(v.nomoto2_k_prime > 0.0)) {
        throw std::invalid_argument(
            "AutopilotConfig: mpc.model order 2 from the vessel, but no second-order fit");
      }
      m.model.k_prime = v.nomoto2_k_prime;
      m.model.t1_prime = v.nomoto2_t1_prime;
      m.model.t2_prime = v.nomoto2_t2_prime;
      m.model.t3_prime = v.nomoto2_t3_prime;
    } else {
      m.model.order = 1;
      m.model.k_prime = v.nomoto_k_prime;
      m.model.t_prime = v.nomoto_t_prime;
    }
  }
  return m;
}

SbMpcConfig sbmpc_for_vessel(const AutopilotConfig& cfg, const VesselModelInfo& v) {
  SbMpcConfig s = cfg.sbmpc;
  s.own_length_m = v.length_m;
  s.own_beam_m = v.beam_m;
  s.own_draught_m = v.draught_m;
  s.route_lookahead_m = cfg.los.lookahead_m;
  return s;
}

const VesselModelInfo& validated(const VesselModelInfo& v) {
  validate(v);
  return v;
}

}  // namespace

Autopilot::Autopilot(const AutopilotConfig& cfg, const VesselModelInfo& vessel, const WaterModel& water)
    : cfg_(cfg),
      vessel_(validated(vessel)),
      water_(water),
      period_s_(1.0 / cfg.rate_hz),
      guidance_(cfg.los),
      sbmpc_(sbmpc_for_vessel(cfg, vessel_), water),
      pid_(cfg.pid, rudder_limits(vessel_)) {
  if (!std::isfinite(cfg.rate_hz) || cfg.rate_hz <= 0.0 || cfg.rate_hz > 1000.0) {
    throw std::invalid_argument(fmt::format("AutopilotConfig: rate_hz={} must be in (0, 1000]", cfg.rate_hz));
  }
  if (!(cfg.colav_period_s > 0.0)) throw std::invalid_argument("AutopilotConfig: colav_period_s must be > 0");
  const FailsafeConfig& f = cfg.failsafe;
  if (!(f.stale_state_periods >= 1.0) || !(f.target_stale_s > 0.0) ||
      !(f.target_forget_s >= f.target_stale_s) || !(f.target_safety_growth_m_s >= 0.0) ||
      !(f.target_max_extra_m >= 0.0) || !(f.hold_speed_m_s >= 0.0) || !std::isfinite(f.safe_rpm)) {
    throw std::invalid_argument("AutopilotConfig: inconsistent failsafe values");
  }
  if (f.safe_rpm < vessel_.min_rpm || f.safe_rpm > vessel_.max_rpm) {
    throw std::invalid_argument(
        fmt::format("AutopilotConfig: failsafe.safe_rpm={} outside the vessel's [{}, {}] rpm", f.safe_rpm,
                    vessel_.min_rpm, vessel_.max_rpm));
  }
  // The MPC is always built, so a config error in it shows at start even when PID is selected.
  mpc_ = std::make_unique<MpcHeadingController>(mpc_for_vessel(cfg, vessel_), rudder_limits(vessel_));
  if (cfg.manoeuvre.kind != ManoeuvreConfig::Kind::kNone) trial_.emplace(cfg.manoeuvre, vessel_);
}

void Autopilot::inject_mpc_fault(MpcFault f) { mpc_->inject_fault(f); }

void Autopilot::reject(const char* channel, const std::string& why) {
  ++rejected_;
  // Rate-limit the log: the first few, then every 100th (a babbling sender must not flood stderr).
  if (rejected_ <= 10 || rejected_ % 100 == 0) {
    spdlog::warn("autopilot: rejected {} input: {} ({} rejected so far)", channel, why, rejected_);
  }
}

bool Autopilot::on_own_state(const OwnState& in, Micros) {
  OwnState s = in;
  fill_undefined(s);
  if (auto why = check_own_state(s)) {
    reject("own state", *why);
    return false;
  }
  if (own_ && s.utime < own_->utime) {
    reject("own state", fmt::format("utime={} older than the last accepted {}", s.utime, own_->utime));
    return false;
  }
  own_ = s;
  return true;
}

int Autopilot::on_targets(const std::vector<Target>& targets, Micros) {
  std::vector<Target> accepted;
  accepted.reserve(targets.size());
  for (const Target& in : targets) {
    Target t = in;
    fill_undefined(t);
    if (auto why = check_target(t)) {
      reject("target", fmt::format("id='{}' {}", t.id, *why));
      continue;
    }
    if (!cfg_.ignore_target_id.empty() && t.id == cfg_.ignore_target_id) continue;
    update_turn(t);
    accepted.push_back(std::move(t));
  }
  // The list is the whole picture: a target no longer in it loses its turn history.
  for (auto it = turns_.begin(); it != turns_.end();) {
    const bool present =
        std::any_of(accepted.begin(), accepted.end(), [&](const Target& a) { return a.id == it->first; });
    it = present ? std::next(it) : turns_.erase(it);
  }
  targets_ = std::move(accepted);
  return static_cast<int>(targets_.size());
}

void Autopilot::update_turn(const Target& t) {
  const SbMpcConfig& c = cfg_.sbmpc;
  auto it = turns_.find(t.id);
  if (it == turns_.end()) {
    TurnEstimate e;
    e.anchor_utime = e.last_utime = t.report_utime;
    e.anchor_course_rad = e.turn_start_course_rad = t.course_rad;
    turns_.emplace(t.id, e);
    return;
  }
  TurnEstimate& e = it->second;
  if (t.report_utime <= e.last_utime) return;  // the same report again, or an older one
  e.last_utime = t.report_utime;
  const double dt = micros_to_s(t.report_utime - e.anchor_utime);
  // A slow vessel's course over ground is dominated by noise and drift, and across a report gap
  // longer than the stale age the difference may span a whole manoeuvre: restart the estimate.
  if (t.sog_m_s < c.target_turn_min_speed_m_s || dt > cfg_.failsafe.target_stale_s) {
    e.rate_rad_s = 0.0;
    e.anchor_utime = t.report_utime;
    e.anchor_course_rad = e.turn_start_course_rad = t.course_rad;
    return;
  }
  if (dt < c.target_turn_baseline_s) return;
  const double rate = angle_diff(t.course_rad, e.anchor_course_rad) / dt;
  if (std::abs(rate) >= c.target_turn_min_rate_rad_s) {
    // A new turn (or a reversal) starts at the course of the anchor report.
    if (e.rate_rad_s == 0.0 || (rate > 0.0) != (e.rate_rad_s > 0.0)) {
      e.turn_start_course_rad = e.anchor_course_rad;
    }
    e.rate_rad_s = rate;
  } else {
    e.rate_rad_s = 0.0;
  }
  e.anchor_utime = t.report_utime;
  e.anchor_course_rad = t.course_rad;
}

bool Autopilot::on_route(const Route& route) {
  if (route.status != "ok") {
    spdlog::info("autopilot: route with status '{}' clears the active route", route.status);
    guidance_.clear_route();
    route_active_ = false;
    hold_heading_rad_.reset();
    return true;
  }
  if (auto why = check_route(route)) {
    reject("route", *why);
    return false;
  }
  guidance_.set_route(route);
  route_active_ = true;
  restart_controllers();
  spdlog::info("autopilot: new route with {} waypoints, track keeping restarted", route.waypoints.size());
  return true;
}

void Autopilot::restart_controllers() {
  sbmpc_.reset();
  colav_ = SbMpcDecision{};
  last_colav_ = -1;
  const double rudder = own_ ? own_->rudder_rad : 0.0;
  pid_.reset(rudder);
  mpc_->reset(rudder);
}

std::vector<SbMpcTarget> Autopilot::colav_targets(Micros now, int* stale) const {
  std::vector<SbMpcTarget> out;
  out.reserve(targets_.size());
  *stale = 0;
  const FailsafeConfig& f = cfg_.failsafe;
  for (const Target& t : targets_) {
    const double age = std::max(0.0, micros_to_s(now - t.report_utime));
    if (age > f.target_forget_s) continue;
    SbMpcTarget s;
    double rate = 0.0, left = 0.0;
    if (const auto it = turns_.find(t.id); it != turns_.end() && it->second.rate_rad_s != 0.0) {
      // Only a turn already larger than a lane change (atan(20 m / 80 m) = 14 deg for the largest
      // shipped lateral offset) is extrapolated; a lane change's course change reverses.
      const double turned = std::abs(angle_diff(t.course_rad, it->second.turn_start_course_rad));
      if (turned >= cfg_.sbmpc.target_turn_min_rad) {
        rate = it->second.rate_rad_s;
        left = std::max(0.0, cfg_.sbmpc.target_turn_max_rad - turned);
      }
    }
    // Dead-reckon the report to now with the same model SB-MPC predicts with (straight, or the
    // constant-turn-rate arc of a turning target).
    const TargetMotion m =
        predict_target_motion(Vec2(t.north_m, t.east_m), t.course_rad, t.sog_m_s, rate, left, age);
    s.p_m = m.p_m;
    s.v_m_s = velocity(m.course_rad, t.sog_m_s);
    s.heading_rad = wrap_pi(t.heading_rad + angle_diff(m.course_rad, t.course_rad));
    if (rate != 0.0) {
      s.turn_rate_rad_s = rate;
      s.turn_left_rad = std::max(0.0, left - std::abs(rate) * age);
    }
    s.length_m = t.length_m;
    s.beam_m = t.beam_m;
    if (age > f.target_stale_s) {
      ++*stale;
      s.extra_safety_m =
          std::min(f.target_max_extra_m, f.target_safety_growth_m_s * (age - f.target_stale_s));
    }
    out.push_back(s);
  }
  return out;
}

CycleOutput Autopilot::cycle(Micros now, double budget_s) {
  const double t_start = monotonic_s();
  CycleOutput out;
  out.utime = now;
  out.seq = ++seq_;
  const double dt = last_cycle_ < 0 ? 0.0 : std::clamp(micros_to_s(now - last_cycle_), 0.0, 1.0);
  last_cycle_ = now;
  auto elapsed = [&] { return monotonic_s() - t_start; };
  auto finish = [&](CycleOutput& o) -> CycleOutput {
    o.rudder_rad = std::clamp(o.rudder_rad, -vessel_.max_rudder_rad, vessel_.max_rudder_rad);
    o.propeller_rpm = std::clamp(o.propeller_rpm, vessel_.min_rpm, vessel_.max_rpm);
    const double used = elapsed();
    o.cycle_time_ms = used * 1e3;
    if (used > budget_s) {
      o.overran = true;
      ++deadline_misses_;
    }
    o.deadline_misses = deadline_misses_;
    o.rejected_inputs = rejected_;
    o.controller_fallbacks = controller_fallbacks_;
    last_rpm_cmd_ = o.propeller_rpm;
    return o;
  };
  out.controller = cfg_.controller == ControllerKind::kMpc ? "mpc" : "pid";

  // 1. Own state freshness.
  if (!own_) {
    out.mode = AutopilotMode::kIdle;
    out.detail = "no own state yet";
    return finish(out);
  }
  const double age_s = micros_to_s(now - own_->utime);
  if (age_s > cfg_.failsafe.stale_state_periods * period_s_) {
    if (!in_fallback_) spdlog::warn("autopilot: own state {:.2f} s old -> fallback", age_s);
    in_fallback_ = true;
    out.mode = AutopilotMode::kFallback;
    out.detail = fmt::format("own state {:.2f} s old", age_s);
    out.rudder_rad = 0.0;
    // "Reduced to" the safe value: a vessel that was stopped or slower must not speed up blind.
    out.propeller_rpm = std::min(cfg_.failsafe.safe_rpm, last_rpm_cmd_);
    out.colav_speed_factor = colav_.speed_factor;
    return finish(out);
  }
  if (in_fallback_) {
    spdlog::info("autopilot: fresh own state, leaving fallback");
    in_fallback_ = false;
    restart_controllers();
  }
  const OwnState& s = *own_;

  GuidanceOutput g;
  double heading_ref = 0.0;
  double speed_ref = 0.0;
  if (trial_) {
    // A trial replaces guidance and collision avoidance; an open-loop one also the heading control.
    const TrialCommand c = trial_->step(s, now);
    out.mode = c.mode;
    out.course_ref_rad = c.course_ref_rad;
    out.heading_ref_rad = c.heading_ref_rad;
    out.speed_ref_m_s = c.speed_ref_m_s;
    out.cross_track_error_m = c.cross_track_error_m;
    out.detail = c.detail;
    out.propeller_rpm = c.propeller_rpm;
    if (!c.closed_loop) {
      out.controller = to_string(cfg_.manoeuvre.kind);
      out.rudder_rad = c.rudder_rad;
      return finish(out);
    }
    heading_ref = c.heading_ref_rad;
    speed_ref = c.speed_ref_m_s;
  } else if (guidance_.has_route()) {
    // 2. Guidance.
    hold_heading_rad_.reset();
    // While a lateral offset is commanded the cross-track error measures that offset, not the
    // current's drift: the ILOS/ALOS integral is held so it does not wind up against the offset.
    const bool offset_active = colav_.lateral && colav_.lateral_offset_m != 0.0;
    g = guidance_.update(s, offset_active ? 0.0 : dt);
    out.active_waypoint = g.active_waypoint;
    out.course_ref_rad = g.course_ref_rad;
    out.cross_track_error_m = g.cross_track_m;
    if (g.arrived) {
      out.mode = AutopilotMode::kArrived;
      out.heading_ref_rad = s.heading_rad;
      out.rudder_rad = 0.0;
      out.propeller_rpm = vessel_.min_rpm;
      pid_.reset(s.rudder_rad);
      mpc_->reset(s.rudder_rad);
      return finish(out);
    }
    speed_ref = g.speed_ref_m_s;
    heading_ref = g.heading_ref_rad;
    out.mode = AutopilotMode::kTrack;
  } else {
    if (!hold_heading_rad_) hold_heading_rad_ = s.heading_rad;
    heading_ref = *hold_heading_rad_;
    speed_ref = cfg_.failsafe.hold_speed_m_s;
    out.course_ref_rad = heading_ref;
    out.mode = AutopilotMode::kIdle;
    out.detail = "no route: holding heading";
  }

  // 3. Collision avoidance (on the route only).
  int stale = 0;
  out.tracked_targets = static_cast<int>(targets_.size());
  if (!trial_ && guidance_.has_route() && cfg_.colav_enabled) {
    const bool due = last_colav_ < 0 || micros_to_s(now - last_colav_) >= cfg_.colav_period_s - 1e-6;
    std::vector<SbMpcTarget> targets = colav_targets(now, &stale);
    if (due) {
      const double remaining = budget_s - elapsed();
      if (remaining > 1.5 * colav_cost_estimate_s_) {
        SbMpcInput in;
        in.p_m = Vec2(s.north_m, s.east_m);
        in.course_rad = s.sog_m_s > 0.1 ? s.course_rad : s.heading_rad;
        in.speed_m_s = s.sog_m_s;
        in.desired_course_rad = g.course_ref_rad;
        in.desired_speed_m_s = speed_ref;
        in.targets = std::move(targets);
        for (const Waypoint& w : guidance_.route()) in.path.emplace_back(w.north_m, w.east_m);
        in.path_active = g.active_waypoint;
        const double t0 = monotonic_s();
        colav_ = sbmpc_.decide(in);
        const double took = monotonic_s() - t0;
        // Running estimate that follows increases at once and decays slowly.
        colav_cost_estimate_s_ = std::max(took, 0.9 * colav_cost_estimate_s_ + 0.1 * took);
        last_colav_ = now;
      } else {
        out.colav_skipped = true;
        out.detail = "colav skipped: no time left, previous decision kept";
      }
    }
    double course_offset = colav_.course_offset_rad;
    if (colav_.lateral && colav_.lateral_offset_m != 0.0) {
      // Lane change: steer the shifted route with the law the SB-MPC predicted.
      const double lane = sbmpc_.lane_course(g.path_angle_rad, g.cross_track_m, colav_.lateral_offset_m);
      course_offset = angle_diff(lane, g.course_ref_rad);
    }
    out.colav_course_offset_rad = course_offset;
    out.colav_lateral_offset_m = colav_.lateral ? colav_.lateral_offset_m : 0.0;
    out.colav_speed_factor = colav_.speed_factor;
    if (course_offset != 0.0 || colav_.speed_factor != 1.0 || out.colav_lateral_offset_m != 0.0) {
      out.mode = AutopilotMode::kColav;
    }
    // The offset acts on the course; the crab compensation of guidance carries over unchanged.
    heading_ref = wrap_pi(heading_ref + course_offset);
    speed_ref *= colav_.speed_factor;
  }
  out.stale_targets = stale;
  out.heading_ref_rad = heading_ref;
  out.speed_ref_m_s = speed_ref;

  // 4. Heading control.
  HeadingControlInput hc;
  hc.heading_rad = s.heading_rad;
  hc.yaw_rate_rad_s = s.r_rad_s;
  hc.heading_ref_rad = heading_ref;
  hc.rudder_rad = s.rudder_rad;
  hc.speed_m_s = std::max(s.stw_m_s, s.u_m_s);
  hc.dt_s = dt > 0.0 ? dt : period_s_;
  const HeadingCommand pid_cmd = pid_.compute(hc);
  out.rudder_rad = pid_cmd.rudder_rad;
  if (cfg_.controller == ControllerKind::kMpc) {
    hc.time_budget_s = budget_s - elapsed();
    const HeadingCommand mpc_cmd = mpc_->compute(hc);
    if (mpc_cmd.ok) {
      out.rudder_rad = mpc_cmd.rudder_rad;
      pid_.track(mpc_cmd.rudder_rad);
    } else {
      ++controller_fallbacks_;
      out.controller = "pid";
      if (out.detail.empty()) out.detail = "mpc refused: " + mpc_cmd.failure;
      if (controller_fallbacks_ <= 10 || controller_fallbacks_ % 100 == 0) {
        spdlog::warn("autopilot: MPC result refused ({}), PID used ({} fallbacks)", mpc_cmd.failure,
                     controller_fallbacks_);
      }
    }
  }

  // 5. Speed -> rpm through the identified steady relation (a trial holds its approach rpm).
  if (trial_) {
    out.controller = to_string(cfg_.manoeuvre.kind) + ":" + out.controller;
    return finish(out);
  }
  out.propeller_rpm = speed_to_rpm(vessel_, speed_ref);
  return finish(out);
}

}  // namespace bargepilot::autopilot
