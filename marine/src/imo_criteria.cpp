#include "bargepilot/marine/imo_criteria.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "bargepilot/core/angles.hpp"

namespace bargepilot::marine {

double imo_length_over_speed_s(const ImoVessel& v, double speed) {
  return std::sqrt(v.scale) * v.length_m / speed;
}

std::vector<ImoCheck> imo_turning_checks(const ImoVessel& v, const TurningResult& r) {
  std::vector<ImoCheck> out;
  const double max_deg = rad_to_deg(v.max_rudder_rad);
  if (std::abs(r.rudder_deg) < std::min(35.0, max_deg) - 1e-9) return out;
  const double L = v.length_m;
  out.push_back({"advance <= 4.5 L", r.advance_m / L, 4.5, "L", r.completed && r.advance_m / L <= 4.5});
  out.push_back({"tactical diameter <= 5 L", r.tactical_diameter_m / L, 5.0, "L",
                 r.completed && r.tactical_diameter_m / L <= 5.0});
  return out;
}

std::vector<ImoCheck> imo_zigzag_checks(const ImoVessel& v, const ZigzagResult& z) {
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

}  // namespace bargepilot::marine
