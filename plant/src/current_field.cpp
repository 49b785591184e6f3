#include "bargepilot/plant/current_field.hpp"

#include <cmath>
#include <stdexcept>

namespace bargepilot::plant {

CurrentField CurrentField::uniform(double speed_m_s, double toward_rad) {
  if (!std::isfinite(speed_m_s) || !std::isfinite(toward_rad)) {
    throw std::invalid_argument("uniform current: speed and direction must be finite");
  }
  CurrentField f;
  f.uniform_ = {speed_m_s * std::cos(toward_rad), speed_m_s * std::sin(toward_rad)};
  return f;
}

CurrentField CurrentField::piecewise_linear(NedPoint origin, double axis_rad,
                                            std::vector<Breakpoint> points) {
  if (points.empty()) throw std::invalid_argument("piecewise-linear current: no breakpoints");
  for (std::size_t i = 0; i < points.size(); ++i) {
    const auto& b = points[i];
    if (!std::isfinite(b.s_m) || !std::isfinite(b.velocity.north_m_s) ||
        !std::isfinite(b.velocity.east_m_s)) {
      throw std::invalid_argument("piecewise-linear current: breakpoint " + std::to_string(i) +
                                  " is not finite");
    }
    if (i > 0 && !(b.s_m > points[i - 1].s_m)) {
      throw std::invalid_argument("piecewise-linear current: s_m of breakpoint " + std::to_string(i) +
                                  " is not greater than the previous one");
    }
  }
  CurrentField f;
  f.origin_ = origin;
  f.axis_c_ = std::cos(axis_rad);
  f.axis_s_ = std::sin(axis_rad);
  f.points_ = std::move(points);
  return f;
}

CurrentVelocity CurrentField::at(NedPoint p) const {
  if (points_.empty()) return uniform_;
  const double s = (p.north_m - origin_.north_m) * axis_c_ + (p.east_m - origin_.east_m) * axis_s_;
  if (s <= points_.front().s_m) return points_.front().velocity;
  if (s >= points_.back().s_m) return points_.back().velocity;
  std::size_t i = 1;
  while (points_[i].s_m < s) ++i;
  const Breakpoint& a = points_[i - 1];
  const Breakpoint& b = points_[i];
  const double f = (s - a.s_m) / (b.s_m - a.s_m);
  return {a.velocity.north_m_s + f * (b.velocity.north_m_s - a.velocity.north_m_s),
          a.velocity.east_m_s + f * (b.velocity.east_m_s - a.velocity.east_m_s)};
}

}  // namespace bargepilot::plant
