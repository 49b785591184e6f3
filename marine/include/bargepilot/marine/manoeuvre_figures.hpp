// The figures of the standard manoeuvres (../shared/reference/imo_manoeuvring.md §3) from a trial trajectory,
// whoever produced it: the plant's in-process trial (plant/manoeuvres.hpp run_turning / run_zigzag) or the
// own-ship states logged during a trial through the processes (analysis/manoeuvre_indices.hpp), so
// both are measured by one implementation.
// Definitions: advance/transfer at 90°, tactical diameter at 180°; OS1 follows the 2nd execute, OS2
// the 3rd; initial_turning_time_s is the time from the 1st execute to the 2nd (heading change ψ_z);
// period_s is the time between the 2nd and the 4th execute (one full cycle of the steady
// oscillation). Positions are those of the midship point, in the original-course frame.
#pragma once

#include <limits>
#include <vector>

namespace bargepilot::marine {

/// One state of a trial. t_s from the first execute; heading_change_rad unwrapped from the heading
/// at the first execute (+ = starboard); north/east in N; rudder is the actual angle.
struct TrajectorySample {
  double t_s, north_m, east_m, heading_rad, heading_change_rad, u_m_s, v_m_s, r_rad_s, rudder_rad, rpm;
};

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

}  // namespace bargepilot::marine
