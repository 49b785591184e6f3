// Turn anticipation of the LOS guidance (los_guidance.hpp header): wheel-over distance
// R tan(|dchi|/2) + U t_lag, the switch at the wheel-over point, merging of planner fillets, the speed
// reduction before sharp corners, and a closed loop on the MMG barge through a 90 deg corner of a 60 m
// channel (plant integration dt = 0.1 s, autopilot at 10 Hz as in closed_loop_plant_test.cpp).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "bargepilot/autopilot/autopilot.hpp"
#include "bargepilot/autopilot/los_guidance.hpp"
#include "bargepilot/core/angles.hpp"
#include "bargepilot/core/config.hpp"
#include "bargepilot/identification/plant_vessel_model.hpp"
#include "bargepilot/plant/current_field.hpp"
#include "bargepilot/plant/manoeuvres.hpp"
#include "bargepilot/plant/mmg_vessel.hpp"
#include "bargepilot/plant/vessel.hpp"
#include "plant_measurement.hpp"

namespace bargepilot::autopilot {

using identification::identify_vessel_file;

namespace {

OwnState at(double n, double e, double heading_rad, double sog_m_s = 0.0) {
  OwnState s;
  s.north_m = n;
  s.east_m = e;
  s.heading_rad = heading_rad;
  s.course_rad = heading_rad;
  s.sog_m_s = sog_m_s;
  s.stw_m_s = sog_m_s;
  s.u_m_s = sog_m_s;
  return s;
}

LosConfig geometry_config() {
  LosConfig c;
  c.method = LosMethod::kLos;
  c.turn_radius_m = 80.0;
  c.turn_lag_s = 0.0;  // pure geometry unless a test sets it
  c.wheel_over_max_m = 250.0;
  return c;
}

// East along N = 0 for 1 km, then 90 deg to port (north) for 1 km.
Route corner_route() {
  Route r;
  r.waypoints = {{0, 0, 2.0}, {0, 1000, 2.0}, {1000, 1000, 2.0}};
  return r;
}

TEST(WheelOver, DistanceIsRadiusTimesTanOfHalfTheCourseChangeWithCap) {
  // Tangent circle of radius R to two legs meeting at dchi: tangent point R tan(dchi/2) from the corner.
  EXPECT_NEAR(wheel_over_distance(80.0, deg_to_rad(90.0), 250.0), 80.0, 1e-9);
  EXPECT_NEAR(wheel_over_distance(80.0, deg_to_rad(-60.0), 250.0), 80.0 * std::tan(deg_to_rad(30.0)), 1e-9);
  EXPECT_NEAR(wheel_over_distance(80.0, deg_to_rad(150.0), 250.0), 250.0, 1e-9);  // 80 tan 75 = 299 > cap
  EXPECT_NEAR(wheel_over_distance(80.0, kPi, 250.0), 250.0, 1e-9);                // U-turn: the cap
  EXPECT_EQ(wheel_over_distance(0.0, deg_to_rad(90.0), 250.0), 0.0);              // anticipation off
  EXPECT_EQ(wheel_over_distance(80.0, 0.0, 250.0), 0.0);
}

TEST(WheelOver, SwitchesToTheNextLegAtTheWheelOverPoint) {
  LosGuidance g(geometry_config());
  g.set_route(corner_route());
  // 85 m before the corner: still on the first leg (wheel-over at 80 m), corner reported.
  GuidanceOutput o = g.update(at(0, 915, kPi / 2), 0.0);
  EXPECT_EQ(o.active_waypoint, 1);
  EXPECT_NEAR(o.next_turn_rad, -kPi / 2, 1e-9);  // port turn: negative (clockwise positive)
  EXPECT_NEAR(o.to_wheel_over_m, 5.0, 1e-9);
  // 79 m before it: switched; the vessel is now 79 m to port of the new (northbound) leg.
  o = g.update(at(0, 921, kPi / 2), 0.0);
  EXPECT_EQ(o.active_waypoint, 2);
  EXPECT_NEAR(o.cross_track_m, -79.0, 1e-9);
  EXPECT_NEAR(o.path_angle_rad, 0.0, 1e-12);
}

TEST(WheelOver, ReachAtSpeedMovesTheSwitchEarlier) {
  LosConfig c = geometry_config();
  c.turn_lag_s = 10.0;  // at 2 m/s: d_wo = 80 + 20 = 100 m
  LosGuidance g(c);
  g.set_route(corner_route());
  EXPECT_EQ(g.update(at(0, 898, kPi / 2, 2.0), 0.0).active_waypoint, 1);
  EXPECT_EQ(g.update(at(0, 901, kPi / 2, 2.0), 0.0).active_waypoint, 2);
}

TEST(WheelOver, WithoutTurnRadiusOnlyTheAcceptanceRadiusSwitches) {
  LosConfig c = geometry_config();
  c.turn_radius_m = 0.0;
  LosGuidance g(c);
  g.set_route(corner_route());
  EXPECT_EQ(g.update(at(0, 921, kPi / 2), 0.0).active_waypoint, 1);
  EXPECT_EQ(g.update(at(0, 979, kPi / 2), 0.0).active_waypoint, 1);  // 21 m > R_a = 20 m
  EXPECT_EQ(g.update(at(0, 981, kPi / 2), 0.0).active_waypoint, 2);
}

TEST(WheelOver, SmallCourseChangeSwitchesLate) {
  // 20 deg corner: d_wo = 80 tan 10 deg = 14.1 m < R_a, so the acceptance radius (20 m) rules.
  LosGuidance g(geometry_config());
  Route r;
  r.waypoints = {{0, 0, 2.0},
                 {0, 1000, 2.0},
                 {1000 * std::sin(deg_to_rad(20.0)), 1000 + 1000 * std::cos(deg_to_rad(20.0)), 2.0}};
  g.set_route(r);
  EXPECT_EQ(g.update(at(0, 975, kPi / 2), 0.0).active_waypoint, 1);
  EXPECT_EQ(g.update(at(0, 981, kPi / 2), 0.0).active_waypoint, 2);
}

// The demo chart's planner rounds the junction corner (N 350, E 200) with a fillet of three short
// legs (course 67.5, 45, 22.5 deg; these are the waypoints of configs/scenarios/pid_track.yaml's route).
Route fillet_route() {
  Route r;
  r.waypoints = {{350.0, -85.8, 2.1},   {350.0, 162.5, 2.1},  {358.84, 183.84, 2.1},
                 {366.17, 191.16, 2.1}, {387.51, 200.0, 2.1}, {862.5, 200.0, 2.1}};
  return r;
}

TEST(WheelOver, FilletTighterThanTheTurningCircleIsOneCorner) {
  LosGuidance g(geometry_config());
  g.set_route(fillet_route());
  const auto c = g.coming_corner({350.0, 0.0}, 0.0);
  ASSERT_TRUE(c.has_value());
  EXPECT_EQ(c->last, 4u);  // waypoints 1..4 merged; the switch goes to the northbound leg 4 -> 5
  EXPECT_NEAR(c->turn_rad, -kPi / 2, 1e-4);
  // Corner point = intersection of N = 350 and E = 200: 200 m ahead of E = 0 (coordinates to 0.01 m).
  EXPECT_NEAR(c->distance_m, 200.0, 0.05);
  EXPECT_NEAR(c->wheel_over_m, 80.0, 1e-3);
  EXPECT_EQ(g.update(at(350.0, 119.0, kPi / 2), 0.0).active_waypoint, 1);
  const GuidanceOutput o = g.update(at(350.0, 121.0, kPi / 2), 0.0);
  EXPECT_EQ(o.active_waypoint, 5);
  EXPECT_NEAR(o.cross_track_m, -79.0, 0.05);
}

TEST(WheelOver, LongLegsBetweenCornersAreNotMerged) {
  LosGuidance g(geometry_config());
  Route r;
  r.waypoints = {{0, 0, 2.0}, {0, 1000, 2.0}, {500, 1000, 2.0}, {500, 2000, 2.0}};
  g.set_route(r);
  const auto c = g.coming_corner({0.0, 500.0}, 0.0);
  ASSERT_TRUE(c.has_value());
  EXPECT_EQ(c->last, 1u);
  EXPECT_NEAR(c->distance_m, 500.0, 1e-9);
  // Last leg: no corner ahead.
  EXPECT_EQ(g.update(at(0, 990, kPi / 2), 0.0).active_waypoint, 2);  // R_a
  EXPECT_EQ(g.update(at(490, 1000, 0.0), 0.0).active_waypoint, 3);   // R_a
  EXPECT_EQ(g.update(at(500, 1950, kPi / 2), 0.0).active_waypoint, 3);
  EXPECT_FALSE(g.coming_corner({500.0, 1950.0}, 0.0).has_value());
}

TEST(WheelOver, SpeedReferenceIsReducedBeforeAndInSharpTurnsOnly) {
  LosConfig c = geometry_config();
  c.turn_speed_factor = 0.5;
  c.turn_slow_distance_m = 150.0;
  LosGuidance g(c);
  g.set_route(corner_route());
  EXPECT_DOUBLE_EQ(g.update(at(0, 600, kPi / 2, 2.0), 0.0).speed_ref_m_s, 2.0);  // 320 m to wheel-over
  EXPECT_DOUBLE_EQ(g.update(at(0, 800, kPi / 2, 2.0), 0.0).speed_ref_m_s, 1.0);  // 120 m to it
  // Switched and still heading east on a northbound leg: still turning, still slow.
  EXPECT_DOUBLE_EQ(g.update(at(0, 930, kPi / 2, 2.0), 0.0).speed_ref_m_s, 1.0);
  // Lined up on the new leg: full speed again.
  EXPECT_DOUBLE_EQ(g.update(at(200, 1000, 0.0, 2.0), 0.0).speed_ref_m_s, 2.0);

  // A 20 deg corner is not sharp (turn_slow_angle 45 deg): no reduction.
  LosGuidance g2(c);
  Route r;
  r.waypoints = {{0, 0, 2.0},
                 {0, 1000, 2.0},
                 {1000 * std::sin(deg_to_rad(20.0)), 1000 + 1000 * std::cos(deg_to_rad(20.0)), 2.0}};
  g2.set_route(r);
  EXPECT_DOUBLE_EQ(g2.update(at(0, 900, kPi / 2, 2.0), 0.0).speed_ref_m_s, 2.0);
}

TEST(WheelOver, BadTurnConfigIsRejected) {
  LosConfig c = geometry_config();
  c.turn_radius_m = -1.0;
  EXPECT_THROW(LosGuidance{c}, std::invalid_argument);
  c = geometry_config();
  c.turn_speed_factor = 0.0;
  EXPECT_THROW(LosGuidance{c}, std::invalid_argument);
  c = geometry_config();
  c.turn_lag_s = std::nan("");
  EXPECT_THROW(LosGuidance{c}, std::invalid_argument);
}

// ---- closed loop on the MMG barge ----------------------------------------------------------------

const std::string kVesselFile = std::string(BARGEPILOT_SOURCE_DIR) + "/configs/vessels/autobarge.yaml";

AutopilotConfig shipped_config() {
  const ConfigDocument doc =
      ConfigDocument::load_file(std::string(BARGEPILOT_SOURCE_DIR) + "/configs/autopilot.yaml");
  AutopilotConfig c = load_autopilot_config(doc.root("autopilot"));
  doc.finish();
  return c;
}

const VesselModelInfo& barge_info() {
  static const VesselModelInfo info = identify_vessel_file(kVesselFile);
  return info;
}

TEST(PlantTurn, ShippedWheelOverDistanceMatchesTheBargeAdvanceAtNinetyDegrees) {
  // The wheel-over point of a 90 deg corner must be the advance of the vessel's turning circle (the
  // distance run along the old course from rudder execute to 90 deg of heading change), IMO
  // MSC.137(76) definitions. Plant turning test, 35 deg to port at constant rpm, 4 m deep water as on
  // the demo chart: advance 95-98 m for 2.1-3.0 m/s. The shipped R_turn + U t_lag (80 m + 10 s U)
  // is 101-110 m: it may anticipate by up to 15 % (the turn then cuts the corner by a few metres
  // instead of overshooting by the turning radius), never less than the advance.
  const AutopilotConfig c = shipped_config();
  const plant::VesselParams p = plant::load_vessel_file(kVesselFile);
  for (const double u : {2.1, 2.5, 3.0}) {
    plant::ManoeuvreOptions o;
    o.rudder_rad = -deg_to_rad(35.0);
    o.approach_speed_m_s = u;
    o.depth_m = 4.0;
    const plant::TurningResult r = plant::run_turning(p, o);
    ASSERT_TRUE(std::isfinite(r.advance_m)) << u;
    const double d_wo = std::min(
        wheel_over_distance(c.los.turn_radius_m, kPi / 2, c.los.wheel_over_max_m) + u * c.los.turn_lag_s,
        c.los.wheel_over_max_m);
    EXPECT_GE(d_wo, r.advance_m) << "U " << u;
    EXPECT_LE(d_wo, 1.15 * r.advance_m) << "U " << u;
  }
}

struct CornerRun {
  double max_outside_m = -1e9;  // largest distance of the centre beyond the usable channel (< 0: inside)
  double max_east_m = -1e9;
  double final_north_m = 0.0;
};

// 60 m channel east along N = 0 (|N| <= 30) into a 60 m channel north along E = 1500 (|E - 1500| <= 30):
// a 90 deg port corner. Usable half width = 30 m - half beam (2.5 m), so the hull side stays in the
// channel while the centre is inside; the test reports how far the centre came beyond it.
CornerRun corner_run(const AutopilotConfig& c, double speed_m_s) {
  Autopilot ap(c, barge_info(), open_water());
  const plant::VesselParams p = plant::load_vessel_file(kVesselFile);
  plant::MmgVessel v(p);
  v.reset({0, 0}, kPi / 2, speed_m_s, speed_to_rpm(barge_info(), speed_m_s));
  const plant::CurrentField none;
  Route r;
  r.waypoints = {{0, 0, speed_m_s}, {0, 1500, speed_m_s}, {3000, 1500, speed_m_s}};
  ap.on_route(r);
  const double half = 30.0 - 0.5 * barge_info().beam_m;
  CornerRun out;
  for (int k = 0; k < 12000; ++k) {  // 1200 s: 1.5 km + 1 km at >= 2 m/s
    const Micros t = static_cast<Micros>(k) * 100'000;
    const OwnState o = testing::measure_own_state(v, t);
    ap.on_own_state(o, t);
    const CycleOutput cmd = ap.cycle(t);
    v.set_command(cmd.rudder_rad, cmd.propeller_rpm);
    v.step(0.1, open_water(), &none);
    const double n = v.state().north_m, e = v.state().east_m;
    // Outside distance to the union of the two channel strips (each clipped at the far bank).
    const double out_canal = std::max(std::abs(n) - half, e - (1500.0 + half));
    const double out_branch = std::max(std::abs(e - 1500.0) - half, -half - n);
    out.max_outside_m = std::max(out.max_outside_m, std::min(out_canal, out_branch));
    out.max_east_m = std::max(out.max_east_m, e);
    out.final_north_m = n;
    if (n > 1200.0) break;
  }
  return out;
}

TEST(PlantTurn, WheelOverTakesTheBargeThroughANinetyDegreeCornerOfASixtyMetreChannel) {
  AutopilotConfig c = shipped_config();  // shipped LOS, turn anticipation and PID
  c.colav_enabled = false;
  const CornerRun on = corner_run(c, 2.5);
  EXPECT_LT(on.max_outside_m, 0.0) << "max east " << on.max_east_m;
  EXPECT_GT(on.final_north_m, 1000.0);  // it got round and up the branch
  RecordProperty("max_east_m", std::to_string(on.max_east_m));

  // The same corner without anticipation (switch at R_a = 20 m): the turning circle (~75 m) carries
  // the barge onto the far bank. This shows the check above can fail.
  c.los.turn_radius_m = 0.0;
  const CornerRun off = corner_run(c, 2.5);
  EXPECT_GT(off.max_outside_m, 5.0) << "max east " << off.max_east_m;
}

TEST(PlantTurn, MpcHeadingControlAlsoStaysInTheChannel) {
  AutopilotConfig c = shipped_config();
  c.colav_enabled = false;
  c.controller = "mpc";
  const CornerRun on = corner_run(c, 2.5);
  EXPECT_LT(on.max_outside_m, 0.0) << "max east " << on.max_east_m;
  EXPECT_GT(on.final_north_m, 1000.0);
}

}  // namespace
}  // namespace bargepilot::autopilot
