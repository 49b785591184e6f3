#include "bargepilot/autopilot/manoeuvre_trial.hpp"

#include <spdlog/spdlog.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "bargepilot/core/angles.hpp"

namespace bargepilot::autopilot {

std::string to_string(ManoeuvreConfig::Kind kind) {
  switch (kind) {
    case ManoeuvreConfig::Kind::kTurningCircle:
      return "turning_circle";
    case ManoeuvreConfig::Kind::kZigzag:
      return "zigzag";
    case ManoeuvreConfig::Kind::kHeadingStep:
      return "heading_step";
    case ManoeuvreConfig::Kind::kNone:
      break;
  }
  return "none";
}

ManoeuvreTrial::ManoeuvreTrial(const ManoeuvreConfig& cfg, const VesselModelInfo& vessel)
    : cfg_(cfg), vessel_(vessel) {
  const double delta = std::clamp(cfg.rudder_rad, -vessel.max_rudder_rad, vessel.max_rudder_rad);
  switch (cfg.kind) {
    case ManoeuvreConfig::Kind::kNone:
      throw std::invalid_argument("ManoeuvreTrial: manoeuvre.type is none");
    case ManoeuvreConfig::Kind::kTurningCircle:
      if (!(std::abs(delta) > 0.0)) {
        throw std::invalid_argument("ManoeuvreTrial: manoeuvre.rudder_deg must not be 0");
      }
      rudder_rad_ = delta;
      break;
    case ManoeuvreConfig::Kind::kZigzag:
      zigzag_.emplace(delta, cfg.heading_change_rad);  // throws on a zero angle
      break;
    case ManoeuvreConfig::Kind::kHeadingStep:
      if (!(std::abs(cfg.heading_change_rad) > 0.0) || !(std::abs(cfg.heading_change_rad) < kPi) ||
          !(cfg.duration_s > 0.0)) {
        throw std::invalid_argument(
            "ManoeuvreTrial: a heading step needs 0 < |heading_change| < 180 deg and duration > 0");
      }
      break;
  }
}

TrialCommand ManoeuvreTrial::step(const OwnState& s, Micros now) {
  TrialCommand c;
  c.mode = AutopilotMode::kManoeuvre;
  if (t_first_ < 0) {
    t_first_ = now;
    speed_m_s_ = cfg_.speed_m_s > 0.0 ? cfg_.speed_m_s : s.stw_m_s;
    rpm_ = speed_to_rpm(vessel_, speed_m_s_);
    psi0_ = s.heading_rad;
  }
  c.propeller_rpm = rpm_;
  c.speed_ref_m_s = speed_m_s_;
  if (t_execute_ < 0) {
    const bool step = cfg_.kind == ManoeuvreConfig::Kind::kHeadingStep;
    if (micros_to_s(now - t_first_) < cfg_.execute_after_s) {
      // Open-loop trials measure from the heading at the execute; a heading step holds the start
      // heading as its reference and steps from it.
      if (!step) psi0_ = s.heading_rad;
      c.course_ref_rad = c.heading_ref_rad = psi0_;
      c.rudder_rad = 0.0;
      // A heading step approaches under the heading controller, the open-loop trials rudder 0.
      c.closed_loop = step;
      c.detail = "approach";
      return c;
    }
    t_execute_ = now;
    if (!step) psi0_ = s.heading_rad;
    last_heading_ = s.heading_rad;
    north0_ = s.north_m;
    east0_ = s.east_m;
    spdlog::info("autopilot: {} trial: first execute at heading {:.1f} deg, {:.2f} m/s, {:.0f} rpm",
                 to_string(cfg_.kind), rad_to_deg(psi0_), speed_m_s_, rpm_);
  }
  const double dpsi_prev = dpsi_;
  dpsi_ += angle_diff(s.heading_rad, last_heading_);
  last_heading_ = s.heading_rad;
  const double t = micros_to_s(now - t_execute_);
  c.course_ref_rad = psi0_;
  c.cross_track_error_m = -(s.north_m - north0_) * std::sin(psi0_) + (s.east_m - east0_) * std::cos(psi0_);
  if (cfg_.kind == ManoeuvreConfig::Kind::kHeadingStep) {
    c.closed_loop = true;
    c.heading_ref_rad = wrap_pi(psi0_ + cfg_.heading_change_rad);
    if (t >= cfg_.duration_s) finished_ = true;
    if (finished_) c.mode = AutopilotMode::kManoeuvreDone;  // keeps steering the new heading
    return c;
  }
  if (zigzag_) {
    if (!finished_ && zigzag_->crossing(dpsi_prev, dpsi_)) {
      zigzag_->execute(t);
      spdlog::info("autopilot: zig-zag execute {} at t = {:.2f} s (heading change {:.2f} deg)",
                   zigzag_->execute_times_s().size(), t, rad_to_deg(dpsi_));
      if (zigzag_->finished()) finished_ = true;
    }
    c.rudder_rad = zigzag_->rudder_command_rad();
    c.heading_ref_rad = wrap_pi(psi0_ + zigzag_->switch_heading_change_rad());
  } else {
    if (std::abs(dpsi_) >= marine::kTurningCircleEndRad) finished_ = true;
    c.rudder_rad = rudder_rad_;
    c.heading_ref_rad = psi0_;
  }
  if (finished_) {
    c.mode = AutopilotMode::kManoeuvreDone;
    c.rudder_rad = 0.0;
  }
  return c;
}

}  // namespace bargepilot::autopilot
