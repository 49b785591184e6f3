#include "bargepilot/marine/manoeuvre_figures.hpp"

#include <cmath>

#include "bargepilot/core/angles.hpp"

namespace bargepilot::marine {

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

}  // namespace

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

}  // namespace bargepilot::marine
