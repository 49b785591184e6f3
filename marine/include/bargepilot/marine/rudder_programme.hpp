// Rudder programmes of the standard manoeuvres (../shared/reference/imo_manoeuvring.md §3), fed with the
// measured heading: the one definition the in-process simulation (plant/manoeuvres.hpp run_zigzag) and the
// trials autopilot (autopilot/manoeuvre_trial.hpp) both execute.
#pragma once

#include <optional>
#include <vector>

namespace bargepilot::marine {

/// A turning-circle trial ends when the heading has changed by this much (two full circles: the
/// second one is the steady turn the steady-state figures are taken from).
inline constexpr double kTurningCircleEndRad = 4.0 * 3.14159265358979323846;

/// The rudder programme of a zig-zag test (../shared/reference/imo_manoeuvring.md §3): rudder δ to the first
/// side at the first execute; each time the heading change from the original course reaches ψ_z on the side
/// the rudder points to, the rudder is reversed (the next execute). Finished at the 5th execute, after the
/// second overshoot and one full period. Feed it the unwrapped heading change, + = starboard.
class ZigzagProgramme {
 public:
  /// rudder_rad: |δ|, its sign the first side (+ starboard); heading_change_rad: ψ_z > 0.
  /// Throws std::invalid_argument on a zero rudder or heading angle.
  ZigzagProgramme(double rudder_rad, double heading_change_rad);

  /// The present rudder command [rad].
  double rudder_command_rad() const { return cmd_sign_ * delta_; }
  /// Heading change [rad] at which the next execute is due (+ψ_z or −ψ_z).
  double switch_heading_change_rad() const { return cmd_sign_ * psi_z_; }
  /// If the heading change going from dpsi_prev to dpsi reaches the switch heading, the fraction of
  /// that interval at which it does (in (0, 1]); nullopt otherwise.
  std::optional<double> crossing(double dpsi_prev_rad, double dpsi_rad) const;
  /// Reverses the rudder at time t_s (the caller found the crossing).
  void execute(double t_s);
  /// Times [s] of the executes so far; the first is the start of the trial.
  const std::vector<double>& execute_times_s() const { return executes_; }
  bool finished() const { return executes_.size() >= 5; }
  double side() const { return side_; }
  double heading_change_rad() const { return psi_z_; }

 private:
  double delta_, psi_z_, side_, cmd_sign_;
  std::vector<double> executes_{0.0};
};

}  // namespace bargepilot::marine
