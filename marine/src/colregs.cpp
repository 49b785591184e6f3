#include "bargepilot/marine/colregs.hpp"

#include <algorithm>
#include <cmath>

#include "bargepilot/core/angles.hpp"

namespace bargepilot::marine {

double relative_bearing(const Vec2& p0, double chi0_rad, const Vec2& pi) {
  const Vec2 d = pi - p0;
  return angle_diff(std::atan2(d.y(), d.x()), chi0_rad);
}

bool is_close(double distance_m, const ColregsParams& c) { return distance_m <= c.d_close_m; }

bool is_overtaken(const Vec2& v0, const Vec2& vi, const ColregsParams& c) {
  const double n0 = v0.norm();
  const double ni = vi.norm();
  return v0.dot(vi) > std::cos(c.phi_ot_rad) * n0 * ni && n0 < ni;
}

bool is_starboard(const Vec2& p0, double chi0_rad, const Vec2& pi) {
  return relative_bearing(p0, chi0_rad, pi) > 0.0;
}

bool is_head_on(const Vec2& p0, const Vec2& v0, const Vec2& pi, const Vec2& vi, const ColregsParams& c) {
  const double n0 = v0.norm();
  const double ni = vi.norm();
  if (ni <= c.min_target_speed_m_s) return false;
  const Vec2 d = pi - p0;
  const double dist = d.norm();
  if (dist <= 0.0) return false;
  const Vec2 los = d / dist;  // unit line of sight (pitfall 2: v0.L, not v0.vi)
  return v0.dot(vi) < -std::cos(c.phi_ho_rad) * n0 * ni && v0.dot(los) > std::cos(c.phi_ah_rad) * n0;
}

bool is_crossed(const Vec2& v0, const Vec2& vi, const ColregsParams& c) {
  return v0.dot(vi) < std::cos(c.phi_cr_rad) * v0.norm() * vi.norm();
}

bool is_passed(const Vec2& p0, double chi0_rad, const Vec2& pi, const ColregsParams& c) {
  return std::abs(relative_bearing(p0, chi0_rad, pi)) > c.passed_rad;
}

bool colregs_violation(const Vec2& p0, const Vec2& v0, double chi0_rad, const Vec2& pi, const Vec2& vi,
                       const ColregsParams& c) {
  if (!is_close((pi - p0).norm(), c)) return false;
  if (!is_starboard(p0, chi0_rad, pi)) return false;
  if (is_passed(p0, chi0_rad, pi, c)) return false;
  return is_head_on(p0, v0, pi, vi, c) || (is_crossed(v0, vi, c) && !is_overtaken(v0, vi, c));
}

const char* to_string(Encounter e) {
  switch (e) {
    case Encounter::kNone:
      return "none";
    case Encounter::kOvertaking:
      return "overtaking";
    case Encounter::kOvertaken:
      return "overtaken";
    case Encounter::kHeadOn:
      return "head_on";
    case Encounter::kCrossingGiveWay:
      return "crossing_give_way";
    case Encounter::kCrossingStandOn:
      return "crossing_stand_on";
  }
  return "none";
}

Cpa closest_approach(const Vec2& p0, const Vec2& v0, const Vec2& pi, const Vec2& vi) {
  const Vec2 dp = pi - p0;
  const Vec2 dv = vi - v0;
  const double dv2 = dv.squaredNorm();
  Cpa out;
  out.t_s = dv2 > 1e-12 ? std::max(0.0, -dp.dot(dv) / dv2) : 0.0;
  out.d_m = (dp + out.t_s * dv).norm();
  return out;
}

Encounter classify_encounter(const Vec2& p0, const Vec2& v0, const Vec2& pi, const Vec2& vi, double range_m,
                             const ColregsParams& c) {
  if ((pi - p0).norm() > range_m) return Encounter::kNone;
  const double n0 = v0.norm();
  const double ni = vi.norm();
  if (ni <= c.min_target_speed_m_s || n0 <= c.min_target_speed_m_s) return Encounter::kNone;
  const Cpa cpa = closest_approach(p0, v0, pi, vi);
  if (cpa.t_s <= 0.0 || cpa.d_m > c.d_close_m) return Encounter::kNone;  // diverging or no risk
  const double chi0 = std::atan2(v0.y(), v0.x());
  const double chii = std::atan2(vi.y(), vi.x());
  const double beta = relative_bearing(p0, chi0, pi);    // target seen from own ship
  const double beta_t = relative_bearing(pi, chii, p0);  // own ship seen from the target
  if (std::abs(beta) > c.passed_rad && ni > n0) return Encounter::kOvertaken;
  if (std::abs(beta_t) > c.passed_rad && n0 > ni) return Encounter::kOvertaking;
  if (is_head_on(p0, v0, pi, vi, c)) return Encounter::kHeadOn;
  return beta > 0.0 ? Encounter::kCrossingGiveWay : Encounter::kCrossingStandOn;
}

}  // namespace bargepilot::marine
