// The own state a navigation sensor would report for an MMG vessel of the plant library: what the
// closed-loop autopilot tests feed the autopilot. Over-ground velocities include the current; with
// no current they are the vessel's own u, v.
#pragma once

#include <cmath>

#include "bargepilot/autopilot/types.hpp"
#include "bargepilot/core/angles.hpp"
#include "bargepilot/plant/current_field.hpp"
#include "bargepilot/plant/mmg_vessel.hpp"

namespace bargepilot::autopilot::testing {

inline OwnState measure_own_state(const plant::MmgVessel& v, Micros t,
                                  const plant::CurrentField* current = nullptr) {
  const plant::MmgState& s = v.state();
  const plant::CurrentVelocity c =
      current != nullptr ? current->at({s.north_m, s.east_m}) : plant::CurrentVelocity{};
  const double cp = std::cos(s.psi_rad), sp = std::sin(s.psi_rad);
  const double vn = s.u_m_s * cp - s.v_m_s * sp + c.north_m_s;
  const double ve = s.u_m_s * sp + s.v_m_s * cp + c.east_m_s;
  OwnState o;
  o.utime = t;
  o.north_m = s.north_m;
  o.east_m = s.east_m;
  o.heading_rad = wrap_pi(s.psi_rad);
  o.course_rad = std::atan2(ve, vn);
  o.sog_m_s = std::hypot(vn, ve);
  o.stw_m_s = std::hypot(s.u_m_s, s.v_m_s);
  o.u_m_s = current != nullptr ? vn * cp + ve * sp : s.u_m_s;
  o.v_m_s = current != nullptr ? -vn * sp + ve * cp : s.v_m_s;
  o.r_rad_s = s.r_rad_s;
  o.rudder_rad = v.rudder_rad();
  o.propeller_rpm = v.rpm();
  return o;
}

}  // namespace bargepilot::autopilot::testing
