// Track-keeping guidance: active-waypoint selection and line-of-sight steering along straight legs.
//
// Geometry (N frame, NED, angles clockwise from north). For the active leg from w_{k-1} to w_k with
// path angle alpha_k = atan2(e_k - e_{k-1}, n_k - n_{k-1}):
//   along-track  s = (n - n_{k-1}) cos(alpha) + (e - e_{k-1}) sin(alpha)
//   cross-track  y = -(n - n_{k-1}) sin(alpha) + (e - e_{k-1}) cos(alpha)    (> 0: to starboard)
// This is the straight-line path-following geometry of Fossen, Handbook of Marine Craft
// Hydrodynamics and Motion Control, 2nd ed. (2021), ch. 12 (LOS path following), in NED; y > 0
// means the vessel lies to starboard of the track when looking along it.
//
// Steering laws (course reference chi_d; K_p = 1/Delta):
//   LOS  : chi_d = alpha - atan(y / Delta)                                   proportional LOS
//   ILOS : chi_d = alpha - atan((y + sigma y_int) / Delta),
//          y_int' = Delta y / (Delta^2 + (y + sigma y_int)^2)
//          (Borhaug, Pavlov, Pettersen 2008); cancels a steady drift the heading loop cannot see.
//   ALOS : psi_d = alpha - beta_hat - atan(y / Delta),
//          beta_hat' = gamma Delta y / sqrt(Delta^2 + y^2)
//          (Fossen, Pettersen, Galeazzi 2015); beta_hat estimates the crab angle, so ALOS outputs the
//          heading reference directly and the measured-crab compensation is not applied on top.
// Heading reference for LOS/ILOS: psi_d = chi_d - beta, with the measured crab angle
// beta = wrap(course_over_ground - heading) (only when crab compensation is on and the vessel moves
// fast enough for the course over ground to mean something).
//
// Switching (../shared/reference/autobarge_vessel.md §6, done right): with d = w_k - p and the unit leg
// direction s_hat, the leg is finished when |d| <= R_a (acceptance radius) or s_hat . d_hat < cos(pass
// angle); with a 90 deg pass angle the second test fires once the vessel crosses the line through w_k
// perpendicular to the leg, so a waypoint missed wide is still switched. Several waypoints may switch in one
// update. Arrival: within `arrival_radius_m` of the last waypoint, or past its perpendicular.
//
// Turn anticipation (wheel-over point; Fossen, Handbook of Marine Craft Hydrodynamics and Motion
// Control, 2nd ed. (2021), sec. 12.4 "circle of acceptance" / wheel-over discussion, and the
// wheel-over point of bridge practice, IMO Res. A.601(15)). A vessel that only starts to turn at
// the corner overshoots by about its turning radius. A circle of radius R_turn tangent to both legs of
// a corner with course change dchi touches the incoming leg at
//     d_wo = R_turn tan(|dchi| / 2) + U t_lag          (capped at wheel_over_max_m)
// before the corner; there the rudder must go over. U t_lag is the reach run before the vessel turns
// on the circle: about half the time the rudder needs to go hard over (delta_max / rudder rate) plus
// the Nomoto time constant T in which the yaw rate builds up. The active leg switches to the next one when
// the along-track distance left to the corner is <= d_wo. Planned routes often round a corner with a
// fillet of short legs tighter than the vessel can turn; such legs cannot be lined up on, so a leg
// shorter than the wheel-over distances at its two ends (d_wo(k) + d_wo(k+1)) is merged into one
// corner: its course change is the total one, its corner point the intersection of the outer legs,
// and the switch goes straight to the leg after the fillet. turn_radius_m = 0 disables anticipation.
// Speed before a turn: the speed reference is reduced to turn_speed_factor * U when the corner's
// course change exceeds turn_slow_angle, from turn_slow_distance_m before the wheel-over point until
// the switch, because the distance run while the rudder goes over (U * delta_max / rudder rate) and
// while the yaw rate builds up (~U T) adds to the overshoot.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "bargepilot/autopilot/types.hpp"
#include "bargepilot/core/frames.hpp"

