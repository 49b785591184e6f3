// Standard manoeuvres (turning circle, zig-zag, straight run) and the IMO MSC.137(76) criteria,
// simulated open-loop on one MmgVessel as ../shared/reference/imo_manoeuvring.md §4 prescribes:
//  * start from a steady straight run (u = V, v = r = 0, δ = 0) at the self-propulsion rpm for V,
//    or at the given rpm and the steady speed it produces; rpm held constant throughout;
//  * the rudder command jumps at the execute and the actual angle follows at the steering-gear rate;
//  * positions are those of the midship point, resolved into the original-course frame;
//  * the heading change is unwrapped (accumulated per step), events (90°/180°, zig-zag switching)
//    are interpolated between steps; zig-zag switching re-integrates the step in two parts so the
//    command changes at the interpolated crossing time; overshoot peaks are refined by a parabola
//    through the three samples around the extremum.
// Definitions (../shared/reference/imo_manoeuvring.md §3): advance/transfer at 90°, tactical diameter at
// 180°; OS1 follows the 2nd execute, OS2 the 3rd; initial_turning_time_s is the time from the 1st execute to
// the 2nd (heading change ψ_z); period_s is the time between the 2nd and the 4th execute (one full cycle of
// the steady oscillation).
//
// The same definitions serve a trial run through the processes (`bargepilot run` with an
// `own_ship.manoeuvre`): the autopilot executes marine's rudder programme (ZigzagProgramme,
// kTurningCircleEndRad, marine/rudder_programme.hpp), and the analysis computes the figures from the
// logged states with turning_metrics / zigzag_metrics (marine/manoeuvre_figures.hpp) — the functions
// run_turning / run_zigzag use on their own trajectory — so an in-process trial and a logged one are
// measured by one implementation.
#pragma once

#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "bargepilot/marine/imo_criteria.hpp"
#include "bargepilot/marine/manoeuvre_figures.hpp"
#include "bargepilot/marine/rudder_programme.hpp"
#include "bargepilot/plant/mmg_vessel.hpp"

namespace bargepilot::plant {

// The rudder programme, the figures and the IMO criteria are marine's (one definition for the
// in-process trials here, the trials autopilot and the analysis of a logged trial).
using marine::ImoCheck;
using marine::kTurningCircleEndRad;
using marine::TrajectorySample;
using marine::turning_metrics;
using marine::TurningResult;
using marine::zigzag_metrics;
using marine::ZigzagProgramme;
using marine::ZigzagResult;

struct ManoeuvreOptions {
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
Approach resolve_approach(const MmgModel& model, const ManoeuvreOptions& o);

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

TurningResult run_turning(const VesselParams& vessel, const ManoeuvreOptions& o);
ZigzagResult run_zigzag(const VesselParams& vessel, const ManoeuvreOptions& o);
StraightResult run_straight(const VesselParams& vessel, const ManoeuvreOptions& o);

/// The IMO criteria's particulars of a vessel: its length, scale and rudder limit.
marine::ImoVessel imo_vessel(const VesselParams& vessel);
/// marine/imo_criteria.hpp on the vessel's particulars.
inline double imo_length_over_speed_s(const VesselParams& vessel, double approach_speed_m_s) {
  return marine::imo_length_over_speed_s(imo_vessel(vessel), approach_speed_m_s);
}
inline std::vector<ImoCheck> imo_turning_checks(const VesselParams& vessel, const TurningResult& r) {
  return marine::imo_turning_checks(imo_vessel(vessel), r);
}
inline std::vector<ImoCheck> imo_zigzag_checks(const VesselParams& vessel, const ZigzagResult& r) {
  return marine::imo_zigzag_checks(imo_vessel(vessel), r);
}

}  // namespace bargepilot::plant
