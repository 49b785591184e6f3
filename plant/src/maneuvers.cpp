#include "bargepilot/plant/maneuvers.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "bargepilot/core/angles.hpp"

namespace bargepilot::plant {

namespace {

double nan() { return std::numeric_limits<double>::quiet_NaN(); }

// Vertex value of the parabola through (t0,y0), (t1,y1), (t2,y2); y1 if degenerate.
double parabola_peak(double t0, double y0, double t1, double y1, double t2, double y2) {
  const double d0 = (y1 - y0) / (t1 - t0);
  const double d1 = (y2 - y1) / (t2 - t1);
  const double a = (d1 - d0) / (t2 - t0);
  if (a == 0.0 || !std::isfinite(a)) return y1;
  const double b = d0 - a * (t0 + t1);
  const double tv = -b / (2.0 * a);
  if (tv < t0 || tv > t2) return y1;
  const double c = y1 - a * t1 * t1 - b * t1;
  return a * tv * tv + b * tv + c;
}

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

Approach resolve_approach(const MmgModel& model, const ManeuverOptions& o) {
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

ZigzagProgramme::ZigzagProgramme(double rudder_rad, double heading_change_rad)
    : delta_(std::abs(rudder_rad)),
      psi_z_(std::abs(heading_change_rad)),
      side_(rudder_rad < 0.0 ? -1.0 : 1.0),
      cmd_sign_(side_) {
  if (!(delta_ > 0.0) || !(psi_z_ > 0.0) || !std::isfinite(delta_) || !std::isfinite(psi_z_)) {
    throw std::invalid_argument(
        fmt::format("zig-zag needs a non-zero rudder and heading angle (got {:g} and {:g} deg)",
                    rad_to_deg(rudder_rad), rad_to_deg(heading_change_rad)));
  }
}

std::optional<double> ZigzagProgramme::crossing(double dpsi_prev, double dpsi) const {
  const double target = switch_heading_change_rad();
  const bool up = cmd_sign_ > 0.0;  // rudder to starboard: waiting for Δψ >= +ψ_z
  const bool crossed = up ? (dpsi_prev < target && dpsi >= target) : (dpsi_prev > target && dpsi <= target);
  if (!crossed) return std::nullopt;
  return (target - dpsi_prev) / (dpsi - dpsi_prev);
}

void ZigzagProgramme::execute(double t_s) {
  executes_.push_back(t_s);
  cmd_sign_ = -cmd_sign_;
}

TurningResult turning_metrics(const std::vector<TrajectorySample>& tr, double approach_speed_m_s) {
  TurningResult r;
  if (tr.empty()) return r;
  const TrajectorySample& s0 = tr.front();
  const double c0 = std::cos(s0.heading_rad), sn0 = std::sin(s0.heading_rad);
  auto along = [&](const TrajectorySample& s) {
    return (s.north_m - s0.north_m) * c0 + (s.east_m - s0.east_m) * sn0;
  };
  auto across = [&](const TrajectorySample& s) {
    return -(s.north_m - s0.north_m) * sn0 + (s.east_m - s0.east_m) * c0;
  };
  bool have90 = false, have180 = false;
  for (std::size_t i = 1; i < tr.size(); ++i) {
    const TrajectorySample &p = tr[i - 1], &s = tr[i];
    const double a_prev = std::abs(p.heading_change_rad), a = std::abs(s.heading_change_rad);
    auto at = [&](double theta, double pv, double v) {
      return pv + (theta - a_prev) / (a - a_prev) * (v - pv);
    };
    if (!have90 && a >= 0.5 * kPi) {
      r.time_to_90_s = at(0.5 * kPi, p.t_s, s.t_s);
      r.advance_m = at(0.5 * kPi, along(p), along(s));
      r.transfer_m = std::abs(at(0.5 * kPi, across(p), across(s)));
      have90 = true;
    }
    if (!have180 && a >= kPi) {
      r.time_to_180_s = at(kPi, p.t_s, s.t_s);
      r.tactical_diameter_m = std::abs(at(kPi, across(p), across(s)));
      have180 = true;
    }
  }
  r.completed = have180;
  if (have180) {
    const TrajectorySample& s = tr.back();
    const double speed = std::hypot(s.u_m_s, s.v_m_s);
    r.steady_speed_mps = speed;
    r.steady_turning_radius_m = std::abs(s.r_rad_s) > 1e-9 ? speed / std::abs(s.r_rad_s) : nan();
    r.steady_drift_deg = rad_to_deg(std::atan2(-s.v_m_s, s.u_m_s));
    r.speed_loss_ratio = speed / approach_speed_m_s;
  }
  return r;
}

ZigzagResult zigzag_metrics(const std::vector<TrajectorySample>& tr, const std::vector<double>& exe,
                            double psi_z, double side) {
  ZigzagResult z;
  z.execute_times_s = exe;
  psi_z = std::abs(psi_z);
  if (exe.size() >= 2) {
    z.initial_turning_time_s = exe[1] - exe[0];
    // Track length up to the 2nd execute, the last segment cut at the execute time.
    double track = 0.0;
    for (std::size_t i = 1; i < tr.size() && tr[i - 1].t_s < exe[1]; ++i) {
      const double seg = std::hypot(tr[i].north_m - tr[i - 1].north_m, tr[i].east_m - tr[i - 1].east_m);
      const double dt = tr[i].t_s - tr[i - 1].t_s;
      const double w = tr[i].t_s <= exe[1] || !(dt > 0.0) ? 1.0 : (exe[1] - tr[i - 1].t_s) / dt;
      track += w * seg;
    }
    z.initial_turning_distance_m = track;
  }
  // OS1: the first maximum of y = side·Δψ whose three-sample window starts after the 2nd execute;
  // OS2: the first minimum after the 3rd execute.
  int peaks_found = 0;
  for (std::size_t i = 1; i + 1 < tr.size() && peaks_found < 2; ++i) {
    const double t0 = tr[i - 1].t_s, t1 = tr[i].t_s, t2 = tr[i + 1].t_s;
    const double y0 = side * tr[i - 1].heading_change_rad, y1 = side * tr[i].heading_change_rad,
                 y2 = side * tr[i + 1].heading_change_rad;
    if (peaks_found == 0 && exe.size() >= 2 && y1 >= y0 && y1 > y2 && t0 >= exe[1] - 1e-12) {
      z.overshoot1_deg = rad_to_deg(parabola_peak(t0, y0, t1, y1, t2, y2) - psi_z);
      peaks_found = 1;
    } else if (peaks_found == 1 && exe.size() >= 3 && y1 <= y0 && y1 < y2 && t0 >= exe[2] - 1e-12) {
      z.overshoot2_deg = rad_to_deg(-parabola_peak(t0, y0, t1, y1, t2, y2) - psi_z);
      peaks_found = 2;
    }
  }
  if (exe.size() >= 4) z.period_s = exe[3] - exe[1];
  z.completed = peaks_found == 2 && exe.size() >= 4;
  return z;
}

TurningResult run_turning(const VesselParams& vessel, const ManeuverOptions& o) {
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

ZigzagResult run_zigzag(const VesselParams& vessel, const ManeuverOptions& o) {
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

StraightResult run_straight(const VesselParams& vessel, const ManeuverOptions& o) {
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

double imo_length_over_speed_s(const VesselParams& v, double speed) {
  return std::sqrt(v.scale) * v.length_m / speed;
}

std::vector<ImoCheck> imo_turning_checks(const VesselParams& v, const TurningResult& r) {
  std::vector<ImoCheck> out;
  const double max_deg = rad_to_deg(v.actuators.rudder_max_rad);
  if (std::abs(r.rudder_deg) < std::min(35.0, max_deg) - 1e-9) return out;
  const double L = v.length_m;
  out.push_back({"advance <= 4.5 L", r.advance_m / L, 4.5, "L", r.completed && r.advance_m / L <= 4.5});
  out.push_back({"tactical diameter <= 5 L", r.tactical_diameter_m / L, 5.0, "L",
                 r.completed && r.tactical_diameter_m / L <= 5.0});
  return out;
}

std::vector<ImoCheck> imo_zigzag_checks(const VesselParams& v, const ZigzagResult& z) {
  std::vector<ImoCheck> out;
  const double rd = std::abs(z.rudder_deg), hd = z.heading_deg;
  const double lv = imo_length_over_speed_s(v, z.approach_speed_mps);
  auto ok = [](double value, double limit) { return std::isfinite(value) && value <= limit; };
  if (std::abs(rd - 10.0) < 1e-9 && std::abs(hd - 10.0) < 1e-9) {
    const double os1 = lv < 10.0 ? 10.0 : (lv < 30.0 ? 5.0 + 0.5 * lv : 20.0);
    const double os2 = lv < 10.0 ? 25.0 : (lv < 30.0 ? 17.5 + 0.75 * lv : 40.0);
    out.push_back({fmt::format("10/10 first overshoot (L/V = {:.1f} s)", lv), z.overshoot1_deg, os1, "deg",
                   ok(z.overshoot1_deg, os1)});
    out.push_back({fmt::format("10/10 second overshoot (L/V = {:.1f} s)", lv), z.overshoot2_deg, os2, "deg",
                   ok(z.overshoot2_deg, os2)});
    const double dist_l = z.initial_turning_distance_m / v.length_m;
    out.push_back(
        {"initial turning: distance to 10 deg heading change <= 2.5 L", dist_l, 2.5, "L", ok(dist_l, 2.5)});
  } else if (std::abs(rd - 20.0) < 1e-9 && std::abs(hd - 20.0) < 1e-9) {
    out.push_back({"20/20 first overshoot", z.overshoot1_deg, 25.0, "deg", ok(z.overshoot1_deg, 25.0)});
  }
  return out;
}

}  // namespace bargepilot::plant
