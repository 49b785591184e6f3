// SB-MPC with the chart as its WaterModel: the grounding cost comes from the same S-57
// data the planner routes on (here the built-in demo cell, charts/demo_chart.hpp: main canal
// 60 m wide, 4 m deep, land outside).
#include <gtest/gtest.h>

#include <cmath>
#include <memory>

#include "bargepilot/autopilot/sbmpc.hpp"
#include "bargepilot/charts/chart.hpp"
#include "bargepilot/charts/chart_config.hpp"
#include "bargepilot/charts/demo_chart.hpp"
#include "bargepilot/core/angles.hpp"
#include "bargepilot/marine/hull_geometry.hpp"

namespace bargepilot::autopilot {

using marine::hull_clearance_m;

namespace {

constexpr double kL = 38.5, kB = 5.05, kDraught = 2.8;

const charts::Chart& demo_chart() {
  // The charts library's demo cell at the demo origin, loaded once.
  return *charts::shared_demo_chart();
}

SbMpcTarget barge(Vec2 p, double course_rad, double speed) {
  SbMpcTarget t;
  t.p_m = p;
  t.v_m_s = velocity(course_rad, speed);
  t.heading_rad = course_rad;
  t.length_m = kL;
  t.beam_m = kB;
  return t;
}

// Own barge eastbound on the West - P1 reach of the main canal (axis north = 0), keeping 8 m to its
// starboard (south) side; a barge comes westbound on its own starboard side (north +8 m).
TEST(ChartColav, MeetingInTheDemoCanalNeverChoosesABehaviourThatGrounds) {
  const charts::Chart& chart = demo_chart();
  ASSERT_TRUE(chart.is_navigable({-8.0, -1900.0}, kDraught + 0.5));
  ASSERT_FALSE(chart.is_navigable({-45.0, -1900.0}, kDraught + 0.5));  // south bank: land
  SbMpcConfig cfg = SbMpcConfig::defaults();
  SbMpc sb(cfg, chart);
  SbMpc open(cfg, open_water());
  SbMpcInput in;
  in.p_m = Vec2(-8.0, -1950.0);
  in.course_rad = kPi / 2;
  in.speed_m_s = 2.5;
  in.desired_course_rad = kPi / 2;
  in.desired_speed_m_s = 2.5;
  in.targets = {barge(Vec2(8.0, -1700.0), -kPi / 2, 2.5)};
  // A hard starboard turn (toward the south bank 22 m away) leaves the canal within the horizon.
  EXPECT_GT(sb.evaluate(in, 1.0, deg_to_rad(60)).grounding, 0.0);
  EXPECT_DOUBLE_EQ(open.evaluate(in, 1.0, deg_to_rad(60)).grounding, 0.0);
  const SbMpcDecision d = sb.decide(in);
  EXPECT_DOUBLE_EQ(sb.evaluate(in, d.speed_factor, d.course_offset_rad).grounding, 0.0);
  EXPECT_GE(d.course_offset_rad, 0.0);  // never a port turn toward the oncoming barge

  // Closed loop on the kinematic model: the own hull's midship and bow corners stay in water of
  // draught depth, and the barges do not touch.
  double chi = in.course_rad, u = in.speed_m_s;
  Vec2 p = in.p_m;
  double min_clear = 1e9;
  bool aground = false;
  SbMpcDecision dec;
  const double dt = 0.1;
  for (int k = 0; k < 2000; ++k) {
    const double t = k * dt;
    const Vec2 pt = Vec2(8.0, -1700.0) + t * velocity(-kPi / 2, 2.5);
    const double chi_d = kPi / 2 - std::atan((-(p.x() + 8.0)) / 200.0);  // LOS to the lane north = -8
    if (k % 10 == 0) {
      SbMpcInput step = in;
      step.p_m = p;
      step.course_rad = chi;
      step.speed_m_s = u;
      step.desired_course_rad = chi_d;
      step.targets = {barge(pt, -kPi / 2, 2.5)};
      dec = sb.decide(step);
    }
    p += dt * velocity(chi, u);
    chi = wrap_pi(chi + dt * angle_diff(wrap_pi(chi_d + dec.course_offset_rad), chi) / cfg.t_chi_s);
    u += dt * (dec.speed_factor * 2.5 - u) / cfg.t_u_s;
    min_clear = std::min(
        min_clear, hull_clearance_m({{p.x(), p.y()}, chi, kL, kB}, {{pt.x(), pt.y()}, -kPi / 2, kL, kB}));
    const double c = std::cos(chi), s = std::sin(chi);
    for (double side : {-0.5, 0.5}) {
      const NedPoint bow{p.x() + 0.5 * kL * c - side * kB * s, p.y() + 0.5 * kL * s + side * kB * c};
      if (!chart.is_navigable(bow, kDraught)) aground = true;
    }
    if (!chart.is_navigable({p.x(), p.y()}, kDraught)) aground = true;
  }
  RecordProperty("min_clearance_m", std::to_string(min_clear));
  EXPECT_FALSE(aground);
  EXPECT_GT(min_clear, 0.0);
}

}  // namespace
}  // namespace bargepilot::autopilot
