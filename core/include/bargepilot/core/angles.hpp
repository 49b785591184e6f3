// Angle helpers: the one implementation of wrapping and differencing used everywhere.
//
// Inside bargepilot every angle is in radians. Degrees appear only at the edges (files, CLI,
// plots), converted with deg_to_rad / rad_to_deg at the point of reading or printing.
#pragma once

#include <cmath>
#include <numbers>

namespace bargepilot {

inline constexpr double kPi = std::numbers::pi;
inline constexpr double kTwoPi = 2.0 * std::numbers::pi;

constexpr double deg_to_rad(double deg) { return deg * (kPi / 180.0); }
constexpr double rad_to_deg(double rad) { return rad * (180.0 / kPi); }

/// Wraps an angle to (-pi, pi]. +pi stays +pi, -pi maps to +pi, so the seam has one value.
/// Non-finite input is returned unchanged (callers validate; wrapping must never hide a NaN).
inline double wrap_pi(double a) {
  if (!std::isfinite(a)) return a;
  if (a > -kPi && a <= kPi) return a;
  double w = std::fmod(a + kPi, kTwoPi);  // (-2pi, 2pi)
  if (w <= 0.0) w += kTwoPi;              // (0, 2pi]
  return w - kPi;                         // (-pi, pi]
}

/// Wraps an angle to [0, 2pi), e.g. for a compass heading shown to a person.
inline double wrap_2pi(double a) {
  if (!std::isfinite(a)) return a;
  double w = std::fmod(a, kTwoPi);
  if (w < 0.0) w += kTwoPi;
  return w >= kTwoPi ? 0.0 : w;
}

/// Signed shortest rotation from `from` to `to`, in (-pi, pi]. Positive means `to` lies clockwise
/// (to starboard) of `from` in the NED convention of frames.hpp.
inline double angle_diff(double to, double from) { return wrap_pi(to - from); }

}  // namespace bargepilot
