// COLREGS situation predicates (rules 13-17) used by SB-MPC, one function each so that every rule
// is unit-tested on its own.
//
// Frame: N (NED), vectors as (north, east); courses and bearings clockwise from north, radians.
// A relative bearing beta = wrap(bearing_to_target - own_course) is > 0 when the target is on the
// own ship's STARBOARD side (../shared/reference/sbmpc.md §5 pitfall 3: fixed here once, and tested).
// Thresholds phi_* are radians in every comparison (pitfalls 1 and 4: converted once at config load).
//
// SB-MPC cost predicates (Johansen, Perez, Cristofaro 2016, §IV; ../shared/reference/sbmpc.md §3):
//   CLOSE      d <= d_close
//   OVERTAKEN  v0.vi > cos(phi_OT)|v0||vi|  and |v0| < |vi|            (own ship is being overtaken)
//   STARBOARD  wrap(bearing(L) - chi_0) > 0
//   HEAD_ON    |vi| > 0.05 and v0.vi < -cos(phi_HO)|v0||vi| and v0.L > cos(phi_AH)|v0|  (L unit LOS)
//   CROSSED    v0.vi < cos(phi_CR)|v0||vi|
//   mu = CLOSE and STARBOARD and (HEAD_ON or (CROSSED and not OVERTAKEN)) and not PASSED
// where PASSED (psbmpc's guard) means the target is abaft own beam by more than the 112.5 deg
// overtaking-sector limit (rule 13(b)): |beta| > 112.5 deg, i.e. nothing more to give way to.
//
// Encounter classification (rules 13-17, from the own ship's point of view, used for stand-on logic
// and status): evaluated on the current geometry, only for a target within range that closes in
// to a CPA inside d_close (rule 7 risk of collision); anything else, and a stationary target, is kNone
// (collision risk still applies to it in SB-MPC, but no steering rule does).
//   rule 13 overtaking : own ship comes up on the target from more than 22.5 deg abaft ITS beam
//                        (own ship inside the target's stern sector |beta_t| > 112.5 deg) and is
//                        faster -> own ship keeps out of the way.
//   rule 13 overtaken  : the target comes up from more than 22.5 deg abaft OUR beam
//                        (|beta| > 112.5 deg) and is faster -> own ship stands on (rule 17).
//   rule 14 head-on    : the HEAD_ON predicate (reciprocal courses within phi_HO, target inside the
//                        phi_AH ahead sector) -> both alter to starboard.
//   rule 15 crossing   : otherwise, a converging target: on own STARBOARD side -> give way
//                        (rule 16, avoid crossing ahead); on own PORT side -> stand on (rule 17).
#pragma once

#include <Eigen/Core>
#include <cmath>

namespace bargepilot::marine {

using Vec2 = Eigen::Vector2d;  ///< (north, east) in the N frame

/// Thresholds of the predicates, radians and metres (../shared/reference/sbmpc.md §4 defaults).
struct ColregsParams {
  double d_close_m = 150.0;
  double phi_ah_rad = 1.1955505376161157;   ///< 68.5 deg "ahead" sector
  double phi_ot_rad = 1.1955505376161157;   ///< 68.5 deg overtaking
  double phi_ho_rad = 0.39269908169872414;  ///< 22.5 deg head-on
  double phi_cr_rad = 1.1955505376161157;   ///< 68.5 deg crossed
  double passed_rad = 1.9634954084936207;   ///< 112.5 deg: rule 13 stern-sector limit
  double min_target_speed_m_s = 0.05;       ///< HEAD_ON needs a moving target
};

/// Relative bearing of the target seen from the own ship, (-pi, pi], > 0 = starboard.
double relative_bearing(const Vec2& p0, double chi0_rad, const Vec2& pi);

bool is_close(double distance_m, const ColregsParams& c);
bool is_overtaken(const Vec2& v0, const Vec2& vi, const ColregsParams& c);
bool is_starboard(const Vec2& p0, double chi0_rad, const Vec2& pi);
bool is_head_on(const Vec2& p0, const Vec2& v0, const Vec2& pi, const Vec2& vi, const ColregsParams& c);
bool is_crossed(const Vec2& v0, const Vec2& vi, const ColregsParams& c);
/// Target already passed: abaft the own ship's beam beyond the rule-13 sector limit.
bool is_passed(const Vec2& p0, double chi0_rad, const Vec2& pi, const ColregsParams& c);

/// The SB-MPC COLREGS violation indicator mu (file header). chi0 is the predicted own course.
bool colregs_violation(const Vec2& p0, const Vec2& v0, double chi0_rad, const Vec2& pi, const Vec2& vi,
                       const ColregsParams& c);

enum class Encounter {
  kNone,             ///< no COLREGS situation (far, stationary, diverging)
  kOvertaking,       ///< rule 13: own ship overtakes the target -> give way
  kOvertaken,        ///< rule 13/17: target overtakes own ship -> stand on
  kHeadOn,           ///< rule 14: alter to starboard
  kCrossingGiveWay,  ///< rule 15/16: target on starboard -> give way, do not cross ahead
  kCrossingStandOn,  ///< rule 15/17: target on port -> stand on until action is needed
};

const char* to_string(Encounter e);

/// Encounter type from the current geometry. Only targets within `range_m` whose distance is
/// decreasing (or will reach a CPA within the range) form a situation; others are kNone.
Encounter classify_encounter(const Vec2& p0, const Vec2& v0, const Vec2& pi, const Vec2& vi, double range_m,
                             const ColregsParams& c);

/// Closest point of approach of two constant-velocity tracks from now: time [s] (>= 0) and distance [m].
struct Cpa {
  double t_s = 0.0;
  double d_m = 0.0;
};
Cpa closest_approach(const Vec2& p0, const Vec2& v0, const Vec2& pi, const Vec2& vi);

/// Velocity vector (north, east) of course chi and speed U.
inline Vec2 velocity(double chi_rad, double speed_m_s) {
  return {speed_m_s * std::cos(chi_rad), speed_m_s * std::sin(chi_rad)};
}

}  // namespace bargepilot::marine
