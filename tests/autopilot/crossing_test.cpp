// Regression for configs/scenarios/crossing_junction.yaml (hull contact at t = 224.9 s before the
// turning-target prediction): the own barge sails east along the demo canal (N 350) towards the
// T-junction at (N 350, E 200); a second barge comes south out of the harbour branch and turns west
// into the canal at the junction. Both are MMG barges (configs/vessels/autobarge.yaml) steered by
// the full autopilot with the shipped configuration, in the planner's demo S-57 chart. Before, our
// SB-MPC predicted the still-turning target straight along its south-west course, shifted to port
// (towards the branch mouth) and stopped; the target completed its turn onto the north half of the
// canal and the hulls touched.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "bargepilot/autopilot/autopilot.hpp"
#include "bargepilot/charts/demo_chart.hpp"
#include "bargepilot/core/angles.hpp"
#include "bargepilot/marine/hull_geometry.hpp"
#include "two_vessel_fixture.hpp"

namespace bargepilot::autopilot {

using marine::hull_clearance_m;

namespace {

using two_vessel::TwoVesselFixture;

TEST(TargetMotion, ConstantTurnRateArcThenStraight) {
  // Quarter circle at U = 2 m/s, r = +1 deg/s (starboard): radius R = U / r = 114.59 m; from course
  // 180 deg (south) at the origin the turn centre is R to the west, so after 90 s the target heads
  // west at (-R, -R), and 10 s later it is 20 m further west. Exact up to rounding.
  const double r = deg_to_rad(1.0), u = 2.0, rad = u / r;
  const TargetMotion a = predict_target_motion(Vec2::Zero(), kPi, u, r, kPi / 2, 90.0);
  EXPECT_NEAR(a.p_m.x(), -rad, 1e-9);
  EXPECT_NEAR(a.p_m.y(), -rad, 1e-9);
  EXPECT_NEAR(a.course_rad, -kPi / 2, 1e-12);
  const TargetMotion b = predict_target_motion(Vec2::Zero(), kPi, u, r, kPi / 2, 100.0);
  EXPECT_NEAR(b.p_m.x(), -rad, 1e-9);
  EXPECT_NEAR(b.p_m.y(), -rad - 20.0, 1e-9);
  // No turn left: straight line.
  const TargetMotion c = predict_target_motion(Vec2(1.0, 2.0), 0.0, u, r, 0.0, 10.0);
  EXPECT_NEAR(c.p_m.x(), 21.0, 1e-12);
  EXPECT_NEAR(c.p_m.y(), 2.0, 1e-12);
}

TEST(CrossingJunction, TurningBranchBargeIsPassedStarboardSideWithoutContactOrPortShift) {
  const charts::Chart& chart = two_vessel::demo_chart();
  TwoVesselFixture sim("own", "branch");
  const plant::VesselParams& p = sim.params();
  using charts::demo::kJunction;
  // The scenario's routes and speeds (crossing_junction.yaml).
  Route r_own;
  r_own.waypoints = {{350.0, -550.0, 3.0}, {kJunction.north_m, kJunction.east_m, 3.0}, {0.0, 800.0, 3.0}};
  Route r_branch;
  r_branch.waypoints = {
      {870.0, 200.0, 2.5}, {kJunction.north_m, kJunction.east_m, 2.5}, {350.0, -600.0, 2.5}};
  sim.a().start(r_own, kPi / 2, 3.0, sim.info());
  sim.b().start(r_branch, kPi, 2.5, sim.info());

  double min_clear_m = 1e9, min_lateral_near_m = 1e9, min_speed_factor = 1.0;
  bool left_water = false;
  const double dt = 0.1;
  for (int k = 0; k < 3300; ++k) {  // 330 s: the scenario met at ~225 s
    const Micros t = static_cast<Micros>(k) * 100'000;
    // 1 Hz target reports, as the plant publishes them.
    const two_vessel::TwoVesselTick tick = sim.cycle(t, k % 10 == 0);
    const OwnState &so = tick.sa, &sb = tick.sb;
    const CycleOutput& oo = tick.oa;
    const double clear = hull_clearance_m({{so.north_m, so.east_m}, so.heading_rad, p.length_m, p.beam_m},
                                          {{sb.north_m, sb.east_m}, sb.heading_rad, p.length_m, p.beam_m});
    min_clear_m = std::min(min_clear_m, clear);
    if (clear < 150.0) min_lateral_near_m = std::min(min_lateral_near_m, oo.colav_lateral_offset_m);
    min_speed_factor = std::min(min_speed_factor, oo.colav_speed_factor);
    for (const OwnState* s : {&so, &sb}) {
      if (!chart.is_navigable({s->north_m, s->east_m}, p.draught_m)) left_water = true;
    }
    sim.step(dt);
  }
  const OwnState end = two_vessel::measure(sim.a().v, 0);
  RecordProperty("min_hull_clearance_m", std::to_string(min_clear_m));
  // Shipped d_safe is 15 m of hull clearance; half of it allows for the MMG hull lagging the
  // first-order prediction (as in canal_head_on_test). Before the fix: contact (0 m).
  EXPECT_GT(min_clear_m, 0.5 * 15.0) << min_clear_m;
  EXPECT_GE(min_lateral_near_m, 0.0) << "never shift to port towards the branch mouth (rule 9)";
  EXPECT_EQ(min_speed_factor, 1.0) << "a 60 m canal has room to pass without stopping";
  EXPECT_FALSE(left_water);
  // Past the junction on the leg towards (0, 800): south of the canal axis, east of the junction.
  EXPECT_LT(end.north_m, kJunction.north_m);
  EXPECT_GT(end.east_m, kJunction.east_m);
}

}  // namespace
}  // namespace bargepilot::autopilot
