// The figures of a manoeuvring trial (turning circle, zig-zag, heading step) recovered from a run
// record: what
// `bargepilot run` reports for a scenario with `own_ship.manoeuvre` and `bargepilot analyze`
// recomputes from its log. The figures are computed by marine's turning_metrics /
// zigzag_metrics (marine/manoeuvre_figures.hpp), the functions the in-process `bargepilot manoeuvre` uses, on
// the logged own-ship states; definitions are those of ../shared/reference/imo_manoeuvring.md §3.
//
// What is read from the record:
//   the trial       AUTOPILOT_STATUS samples in mode "manoeuvre"/"manoeuvre_done"; their
//                   `controller` names it ("turning_circle" or "zigzag")
//   executes        ACTUATOR_CMD in mode "manoeuvre": the first non-zero rudder command is the first
//                   execute, each reversal of the commanded rudder the next one
//   ψ_z             |wrap(heading_ref − course_ref)| of a zig-zag status after the first execute
//                   (the autopilot reports the next execute heading and the original course)
//   states          VESSEL_STATE of the own ship from the first execute on (the state at the
//                   execute interpolated linearly); heading change unwrapped sample by sample
// A heading step (closed loop, the autopilot's heading controller alone) is read the same way: its
// execute is the first status whose heading_ref differs from course_ref (the original heading), the
// step is that difference, and its figures are those of step_response() below.
// Positions are the midship point in N resolved into the original-course frame; times are from the
// first execute. With a current, the figures are over ground (as measured on a real trial before the
// current correction).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "bargepilot/analysis/run_record.hpp"
#include "bargepilot/marine/imo_criteria.hpp"

namespace bargepilot::analysis {

/// One IMO MSC.137(76) criterion, evaluated (only with a vessel file: L/V needs the scale).
struct ImoCriterion {
  std::string criterion;
  double value = kNaN;
  double limit = kNaN;
  std::string unit;
  bool pass = false;
};

/// Step response of a heading (or any) signal: y(t) from 0 towards `step` (signed), t from the step.
///   rise_time_s        10 % -> 90 % of the step, interpolated between samples
///   overshoot          largest excursion beyond the step, in the step's units, >= 0
///   settling_time_s    time of the first sample after the last one with |y - step| > `band` (0 if
///                      never outside; NaN if still outside at
///                      the end: not settled)
///   steady_state_error mean of (step - y) over the last 10 % of the samples' time span
struct StepResponse {
  double rise_time_s = kNaN;
  double overshoot = kNaN;
  double settling_time_s = kNaN;
  double steady_state_error = kNaN;
};
StepResponse step_response(const std::vector<double>& t_s, const std::vector<double>& y, double step,
                           double band);

struct ManoeuvreIndices {
  std::string type;                  ///< "turning_circle", "zigzag" or "heading_step"
  std::string controller;            ///< heading step: "pid" or "mpc" (the controller of the last cycle)
  double execute_time_s = kNaN;      ///< first execute, relative to the record's t0
  double rudder_deg = kNaN;          ///< commanded, sign = first side
  double heading_change_deg = kNaN;  ///< ψ_z (zig-zag)
  double approach_speed_m_s = kNaN;  ///< speed through water at the first execute
  double approach_rpm = kNaN;
  bool completed = false;  ///< the trial's figures were all found
  // Turning circle
  double advance_m = kNaN, transfer_m = kNaN, tactical_diameter_m = kNaN;
  double time_to_90_s = kNaN, time_to_180_s = kNaN;
  double steady_turning_radius_m = kNaN, steady_speed_m_s = kNaN, steady_drift_deg = kNaN,
         speed_loss_ratio = kNaN;
  // Zig-zag
  double overshoot1_deg = kNaN, overshoot2_deg = kNaN;
  double initial_turning_time_s = kNaN, initial_turning_distance_m = kNaN, period_s = kNaN;
  std::vector<double> execute_times_s;  ///< from the first execute
  // Heading step (heading_change_deg is the step, signed; 5 % of it is the settling band)
  double rise_time_s = kNaN, step_overshoot_deg = kNaN, settling_time_s = kNaN, settling_band_deg = kNaN,
         steady_state_error_deg = kNaN;
  /// Lengths in ship lengths where a vessel length is known (NaN otherwise).
  double length_m = kNaN;
  std::vector<ImoCriterion> imo;
  std::vector<std::string> notes;
};

/// The trial in `record`, or nullopt when the record holds none. `vessel` (optional) gives the
/// length, scale and rudder limit for the IMO criteria; without it they are left out.
std::optional<ManoeuvreIndices> manoeuvre_indices(const RunRecord& record,
                                                  const std::optional<marine::ImoVessel>& vessel = {});

}  // namespace bargepilot::analysis
