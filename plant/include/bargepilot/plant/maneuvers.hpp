// Standard manoeuvres (turning circle, zig-zag, straight run) and the IMO MSC.137(76) criteria,
// simulated open-loop on one MmgVessel as imo_manoeuvring.md §4 prescribes:
//  * start from a steady straight run (u = V, v = r = 0, δ = 0) at the self-propulsion rpm for V,
//    or at the given rpm and the steady speed it produces; rpm held constant throughout;
//  * the rudder command jumps at the execute and the actual angle follows at the steering-gear rate;
//  * positions are those of the midship point, resolved into the original-course frame;
//  * the heading change is unwrapped (accumulated per step), events (90°/180°, zig-zag switching)
//    are interpolated between steps; zig-zag switching re-integrates the step in two parts so the
//    command changes at the interpolated crossing time; overshoot peaks are refined by a parabola
//    through the three samples around the extremum.
// Definitions (imo_manoeuvring.md §3): advance/transfer at 90°, tactical diameter at 180°;
// OS1 follows the 2nd execute, OS2 the 3rd; initial_turning_time_s is the time from the 1st execute
// to the 2nd (heading change ψ_z); period_s is the time between the 2nd and the 4th execute (one
// full cycle of the steady oscillation).
//
// The same definitions serve a trial run through the processes (`bargepilot run` with an
// `own_ship.manoeuvre`): the autopilot executes the rudder programme below (ZigzagProgramme,
// kTurningCircleEndRad), and the analysis computes the figures from the logged states with
// turning_metrics / zigzag_metrics — the functions run_turning / run_zigzag use on their own
// trajectory — so an in-process trial and a logged one are measured by one implementation.
#pragma once

#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "bargepilot/plant/mmg_vessel.hpp"

