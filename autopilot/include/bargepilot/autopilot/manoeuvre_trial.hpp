// A manoeuvring trial run by the autopilot instead of track keeping: the turning circle or the
// zig-zag of ../shared/reference/imo_manoeuvring.md §3, executed the way a trials autopilot does it on a real
// ship — open loop, rudder programme on the measured heading, propeller held at the approach rpm — or a
// heading step, closed loop through the configured heading controller (PID or MPC) with no guidance:
// the controller-alone demo. The rudder
// programme is marine's (marine/rudder_programme.hpp), so a trial through the processes and an
// in-process `bargepilot manoeuvre` follow one definition; the figures are computed afterwards from
// the logged states (analysis/manoeuvre_indices.hpp).
//
// Phases, reported in the `mode` of ACTUATOR_CMD / AUTOPILOT_STATUS:
//   manoeuvre       approach (rudder 0 for execute_after_s from the first own state), then the
//                   programme from the first execute on
//   manoeuvre_done  turning circle: heading changed by kTurningCircleEndRad; zig-zag: 5th execute;
//                   heading step: duration_s after the step. Rudder midships (zig-zag, turning) or
//                   still holding the new heading (step), rpm held; the run ends here.
// Status fields in a trial: controller = "turning_circle" | "zigzag" | "heading_step:pid" |
// "heading_step:mpc" (the controller whose command was used); course_ref_rad = the original course
// (heading at the first execute); heading_ref_rad = the heading of the next zig-zag execute, the
// original course for a turning circle, the commanded heading of a step (original + step after the
// execute); cross_track_error_m = lateral distance from the original course line through the
// execute point (+ = starboard), i.e. the transfer.
#pragma once

#include <optional>
#include <string>

#include "bargepilot/autopilot/types.hpp"
#include "bargepilot/marine/rudder_programme.hpp"

namespace bargepilot::autopilot {

struct ManoeuvreConfig {
  enum class Kind { kNone, kTurningCircle, kZigzag, kHeadingStep };
  Kind kind = Kind::kNone;
  double rudder_rad = 0.6108652381980153;           ///< δ, 35°; sign = side of the (first) turn
  double heading_change_rad = 0.17453292519943295;  ///< ψ_z of a zig-zag, 10°; the step (signed)
  double speed_m_s = 0.0;        ///< approach speed -> rpm via speed_to_rpm; 0 = measured at start
  double execute_after_s = 0.0;  ///< straight approach with rudder 0 before the first execute
  double duration_s = 180.0;     ///< heading step: length of the trial after the step
};

/// "turning_circle" / "zigzag" / "heading_step" / "none".
std::string to_string(ManoeuvreConfig::Kind kind);

/// What the trial commands this cycle.
struct TrialCommand {
  AutopilotMode mode = AutopilotMode::kManoeuvre;  ///< kManoeuvre or kManoeuvreDone
  bool closed_loop = false;  ///< heading step: the heading controller steers to heading_ref_rad
  double rudder_rad = 0.0;   ///< open-loop trials (and the approach): the rudder command
  double propeller_rpm = 0.0;
  double course_ref_rad = 0.0;
  double heading_ref_rad = 0.0;
  double speed_ref_m_s = 0.0;
  double cross_track_error_m = 0.0;
  std::string detail;
};

class ManoeuvreTrial {
 public:
  /// Throws std::invalid_argument for kind kNone, a zero rudder or (zig-zag, step) heading angle.
  ManoeuvreTrial(const ManoeuvreConfig& cfg, const VesselModelInfo& vessel);

  /// One cycle on a fresh own state at time `now`.
  TrialCommand step(const OwnState& s, Micros now);

 private:
  ManoeuvreConfig cfg_;
  VesselModelInfo vessel_;
  std::optional<marine::ZigzagProgramme> zigzag_;
  double rudder_rad_ = 0.0;  ///< turning circle: δ clamped to the vessel's limit
  Micros t_first_ = -1;      ///< first own state
  Micros t_execute_ = -1;    ///< first execute
  double rpm_ = 0.0, speed_m_s_ = 0.0;
  double psi0_ = 0.0, last_heading_ = 0.0, dpsi_ = 0.0;
  double north0_ = 0.0, east0_ = 0.0;
  bool finished_ = false;
};

}  // namespace bargepilot::autopilot
