#include "bargepilot/plant/manoeuvres.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "bargepilot/core/angles.hpp"

namespace bargepilot::plant {

namespace {

double nan() { return std::numeric_limits<double>::quiet_NaN(); }

double default_max_time(const VesselParams& v, double speed) {
  return 200.0 * v.length_m / std::max(speed, 0.1 * v.service_speed_m_s);
}

// Shared bookkeeping of a run: unwrapped heading change, original-course frame, track length.
struct RunFrame {
  double psi0 = 0.0, c0 = 1.0, s0 = 0.0;
  double t = 0.0, dpsi = 0.0, along = 0.0, across = 0.0, track = 0.0;
  double last_psi = 0.0;

  void start(const MmgState& s) {
    psi0 = last_psi = s.psi_rad;
    c0 = std::cos(psi0);
    s0 = std::sin(psi0);
  }
  void update(const MmgState& s, double dt, double prev_north, double prev_east) {
    t += dt;
    dpsi += angle_diff(s.psi_rad, last_psi);
    last_psi = s.psi_rad;
    along = s.north_m * c0 + s.east_m * s0;
    across = -s.north_m * s0 + s.east_m * c0;
    track += std::hypot(s.north_m - prev_north, s.east_m - prev_east);
  }
};

TrajectorySample sample(const RunFrame& f, const MmgVessel& v) {
  const MmgState& s = v.state();
  return {f.t, s.north_m, s.east_m, s.psi_rad, f.dpsi, s.u_m_s, s.v_m_s, s.r_rad_s, v.rudder_rad(), v.rpm()};
}

}  // namespace

double self_propulsion_rpm(const MmgModel& model, double u) {
  const ActuatorLimits& a = model.vessel().actuators;
  if (model.straight_run_surge_force(u, a.rpm_max) < 0.0) return nan();
  double lo = a.rpm_min, hi = a.rpm_max;
  if (model.straight_run_surge_force(u, lo) >= 0.0) return lo;
  for (int i = 0; i < 100; ++i) {
    const double mid = 0.5 * (lo + hi);
    (model.straight_run_surge_force(u, mid) < 0.0 ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

double steady_straight_speed(const MmgModel& model, double rpm) {
  if (!(rpm > 0.0)) return 0.0;
  double lo = 0.0, hi = 10.0 * model.vessel().service_speed_m_s;
  if (model.straight_run_surge_force(hi, rpm) > 0.0) return hi;
  for (int i = 0; i < 100; ++i) {
    const double mid = 0.5 * (lo + hi);
    (model.straight_run_surge_force(mid, rpm) > 0.0 ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

Approach resolve_approach(const MmgModel& model, const ManoeuvreOptions& o) {
  const VesselParams& v = model.vessel();
  Approach a;
  const bool have_speed = std::isfinite(o.approach_speed_m_s);
  const bool have_rpm = std::isfinite(o.rpm);
  if (have_rpm && (o.rpm < v.actuators.rpm_min || o.rpm > v.actuators.rpm_max)) {
    throw std::invalid_argument(fmt::format("rpm {:g} is outside the vessel's range [{:g}, {:g}]", o.rpm,
                                            v.actuators.rpm_min, v.actuators.rpm_max));
  }
  if (have_speed && !(o.approach_speed_m_s > 0.0)) {
    throw std::invalid_argument(
        fmt::format("approach speed {:g} m/s must be positive", o.approach_speed_m_s));
  }
  if (have_speed && have_rpm) {
    a.speed_m_s = o.approach_speed_m_s;
    a.rpm = o.rpm;
  } else if (have_rpm) {
    a.rpm = o.rpm;
    a.speed_m_s = steady_straight_speed(model, o.rpm);
  } else {
    a.speed_m_s = have_speed ? o.approach_speed_m_s : v.service_speed_m_s;
    a.rpm = self_propulsion_rpm(model, a.speed_m_s);
    if (std::isnan(a.rpm)) {
      throw std::invalid_argument(fmt::format("approach speed {:g} m/s needs more than rpm_max = {:g} rpm",
                                              a.speed_m_s, v.actuators.rpm_max));
    }
  }
  return a;
}

TurningResult run_turning(const VesselParams& vessel, const ManoeuvreOptions& o) {
  MmgVessel ves(vessel);
  const ConstantDepthWater water(o.depth_m);
  ves.model().set_depth(o.depth_m);
  const Approach ap = resolve_approach(ves.model(), o);

  ves.reset({0.0, 0.0}, o.initial_heading_rad, ap.speed_m_s, ap.rpm);
  ves.set_command(o.rudder_rad, ap.rpm);
  RunFrame f;
  f.start(ves.state());
  const double t_max = std::isfinite(o.max_time_s) ? o.max_time_s : default_max_time(vessel, ap.speed_m_s);
  std::vector<TrajectorySample> tr{sample(f, ves)};
  bool grounded = false;
  while (f.t < t_max && std::abs(f.dpsi) < kTurningCircleEndRad) {
    const double pn = ves.state().north_m, pe = ves.state().east_m;
    ves.step(o.dt_s, water, nullptr);
    f.update(ves.state(), o.dt_s, pn, pe);
    grounded = grounded || ves.grounded();
    tr.push_back(sample(f, ves));
  }
  TurningResult r = turning_metrics(tr, ap.speed_m_s);
  r.length_m = vessel.length_m;
  r.approach_speed_mps = ap.speed_m_s;
  r.rpm = ap.rpm;
  r.rudder_deg =
      rad_to_deg(std::clamp(o.rudder_rad, -vessel.actuators.rudder_max_rad, vessel.actuators.rudder_max_rad));
  r.grounded = grounded;
  if (o.record_trajectory) r.trajectory = std::move(tr);
  return r;
}

ZigzagResult run_zigzag(const VesselParams& vessel, const ManoeuvreOptions& o) {
  MmgVessel ves(vessel);
  const ConstantDepthWater water(o.depth_m);
  ves.model().set_depth(o.depth_m);
  const Approach ap = resolve_approach(ves.model(), o);
  const double delta = std::clamp(std::abs(o.rudder_rad), 0.0, vessel.actuators.rudder_max_rad);
  ZigzagProgramme prog(o.rudder_rad < 0.0 ? -delta : delta, o.heading_change_rad);

  ves.reset({0.0, 0.0}, o.initial_heading_rad, ap.speed_m_s, ap.rpm);
  ves.set_command(prog.rudder_command_rad(), ap.rpm);
  RunFrame f;
  f.start(ves.state());
  const double t_max = std::isfinite(o.max_time_s) ? o.max_time_s : default_max_time(vessel, ap.speed_m_s);
  std::vector<TrajectorySample> tr{sample(f, ves)};
  bool grounded = false;
  auto advance = [&](double dt) {
    const double pn = ves.state().north_m, pe = ves.state().east_m;
    ves.step(dt, water, nullptr);
    f.update(ves.state(), dt, pn, pe);
    grounded = grounded || ves.grounded();
  };
  while (f.t < t_max && !prog.finished()) {
    const MmgVessel before = ves;
    const RunFrame f_before = f;
    advance(o.dt_s);
    if (const std::optional<double> w = prog.crossing(f_before.dpsi, f.dpsi)) {
      // Re-integrate: up to the interpolated crossing with the old command, then the rest.
      ves = before;
      f = f_before;
      const double dt1 = *w * o.dt_s;
      if (dt1 > 0.0) advance(dt1);
      prog.execute(f.t);
      ves.set_command(prog.rudder_command_rad(), ap.rpm);
      const double dt2 = o.dt_s - dt1;
      if (dt2 > 0.0) {
        tr.push_back(sample(f, ves));  // the state at the execute itself
        advance(dt2);
      }
    }
    tr.push_back(sample(f, ves));
  }
  ZigzagResult z = zigzag_metrics(tr, prog.execute_times_s(), prog.heading_change_rad(), prog.side());
  z.length_m = vessel.length_m;
  z.approach_speed_mps = ap.speed_m_s;
  z.rpm = ap.rpm;
  z.rudder_deg = rad_to_deg(prog.side() * delta);
  z.heading_deg = rad_to_deg(prog.heading_change_rad());
  z.grounded = grounded;
  if (o.record_trajectory) z.trajectory = std::move(tr);
  return z;
}

StraightResult run_straight(const VesselParams& vessel, const ManoeuvreOptions& o) {
  MmgVessel ves(vessel);
  const ConstantDepthWater water(o.depth_m);
  ves.model().set_depth(o.depth_m);
  StraightResult s;
  s.length_m = vessel.length_m;
  double rpm = o.rpm;
  if (!std::isfinite(rpm)) rpm = resolve_approach(ves.model(), o).rpm;
  if (rpm < vessel.actuators.rpm_min || rpm > vessel.actuators.rpm_max) {
    throw std::invalid_argument(fmt::format("rpm {:g} is outside the vessel's range [{:g}, {:g}]", rpm,
                                            vessel.actuators.rpm_min, vessel.actuators.rpm_max));
  }
  s.rpm = rpm;
  const double u0 =
      o.start_from_rest ? 0.0 : (std::isfinite(o.approach_speed_m_s) ? o.approach_speed_m_s : 0.0);
  s.initial_speed_mps = u0;
  ves.reset({0.0, 0.0}, o.initial_heading_rad, u0, u0 > 0.0 ? rpm : vessel.actuators.rpm_min);
  ves.set_command(0.0, rpm);
  RunFrame f;
  f.start(ves.state());
  const double u_ref = std::max(steady_straight_speed(ves.model(), rpm), 0.05 * vessel.service_speed_m_s);
  const double t_max = std::isfinite(o.max_time_s) ? o.max_time_s : 400.0 * vessel.length_m / u_ref;
  std::vector<std::pair<double, double>> speed_history;
  if (o.record_trajectory) s.trajectory.push_back(sample(f, ves));
  speed_history.emplace_back(0.0, u0);
  // Steady when the non-dimensional acceleration |u̇| L / U² stays below 1e-6 for 5 L/U.
  double quiet_since = -1.0;
  while (f.t < t_max) {
    const double u_prev = ves.state().u_m_s;
    const double pn = ves.state().north_m, pe = ves.state().east_m;
    ves.step(o.dt_s, water, nullptr);
    f.update(ves.state(), o.dt_s, pn, pe);
    if (o.record_trajectory) s.trajectory.push_back(sample(f, ves));
    const double u = ves.state().u_m_s;
    speed_history.emplace_back(f.t, u);
    const double acc = std::abs(u - u_prev) / o.dt_s * vessel.length_m / (u_ref * u_ref);
    if (acc < 1e-6 && ves.rpm() == rpm) {
      if (quiet_since < 0.0) quiet_since = f.t;
      if (f.t - quiet_since > 5.0 * vessel.length_m / u_ref) {
        s.completed = true;
        break;
      }
    } else {
      quiet_since = -1.0;
    }
  }
  s.steady_speed_mps = ves.state().u_m_s;
  s.distance_m = f.track;
  s.time_s = f.t;
  // Time to come within 5 % of the final speed change.
  const double target = u0 + 0.95 * (s.steady_speed_mps - u0);
  for (const auto& [t, u] : speed_history) {
    if ((s.steady_speed_mps >= u0 && u >= target) || (s.steady_speed_mps < u0 && u <= target)) {
      s.time_to_95_percent_s = t;
      break;
    }
  }
  return s;
}

marine::ImoVessel imo_vessel(const VesselParams& v) {
  return {v.length_m, v.scale, v.actuators.rudder_max_rad};
}

}  // namespace bargepilot::plant
