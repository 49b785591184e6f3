#include "bargepilot/analysis/manoeuvre_indices.hpp"

#include <fmt/format.h>

#include <cmath>

#include "bargepilot/core/angles.hpp"
#include "bargepilot/marine/manoeuvre_figures.hpp"

namespace bargepilot::analysis {
namespace {

std::vector<ImoCriterion> convert(const std::vector<marine::ImoCheck>& in) {
  std::vector<ImoCriterion> out;
  out.reserve(in.size());
  for (const marine::ImoCheck& c : in) out.push_back({c.criterion, c.value, c.limit, c.unit, c.pass});
  return out;
}

double lerp(double a, double b, double w) { return a + w * (b - a); }

// The heading step: execute, step and response from the statuses and own states.
void heading_step_indices(const RunRecord& rec, double t0, double t_done, ManoeuvreIndices& m) {
  const AutopilotSample* exe = nullptr;
  for (const AutopilotSample& a : rec.autopilot) {
    if (a.mode != AutopilotMode::kManoeuvre || !std::isfinite(a.heading_ref_rad) ||
        !std::isfinite(a.course_ref_rad)) {
      continue;
    }
    if (std::abs(angle_diff(a.heading_ref_rad, a.course_ref_rad)) > 1e-9) {
      exe = &a;
      break;
    }
  }
  if (exe == nullptr) {
    m.notes.push_back("heading step: no AUTOPILOT_STATUS with the stepped heading reference");
    return;
  }
  const double psi0 = exe->course_ref_rad;
  const double step = angle_diff(exe->heading_ref_rad, exe->course_ref_rad);
  m.execute_time_s = exe->t_s - t0;
  m.execute_times_s = {0.0};
  m.heading_change_deg = rad_to_deg(step);
  std::vector<double> t, y;
  double dpsi = kNaN, last = kNaN;
  for (const OwnShipSample& s : rec.own) {
    if (!std::isfinite(s.t_s) || !std::isfinite(s.heading_rad)) continue;
    if (s.t_s < exe->t_s) {
      continue;
    }
    if (std::isfinite(t_done) && s.t_s > t_done) break;
    if (std::isnan(dpsi)) {
      dpsi = angle_diff(s.heading_rad, psi0);
      m.approach_speed_m_s = s.stw_m_s;
      m.approach_rpm = s.propeller_rpm;
    } else {
      dpsi += angle_diff(s.heading_rad, last);
    }
    last = s.heading_rad;
    t.push_back(s.t_s - exe->t_s);
    y.push_back(dpsi);
  }
  if (t.size() < 3) {
    m.notes.push_back("heading step: fewer than 3 own-ship states after the step");
    return;
  }
  const double band = 0.05 * std::abs(step);
  const StepResponse r = step_response(t, y, step, band);
  m.rise_time_s = r.rise_time_s;
  m.step_overshoot_deg = rad_to_deg(r.overshoot);
  m.settling_time_s = r.settling_time_s;
  m.settling_band_deg = rad_to_deg(band);
  m.steady_state_error_deg = rad_to_deg(r.steady_state_error);
  m.completed = std::isfinite(t_done) && std::isfinite(r.rise_time_s);
  if (std::isnan(r.settling_time_s)) m.notes.push_back("heading step: not settled within the trial");
}

}  // namespace

StepResponse step_response(const std::vector<double>& t, const std::vector<double>& y, double step,
                           double band) {
  StepResponse r;
  if (t.size() != y.size() || t.size() < 2 || !(std::abs(step) > 0.0)) return r;
  const double sgn = step > 0.0 ? 1.0 : -1.0, mag = std::abs(step);
  // Normalised response, 0 at the start, 1 at the step.
  auto at_fraction = [&](double f) {
    for (std::size_t i = 1; i < t.size(); ++i) {
      const double a = sgn * y[i - 1] / mag, b = sgn * y[i] / mag;
      if (a < f && b >= f) return t[i - 1] + (f - a) / (b - a) * (t[i] - t[i - 1]);
    }
    return sgn * y.front() / mag >= f ? t.front() : kNaN;
  };
  r.rise_time_s = at_fraction(0.9) - at_fraction(0.1);
  double over = 0.0;
  for (double v : y) over = std::max(over, sgn * v - mag);
  r.overshoot = over;
  r.settling_time_s = 0.0;
  for (std::size_t i = 0; i < t.size(); ++i) {
    if (std::abs(y[i] - step) > band) r.settling_time_s = i + 1 < t.size() ? t[i + 1] - t.front() : kNaN;
  }
  const double t_from = t.back() - 0.1 * (t.back() - t.front());
  double sum = 0.0;
  int n = 0;
  for (std::size_t i = 0; i < t.size(); ++i) {
    if (t[i] >= t_from) {
      sum += step - y[i];
      ++n;
    }
  }
  r.steady_state_error = n > 0 ? sum / n : kNaN;
  return r;
}

namespace {

// The heading step trial: "heading_step:<controller>", the last trial status naming the controller
// in use.
void heading_step_trial(const RunRecord& rec, double t_done, ManoeuvreIndices& m) {
  for (const AutopilotSample& a : rec.autopilot) {
    if ((a.mode == AutopilotMode::kManoeuvre || a.mode == AutopilotMode::kManoeuvreDone) &&
        a.controller.rfind("heading_step:", 0) == 0) {
      m.controller = a.controller.substr(13);
    }
  }
  m.type = "heading_step";
  heading_step_indices(rec, rec.reference_time_s(), t_done, m);
}

// Executes [s, absolute]: the first non-zero rudder command of the trial, then each reversal; the
// first one's rudder angle is the trial's.
std::vector<double> rudder_executes(const RunRecord& rec, ManoeuvreIndices& m) {
  std::vector<double> exe_abs;
  double last_cmd = 0.0;
  for (const ActuatorSample& c : rec.actuator) {
    if (c.mode != "manoeuvre" || !std::isfinite(c.rudder_rad) || c.rudder_rad == 0.0) continue;
    if (exe_abs.empty() || c.rudder_rad * last_cmd < 0.0) exe_abs.push_back(c.t_s);
    if (exe_abs.size() == 1 && std::isnan(m.rudder_deg)) m.rudder_deg = rad_to_deg(c.rudder_rad);
    last_cmd = c.rudder_rad;
  }
  return exe_abs;
}

// The zig-zag's heading change psi_z [rad] from the first trial status after the first execute; NaN
// if there is none.
double zigzag_heading_change(const RunRecord& rec, double t_e0) {
  for (const AutopilotSample& a : rec.autopilot) {
    if (a.mode == AutopilotMode::kManoeuvre && a.t_s >= t_e0 && std::isfinite(a.heading_ref_rad) &&
        std::isfinite(a.course_ref_rad)) {
      return std::abs(angle_diff(a.heading_ref_rad, a.course_ref_rad));
    }
  }
  return kNaN;
}

// Own states from the first execute to the end of the trial; the state at the execute itself
// interpolated between its neighbours (in lockstep it is a logged state).
std::vector<marine::TrajectorySample> trial_trajectory(const RunRecord& rec, double t_e0, double t_done,
                                                       ManoeuvreIndices& m) {
  std::vector<marine::TrajectorySample> tr;
  const std::vector<OwnShipSample>& own = rec.own;
  double dpsi = 0.0, last_psi = kNaN;
  for (std::size_t i = 0; i < own.size(); ++i) {
    const OwnShipSample& s = own[i];
    if (!std::isfinite(s.t_s) || !std::isfinite(s.heading_rad) || s.t_s < t_e0) continue;
    if (std::isfinite(t_done) && s.t_s > t_done) break;
    if (tr.empty()) {
      OwnShipSample e = s;
      if (s.t_s > t_e0 && i > 0 && std::isfinite(own[i - 1].t_s) && std::isfinite(own[i - 1].heading_rad)) {
        const OwnShipSample& p = own[i - 1];
        const double w = (t_e0 - p.t_s) / (s.t_s - p.t_s);
        e.t_s = t_e0;
        e.north_m = lerp(p.north_m, s.north_m, w);
        e.east_m = lerp(p.east_m, s.east_m, w);
        e.heading_rad = wrap_pi(p.heading_rad + w * angle_diff(s.heading_rad, p.heading_rad));
        e.stw_m_s = lerp(p.stw_m_s, s.stw_m_s, w);
        e.propeller_rpm = lerp(p.propeller_rpm, s.propeller_rpm, w);
      } else if (s.t_s - t_e0 > 1.0) {
        m.notes.push_back(fmt::format("first own state {:.2f} s after the execute", s.t_s - t_e0));
      }
      m.approach_speed_m_s = e.stw_m_s;
      m.approach_rpm = e.propeller_rpm;
      last_psi = e.heading_rad;
      if (e.t_s < s.t_s) {
        tr.push_back({e.t_s - t_e0, e.north_m, e.east_m, e.heading_rad, 0.0, e.u_m_s, e.v_m_s, e.r_rad_s,
                      e.rudder_rad, e.propeller_rpm});
      }
    }
    dpsi += angle_diff(s.heading_rad, last_psi);
    last_psi = s.heading_rad;
    tr.push_back({s.t_s - t_e0, s.north_m, s.east_m, s.heading_rad, dpsi, s.u_m_s, s.v_m_s, s.r_rad_s,
                  s.rudder_rad, s.propeller_rpm});
  }
  return tr;
}

void turning_figures(const std::vector<marine::TrajectorySample>& tr,
                     const std::optional<marine::ImoVessel>& vessel, ManoeuvreIndices& m) {
  marine::TurningResult r = marine::turning_metrics(tr, m.approach_speed_m_s);
  m.completed = r.completed;
  m.advance_m = r.advance_m;
  m.transfer_m = r.transfer_m;
  m.tactical_diameter_m = r.tactical_diameter_m;
  m.time_to_90_s = r.time_to_90_s;
  m.time_to_180_s = r.time_to_180_s;
  m.steady_turning_radius_m = r.steady_turning_radius_m;
  m.steady_speed_m_s = r.steady_speed_mps;
  m.steady_drift_deg = r.steady_drift_deg;
  m.speed_loss_ratio = r.speed_loss_ratio;
  if (!r.completed) m.notes.push_back("turning circle: 180 deg heading change not reached");
  if (vessel) {
    r.length_m = vessel->length_m;
    r.rudder_deg = m.rudder_deg;
    r.approach_speed_mps = m.approach_speed_m_s;
    m.imo = convert(marine::imo_turning_checks(*vessel, r));
  }
}

void zigzag_figures(const std::vector<marine::TrajectorySample>& tr,
                    const std::optional<marine::ImoVessel>& vessel, double psi_z, ManoeuvreIndices& m) {
  const double side = m.rudder_deg < 0.0 ? -1.0 : 1.0;
  marine::ZigzagResult z = marine::zigzag_metrics(tr, m.execute_times_s, psi_z, side);
  m.completed = z.completed;
  m.overshoot1_deg = z.overshoot1_deg;
  m.overshoot2_deg = z.overshoot2_deg;
  m.initial_turning_time_s = z.initial_turning_time_s;
  m.initial_turning_distance_m = z.initial_turning_distance_m;
  m.period_s = z.period_s;
  if (!z.completed) m.notes.push_back("zig-zag: second overshoot or fourth execute not reached");
  if (vessel) {
    z.length_m = vessel->length_m;
    // The criteria are selected by the nominal angles (10/10, 20/20): the logged values are those
    // angles converted to radians and back, equal to within rounding.
    z.rudder_deg = std::round(m.rudder_deg * 1e6) / 1e6;
    z.heading_deg = std::round(m.heading_change_deg * 1e6) / 1e6;
    z.approach_speed_mps = m.approach_speed_m_s;
    m.imo = convert(marine::imo_zigzag_checks(*vessel, z));
  }
}

}  // namespace

std::optional<ManoeuvreIndices> manoeuvre_indices(const RunRecord& rec,
                                                  const std::optional<marine::ImoVessel>& vessel) {
  ManoeuvreIndices m;
  double t_done = kNaN;
  for (const AutopilotSample& a : rec.autopilot) {
    if (a.mode != AutopilotMode::kManoeuvre && a.mode != AutopilotMode::kManoeuvreDone) continue;
    if (m.type.empty()) m.type = a.controller;
    if (a.mode == AutopilotMode::kManoeuvreDone && std::isnan(t_done)) t_done = a.t_s;
  }
  if (m.type.empty()) return std::nullopt;
  if (m.type.rfind("heading_step", 0) == 0) {
    heading_step_trial(rec, t_done, m);
    return m;
  }
  if (m.type != "turning_circle" && m.type != "zigzag") {
    m.notes.push_back(fmt::format("unknown trial '{}' in AUTOPILOT_STATUS.controller", m.type));
    return m;
  }
  const double t0 = rec.reference_time_s();

  const std::vector<double> exe_abs = rudder_executes(rec, m);
  if (exe_abs.empty()) {
    m.notes.push_back("no rudder execute in ACTUATOR_CMD (mode \"manoeuvre\")");
    return m;
  }
  const double t_e0 = exe_abs.front();
  m.execute_time_s = t_e0 - t0;
  for (double t : exe_abs) m.execute_times_s.push_back(t - t_e0);

  double psi_z = kNaN;
  if (m.type == "zigzag") {
    psi_z = zigzag_heading_change(rec, t_e0);
    if (std::isnan(psi_z)) {
      m.notes.push_back("no zig-zag status after the first execute: heading change psi_z unknown");
      return m;
    }
    m.heading_change_deg = rad_to_deg(psi_z);
  }

  const std::vector<marine::TrajectorySample> tr = trial_trajectory(rec, t_e0, t_done, m);
  if (tr.size() < 3) {
    m.notes.push_back("fewer than 3 own-ship states after the first execute");
    return m;
  }
  if (vessel) m.length_m = vessel->length_m;
  if (m.type == "turning_circle") {
    turning_figures(tr, vessel, m);
  } else {
    zigzag_figures(tr, vessel, psi_z, m);
  }
  return m;
}

}  // namespace bargepilot::analysis