namespace bargepilot::plant {

struct ManeuverOptions {
  double rudder_rad = 35.0 * 3.14159265358979323846 / 180.0;             ///< δ (sign: first turn direction)
  double heading_change_rad = 10.0 * 3.14159265358979323846 / 180.0;     ///< ψ_z of a zig-zag
  double rpm = std::numeric_limits<double>::quiet_NaN();                 ///< NaN: from approach speed
  double approach_speed_m_s = std::numeric_limits<double>::quiet_NaN();  ///< NaN: from rpm or service speed
  double depth_m = std::numeric_limits<double>::infinity();              ///< water depth (inf = deep)
  double dt_s = 0.05;
  double initial_heading_rad = 0.0;
  bool start_from_rest = false;  ///< straight run only
  bool record_trajectory = false;
  double max_time_s = std::numeric_limits<double>::quiet_NaN();  ///< NaN: automatic
};

/// One state of a trial. t_s from the first execute; heading_change_rad unwrapped from the heading
/// at the first execute (+ = starboard); north/east in N; rudder is the actual angle.
struct TrajectorySample {
  double t_s, north_m, east_m, heading_rad, heading_change_rad, u_m_s, v_m_s, r_rad_s, rudder_rad, rpm;
};

/// A turning-circle trial ends when the heading has changed by this much (two full circles: the
/// second one is the steady turn the steady-state figures are taken from).
inline constexpr double kTurningCircleEndRad = 4.0 * 3.14159265358979323846;

/// The rudder programme of a zig-zag test (imo_manoeuvring.md §3): rudder δ to the first side at the
/// first execute; each time the heading change from the original course reaches ψ_z on the side the
/// rudder points to, the rudder is reversed (the next execute). Finished at the 5th execute, after
/// the second overshoot and one full period. Feed it the unwrapped heading change, + = starboard.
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

struct Approach {
  double speed_m_s = 0.0;
  double rpm = 0.0;
};

/// rpm at which X_H + X_P = 0 at surge u (v = r = δ = 0). NaN if above rpm_max.
double self_propulsion_rpm(const MmgModel& model, double u_m_s);
/// Steady straight-run speed through the water at rpm (root of X_H + X_P = 0 in u).
double steady_straight_speed(const MmgModel& model, double rpm);
/// The approach condition the options describe (speed and rpm consistent with each other).
/// Throws std::invalid_argument when the speed needs more than rpm_max.
Approach resolve_approach(const MmgModel& model, const ManeuverOptions& o);

struct TurningResult {
  double length_m = 0.0;
  double approach_speed_mps = 0.0;
  double rpm = 0.0;
  double rudder_deg = 0.0;
  double advance_m = std::numeric_limits<double>::quiet_NaN();
  double transfer_m = std::numeric_limits<double>::quiet_NaN();
  double tactical_diameter_m = std::numeric_limits<double>::quiet_NaN();
  double steady_turning_radius_m = std::numeric_limits<double>::quiet_NaN();
  double steady_speed_mps = std::numeric_limits<double>::quiet_NaN();
  double steady_drift_deg = std::numeric_limits<double>::quiet_NaN();
  double speed_loss_ratio = std::numeric_limits<double>::quiet_NaN();  ///< steady speed / approach speed
  double time_to_90_s = std::numeric_limits<double>::quiet_NaN();
  double time_to_180_s = std::numeric_limits<double>::quiet_NaN();
  bool completed = false;  ///< reached 180° (and ran on to a steady turn)
  bool grounded = false;
  std::vector<TrajectorySample> trajectory;
};

struct ZigzagResult {
  double length_m = 0.0;
  double approach_speed_mps = 0.0;
  double rpm = 0.0;
  double rudder_deg = 0.0;
  double heading_deg = 0.0;
  double overshoot1_deg = std::numeric_limits<double>::quiet_NaN();
  double overshoot2_deg = std::numeric_limits<double>::quiet_NaN();
  double initial_turning_time_s = std::numeric_limits<double>::quiet_NaN();
  double initial_turning_distance_m = std::numeric_limits<double>::quiet_NaN();  ///< track length to ψ_z
  double period_s = std::numeric_limits<double>::quiet_NaN();
  std::vector<double> execute_times_s;
  bool completed = false;
  bool grounded = false;
  std::vector<TrajectorySample> trajectory;
};

struct StraightResult {
  double length_m = 0.0;
  double rpm = 0.0;
  double initial_speed_mps = 0.0;
  double steady_speed_mps = std::numeric_limits<double>::quiet_NaN();
  double time_to_95_percent_s = std::numeric_limits<double>::quiet_NaN();
  double distance_m = 0.0;
  double time_s = 0.0;
  bool completed = false;
  std::vector<TrajectorySample> trajectory;
};

/// Turning-circle figures from a trial trajectory (sample 0 = the execute; original course = its
/// heading; origin = its position): advance and transfer at 90°, tactical diameter at 180° and their
/// times, interpolated linearly between samples; steady speed, radius and drift from the last sample
/// (meaningful when the trajectory runs past 180° into the steady turn). `completed` = reached 180°.
/// Fills only these fields; the caller sets the approach, rudder, length and grounding.
TurningResult turning_metrics(const std::vector<TrajectorySample>& trajectory, double approach_speed_m_s);
/// Zig-zag figures from a trial trajectory and its execute times (ZigzagProgramme): OS1 = peak of
/// side·Δψ after the 2nd execute minus ψ_z, OS2 = peak of −side·Δψ after the 3rd minus ψ_z (peaks
/// refined by a parabola through the three samples around the extremum), initial turning time and
/// track length to the 2nd execute, period = 4th − 2nd execute. `completed` = both overshoots and 4
/// executes found. Fills only these fields.
ZigzagResult zigzag_metrics(const std::vector<TrajectorySample>& trajectory,
                            const std::vector<double>& execute_times_s, double heading_change_rad,
                            double side);

TurningResult run_turning(const VesselParams& vessel, const ManeuverOptions& o);
ZigzagResult run_zigzag(const VesselParams& vessel, const ManeuverOptions& o);
StraightResult run_straight(const VesselParams& vessel, const ManeuverOptions& o);

/// One IMO MSC.137(76) criterion, evaluated.
struct ImoCheck {
  std::string criterion;
  double value = 0.0;
  double limit = 0.0;
  std::string unit;
  bool pass = false;
};

/// L/V at full scale [s] (√scale · L/V for a model), as the overshoot criteria need.
double imo_length_over_speed_s(const VesselParams& vessel, double approach_speed_m_s);
/// Turning-ability criteria (advance <= 4.5 L, tactical diameter <= 5 L); only for |δ| >= 35° or
/// the vessel's maximum rudder angle, empty otherwise.
std::vector<ImoCheck> imo_turning_checks(const VesselParams& vessel, const TurningResult& r);
/// 10°/10°: OS1, OS2 (limits from L/V) and initial turning (<= 2.5 L); 20°/20°: OS1 <= 25°.
std::vector<ImoCheck> imo_zigzag_checks(const VesselParams& vessel, const ZigzagResult& r);

}  // namespace bargepilot::plant
