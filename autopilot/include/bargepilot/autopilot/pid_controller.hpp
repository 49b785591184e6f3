// PID heading autopilot on the WRAPPED heading error with the derivative on the measured yaw rate
// (no derivative kick on reference steps) and an integrator with anti-windup:
//
//   e = wrap(psi_ref - psi)
//   delta_u = K_p e + K_i I - K_d r
//   I' = e, frozen while the command is saturated (by magnitude or by rate) in the direction of e,
//   and clamped so that |K_i I| <= max_integral_rad (conditional integration, Astrom & Hagglund 2006
//   ch. 3.5).
//   delta = clamp(delta_u, +-max) and then slew-limited to max_rate * dt from the last command, so
//   the command the rudder servo gets is one it can follow (rate awareness).
//
// Fixes the toolbox's defects 3 and 4 (../shared/reference/autobarge_vessel.md §8): the error is wrapped and
// the integral is a real accumulated integral. Gains are per radian of heading error, output in radians.
#pragma once

#include "bargepilot/autopilot/heading_controller.hpp"

namespace bargepilot::autopilot {

struct PidConfig {
  double kp = 2.0;                                ///< [rad/rad]
  double ki = 0.01;                               ///< [1/s]
  double kd = 20.0;                               ///< [s] on measured yaw rate
  double max_integral_rad = 0.08726646259971647;  ///< |K_i I| clamp [rad of rudder] (5 deg)
};

class PidHeadingController final : public HeadingController {
 public:
  /// Throws std::invalid_argument on negative or non-finite gains or limits.
  PidHeadingController(const PidConfig& cfg, const RudderLimits& limits);
  HeadingCommand compute(const HeadingControlInput& in) override;
  void reset(double rudder_rad) override;
  const char* name() const override { return "pid"; }
  double integral() const { return integral_; }
  /// Its slew limit starts from the applied command when it takes over (bumpless fallback).
  void track(double applied_rudder_rad) override { last_command_ = applied_rudder_rad; }

 private:
  PidConfig cfg_;
  RudderLimits lim_;
  double integral_ = 0.0;      ///< [rad s]
  double last_command_ = 0.0;  ///< [rad]
};

}  // namespace bargepilot::autopilot