namespace bargepilot::autopilot {

enum class LosMethod { kLos, kIlos, kAlos };

struct LosConfig {
  LosMethod method = LosMethod::kIlos;
  double lookahead_m = 200.0;                  ///< Delta [m]; K_p = 1/Delta
  double acceptance_radius_m = 20.0;           ///< R_a [m]
  double pass_angle_rad = 1.5707963267948966;  ///< [rad] 90 deg = perpendicular test
  double arrival_radius_m = 20.0;  ///< [m] mode becomes "arrived" inside this distance of the last waypoint
  double ilos_sigma = 1.0;         ///< [-] ILOS integral weight sigma (kappa in Lekkas & Fossen)
  double ilos_max_integral_m =
      300.0;  ///< [m] |y_int| clamp (anti-windup when the vessel cannot hold the line)
  double alos_gain =
      5e-5;  ///< [1/(m s)] gamma of the ALOS crab estimator (barge loop oscillates above ~1.5e-4)
  double alos_max_crab_rad = 0.5235987755982988;  ///< [rad] |beta_hat| clamp (30 deg)
  bool crab_compensation = true;                  ///< subtract the measured crab angle (LOS/ILOS)
  double crab_min_speed_m_s = 0.5;  ///< [m/s] below this the course over ground is noise: no compensation
  double turn_radius_m = 0.0;  ///< [m] R_turn of the wheel-over point (0 = off; configs/autopilot.yaml: 80)
  double turn_lag_s = 10.0;    ///< [s] t_lag: reach U t_lag added to d_wo (rudder + yaw-rate lag)
  double wheel_over_max_m = 250.0;                  ///< [m] cap on d_wo (sharp turns: tan -> infinity)
  double turn_slow_angle_rad = 0.7853981633974483;  ///< [rad] corners sharper than this slow down
  double turn_speed_factor = 1.0;                   ///< [-] U_ref factor before sharp corners (1 = off)
  double turn_slow_distance_m = 150.0;  ///< [m] slow-down starts this far before the wheel-over point
};

/// Wheel-over distance R tan(|dchi|/2), capped at max_m (file header); 0 for R = 0.
double wheel_over_distance(double turn_radius_m, double course_change_rad, double max_m);

struct GuidanceOutput {
  bool has_route = false;
  bool arrived = false;
  int active_waypoint = -1;      ///< index of the waypoint steered to (-1 without a route)
  double course_ref_rad = 0.0;   ///< chi_d (-pi, pi]
  double heading_ref_rad = 0.0;  ///< psi_d (-pi, pi], crab-compensated (or ALOS)
  double crab_rad = 0.0;         ///< crab angle used (measured, or ALOS estimate)
  double speed_ref_m_s = 0.0;    ///< planned speed of the active leg (0 after arrival)
  double cross_track_m = 0.0;    ///< y, > 0 to starboard of the track
  double along_track_m = 0.0;    ///< s along the active leg from its start
  double path_angle_rad = 0.0;   ///< alpha of the active leg
  double integral_state = 0.0;   ///< y_int [m] (ILOS) or beta_hat [rad] (ALOS)
  double next_turn_rad = 0.0;    ///< course change at the coming (merged) corner, + = starboard
  double to_wheel_over_m = 0.0;  ///< along-track distance to its wheel-over point (<0 past it); 0 if none
};

/// Cross-track and along-track position of p on the leg a->b (equations in the file header).
struct TrackError {
  double along_m = 0.0;
  double cross_m = 0.0;
  double path_angle_rad = 0.0;
};
TrackError track_error(NedPoint a, NedPoint b, NedPoint p);

class LosGuidance {
 public:
  /// Throws std::invalid_argument on a bad config (non-positive distances, pass angle outside (0, pi]).
  explicit LosGuidance(const LosConfig& cfg);

  /// Replaces the route and restarts track keeping cleanly (integral states cleared). A route with a
  /// single waypoint is steered from the position at the first update() after it.
  void set_route(const Route& route);
  void clear_route();
  bool has_route() const { return !route_.empty(); }
  /// The route as steered (duplicates dropped; a single-waypoint route gains its start point at the
  /// first update()).
  const std::vector<Waypoint>& route() const { return route_; }

  /// One guidance step at own position p with heading psi, course over ground chi and speed over
  /// ground U; dt_s integrates the ILOS/ALOS state (0 = no integration).
  GuidanceOutput update(const OwnState& s, double dt_s);

  const LosConfig& config() const { return cfg_; }

  /// The coming corner of the active leg (file header: fillets merged). Valid only with a route.
  struct Corner {
    std::size_t last = 0;       ///< index of the last waypoint of the corner (the switch goes to last + 1)
    double turn_rad = 0.0;      ///< total course change, + = starboard
    double distance_m = 0.0;    ///< along-track distance from the vessel to the corner point
    double wheel_over_m = 0.0;  ///< d_wo of the corner
  };
  /// At position p and speed over ground U [m/s] (for the reach U t_lag); nullopt when the active
  /// waypoint is the last one.
  std::optional<Corner> coming_corner(NedPoint p, double speed_m_s) const;

 private:
  // The stages of update(): switch finished legs (and detect arrival), the corner figures and
  // slow-down of the speed reference, and the steering law with its integral.
  void advance(NedPoint p, double sog_m_s);
  void corner_speed(const OwnState& st, NedPoint p, const TrackError& te, GuidanceOutput* out) const;
  void steer(const OwnState& st, const TrackError& te, double dt_s, GuidanceOutput* out);

  LosConfig cfg_;
  std::vector<Waypoint> route_;
  std::size_t active_ = 1;   ///< index into route_ of the waypoint steered to
  bool need_start_ = false;  ///< single-waypoint route: prepend the first seen position
  bool arrived_ = false;
  double integral_ = 0.0;  ///< y_int [m] or beta_hat [rad]
};

}  // namespace bargepilot::autopilot
