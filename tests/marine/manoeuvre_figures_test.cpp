// The manoeuvre figures (manoeuvre_figures.hpp), the zig-zag rudder programme (rudder_programme.hpp)
// and the IMO criteria (imo_criteria.hpp) on trajectories whose figures follow from geometry: a
// steady circle and a first-order (Nomoto) heading response under the programme.
#include "bargepilot/marine/manoeuvre_figures.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <vector>

#include "bargepilot/core/angles.hpp"
#include "bargepilot/marine/imo_criteria.hpp"
#include "bargepilot/marine/rudder_programme.hpp"

namespace bargepilot::marine {
namespace {

// A turn to starboard at speed u on a circle of radius R from the origin, heading north at t = 0.
std::vector<TrajectorySample> circle(double radius_m, double u_m_s, double end_rad, double step_rad) {
  std::vector<TrajectorySample> tr;
  const double r = u_m_s / radius_m;
  for (double th = 0.0; th <= end_rad + 1e-12; th += step_rad) {
    tr.push_back({th / r, radius_m * std::sin(th), radius_m * (1.0 - std::cos(th)), wrap_pi(th), th, u_m_s,
                  0.0, r, deg_to_rad(35.0), 300.0});
  }
  return tr;
}

TEST(TurningMetrics, SteadyCircleGivesItsRadius) {
  const double R = 200.0, U = 4.0;
  const TurningResult t = turning_metrics(circle(R, U, 2.0 * kPi, deg_to_rad(0.5)), 5.0);
  ASSERT_TRUE(t.completed);
  EXPECT_NEAR(t.advance_m, R, 1e-2);  // chords between 0.5 deg samples: within a centimetre
  EXPECT_NEAR(t.transfer_m, R, 1e-2);
  EXPECT_NEAR(t.tactical_diameter_m, 2.0 * R, 1e-2);
  EXPECT_NEAR(t.time_to_90_s, 0.5 * kPi * R / U, 1e-6);
  EXPECT_NEAR(t.time_to_180_s, kPi * R / U, 1e-6);
  EXPECT_NEAR(t.steady_turning_radius_m, R, 1e-9);
  EXPECT_NEAR(t.steady_speed_mps, U, 1e-12);
  EXPECT_NEAR(t.steady_drift_deg, 0.0, 1e-12);
  EXPECT_NEAR(t.speed_loss_ratio, U / 5.0, 1e-12);
}

TEST(TurningMetrics, StoppingBefore180IsNotCompleted) {
  const TurningResult t = turning_metrics(circle(200.0, 4.0, deg_to_rad(120.0), deg_to_rad(1.0)), 4.0);
  EXPECT_FALSE(t.completed);
  EXPECT_TRUE(std::isfinite(t.advance_m));
  EXPECT_TRUE(std::isnan(t.tactical_diameter_m));
}

TEST(ZigzagProgramme, ReversesTheRudderAtEachSwitchHeading) {
  ZigzagProgramme p(deg_to_rad(10.0), deg_to_rad(10.0));
  EXPECT_DOUBLE_EQ(p.rudder_command_rad(), deg_to_rad(10.0));
  EXPECT_DOUBLE_EQ(p.switch_heading_change_rad(), deg_to_rad(10.0));
  EXPECT_FALSE(p.crossing(0.0, deg_to_rad(9.0)));
  const auto f = p.crossing(deg_to_rad(9.0), deg_to_rad(11.0));
  ASSERT_TRUE(f);
  EXPECT_NEAR(*f, 0.5, 1e-12);
  p.execute(12.0);
  EXPECT_DOUBLE_EQ(p.rudder_command_rad(), -deg_to_rad(10.0));
  EXPECT_DOUBLE_EQ(p.switch_heading_change_rad(), -deg_to_rad(10.0));
  EXPECT_FALSE(p.crossing(deg_to_rad(11.0), deg_to_rad(12.0)));  // the old side no longer counts
  for (double t : {20.0, 30.0, 40.0}) {
    EXPECT_FALSE(p.finished());
    p.execute(t);
  }
  EXPECT_TRUE(p.finished());
  EXPECT_EQ(p.execute_times_s(), (std::vector<double>{0.0, 12.0, 20.0, 30.0, 40.0}));
}

TEST(ZigzagProgramme, PortFirstAndZeroAngles) {
  ZigzagProgramme p(-deg_to_rad(20.0), deg_to_rad(20.0));
  EXPECT_EQ(p.side(), -1.0);
  EXPECT_DOUBLE_EQ(p.switch_heading_change_rad(), -deg_to_rad(20.0));
  EXPECT_THROW(ZigzagProgramme(0.0, 0.1), std::invalid_argument);
  EXPECT_THROW(ZigzagProgramme(0.1, 0.0), std::invalid_argument);
  EXPECT_THROW(ZigzagProgramme(NAN, 0.1), std::invalid_argument);
}

// First-order Nomoto yaw (T r' + r = K delta) under the 10/10 programme, Euler at 0.05 s.
struct ZigzagRun {
  std::vector<TrajectorySample> tr;
  std::vector<double> executes;
};
ZigzagRun nomoto_zigzag(double side) {
  const double K = 0.08, T = 12.0, dt = 0.05, U = 4.0;
  ZigzagProgramme p(side * deg_to_rad(10.0), deg_to_rad(10.0));
  ZigzagRun run;
  double t = 0.0, r = 0.0, dpsi = 0.0, n = 0.0, e = 0.0;
  run.tr.push_back({0.0, 0.0, 0.0, 0.0, 0.0, U, 0.0, 0.0, p.rudder_command_rad(), 300.0});
  while (t < 600.0 && !p.finished()) {
    r += dt * (K * p.rudder_command_rad() - r) / T;
    const double prev = dpsi;
    dpsi += dt * r;
    n += dt * U * std::cos(dpsi);
    e += dt * U * std::sin(dpsi);
    t += dt;
    if (const auto f = p.crossing(prev, dpsi)) p.execute(t - dt + *f * dt);
    run.tr.push_back({t, n, e, wrap_pi(dpsi), dpsi, U, 0.0, r, p.rudder_command_rad(), 300.0});
  }
  run.executes = p.execute_times_s();
  return run;
}

TEST(ZigzagMetrics, FiguresOfANomotoResponse) {
  const ZigzagRun run = nomoto_zigzag(1.0);
  ASSERT_EQ(run.executes.size(), 5u);
  const ZigzagResult z = zigzag_metrics(run.tr, run.executes, deg_to_rad(10.0), 1.0);
  ASSERT_TRUE(z.completed);
  EXPECT_GT(z.overshoot1_deg, 0.0);  // a lagging yaw always overshoots the switch heading
  EXPECT_GT(z.overshoot2_deg, 0.0);
  EXPECT_DOUBLE_EQ(z.initial_turning_time_s, run.executes[1]);
  EXPECT_DOUBLE_EQ(z.period_s, run.executes[3] - run.executes[1]);
  // The track to the 2nd execute is nearly straight: about U times the time.
  EXPECT_NEAR(z.initial_turning_distance_m, 4.0 * run.executes[1], 0.01 * 4.0 * run.executes[1]);
  // The port-first run is the mirror image: the same figures.
  const ZigzagRun port = nomoto_zigzag(-1.0);
  const ZigzagResult zp = zigzag_metrics(port.tr, port.executes, deg_to_rad(10.0), -1.0);
  EXPECT_NEAR(zp.overshoot1_deg, z.overshoot1_deg, 1e-9);
  EXPECT_NEAR(zp.overshoot2_deg, z.overshoot2_deg, 1e-9);
}

TEST(ImoCriteria, LengthOverSpeedAtFullScale) {
  EXPECT_DOUBLE_EQ(imo_length_over_speed_s({100.0, 1.0, deg_to_rad(35.0)}, 5.0), 20.0);
  EXPECT_DOUBLE_EQ(imo_length_over_speed_s({2.0, 25.0, deg_to_rad(35.0)}, 0.5), 20.0);  // √25 · 2 / 0.5
}

TEST(ImoCriteria, ZigzagLimitsFollowLengthOverSpeed) {
  ZigzagResult z;
  z.rudder_deg = 10.0;
  z.heading_deg = 10.0;
  z.approach_speed_mps = 5.0;
  z.overshoot1_deg = 14.0;
  z.overshoot2_deg = 30.0;
  z.initial_turning_distance_m = 200.0;
  const auto c = imo_zigzag_checks({100.0, 1.0, deg_to_rad(35.0)}, z);  // L/V = 20 s
  ASSERT_EQ(c.size(), 3u);
  EXPECT_DOUBLE_EQ(c[0].limit, 15.0);  // 5 + 0.5 L/V
  EXPECT_TRUE(c[0].pass);
  EXPECT_DOUBLE_EQ(c[1].limit, 32.5);  // 17.5 + 0.75 L/V
  EXPECT_TRUE(c[1].pass);
  EXPECT_DOUBLE_EQ(c[2].value, 2.0);  // 200 m / 100 m
  EXPECT_TRUE(c[2].pass);
  z.rudder_deg = z.heading_deg = 20.0;
  z.overshoot1_deg = 26.0;
  const auto c20 = imo_zigzag_checks({100.0, 1.0, deg_to_rad(35.0)}, z);
  ASSERT_EQ(c20.size(), 1u);
  EXPECT_FALSE(c20[0].pass);
  z.rudder_deg = z.heading_deg = 15.0;
  EXPECT_TRUE(imo_zigzag_checks({100.0, 1.0, deg_to_rad(35.0)}, z).empty());
}

TEST(ImoCriteria, TurningCriteriaOnlyAtFullRudder) {
  TurningResult t;
  t.completed = true;
  t.advance_m = 400.0;
  t.tactical_diameter_m = 520.0;
  t.rudder_deg = 20.0;
  EXPECT_TRUE(imo_turning_checks({100.0, 1.0, deg_to_rad(35.0)}, t).empty());
  const auto c = imo_turning_checks({100.0, 1.0, deg_to_rad(20.0)}, t);  // 20 deg is this rudder's limit
  ASSERT_EQ(c.size(), 2u);
  EXPECT_TRUE(c[0].pass);   // 4.0 L <= 4.5 L
  EXPECT_FALSE(c[1].pass);  // 5.2 L > 5 L
}

}  // namespace
}  // namespace bargepilot::marine
