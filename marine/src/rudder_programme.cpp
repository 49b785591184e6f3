#include "bargepilot/marine/rudder_programme.hpp"

#include <fmt/format.h>

#include <cmath>
#include <stdexcept>

#include "bargepilot/core/angles.hpp"

namespace bargepilot::marine {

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

}  // namespace bargepilot::marine
