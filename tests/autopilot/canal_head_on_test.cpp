// Regression for the default demo's failure (configs/scenarios/default.yaml, t = 777 s contact):
// two MMG barges (configs/vessels/autobarge.yaml), each steered by the full autopilot with the
// shipped configuration and SB-MPC, meet head-on in the planner's demo S-57 canal (60 m wide,
// 4 m deep), both on routes along the canal axis of its 800 m P2-J reach (where the demo met).
// Before the lateral-offset behaviours the straight-line course-offset prediction saw every
// starboard offset leave the canal, both barges chose speed factor 0 and their hulls touched.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <tuple>

#include "bargepilot/autopilot/autopilot.hpp"
#include "bargepilot/charts/demo_chart.hpp"
#include "bargepilot/core/angles.hpp"
#include "bargepilot/marine/hull_geometry.hpp"
#include "two_vessel_fixture.hpp"

namespace bargepilot::autopilot {

using marine::hull_clearance_m;

namespace {

using two_vessel::SimBarge;
using two_vessel::TwoVesselFixture;

// What each barge did over the run.
struct BargeRecord {
  explicit BargeRecord(const SimBarge& b) : barge(&b) {}
  const SimBarge* barge;
  double max_abs_xte_m = 0.0;
  double min_speed_factor = 1.0;
  double min_lateral_m = 1e9;
  double max_lateral_m = -1e9;
  bool left_water = false;
  std::string final_mode;
};

TEST(CanalHeadOn, BothBargesKeepToStarboardAndPassPortToPortWithoutStoppingOrGrounding) {
  const charts::Chart& chart = two_vessel::demo_chart();
  TwoVesselFixture sim("own", "barge2");
  const plant::VesselParams& p = sim.params();
  using charts::demo::kJunction;
  using charts::demo::kP2;
  const double u0 = 2.1;  // the planner's speed on the demo route (route.csv of the demo run)
  // a: eastbound from P2, b: westbound from J, both on the axis (the planner's route is the axis).
  Route ra;
  ra.waypoints = {{kP2.north_m, kP2.east_m, u0}, {kJunction.north_m, kJunction.east_m, u0}};
  Route rb;
  rb.waypoints = {{kJunction.north_m, kJunction.east_m, u0}, {kP2.north_m, kP2.east_m, u0}};
  sim.a().start(ra, kPi / 2, u0, sim.info());
  sim.b().start(rb, -kPi / 2, u0, sim.info());
  BargeRecord a(sim.a()), b(sim.b());

  double min_centre_m = 1e9, min_clear_m = 1e9;
  const double dt = 0.1;
  for (int k = 0; k < 3000; ++k) {  // 300 s: meeting at ~190 s (800 m at 4.2 m/s), 110 s past it
    const Micros t = static_cast<Micros>(k) * 100'000;
    const two_vessel::TwoVesselTick tick = sim.cycle(t, true);  // target reports every cycle
    const OwnState &sa = tick.sa, &sb = tick.sb;
    for (auto [rec, s, o] : {std::tuple<BargeRecord*, const OwnState*, const CycleOutput*>{&a, &sa, &tick.oa},
                             {&b, &sb, &tick.ob}}) {
      rec->max_abs_xte_m = std::max(rec->max_abs_xte_m, std::abs(o->cross_track_error_m));
      rec->min_speed_factor = std::min(rec->min_speed_factor, o->colav_speed_factor);
      rec->min_lateral_m = std::min(rec->min_lateral_m, o->colav_lateral_offset_m);
      rec->max_lateral_m = std::max(rec->max_lateral_m, o->colav_lateral_offset_m);
      rec->final_mode = std::string(to_string(o->mode));
      // Midship and both bow corners must stay in water of draught depth.
      const double c = std::cos(s->heading_rad), sn = std::sin(s->heading_rad);
      for (double side : {-0.5, 0.5}) {
        const NedPoint bow{s->north_m + 0.5 * p.length_m * c - side * p.beam_m * sn,
                           s->east_m + 0.5 * p.length_m * sn + side * p.beam_m * c};
        if (!chart.is_navigable(bow, p.draught_m)) rec->left_water = true;
      }
      if (!chart.is_navigable({s->north_m, s->east_m}, p.draught_m)) rec->left_water = true;
    }
    min_centre_m = std::min(min_centre_m, std::hypot(sa.north_m - sb.north_m, sa.east_m - sb.east_m));
    min_clear_m = std::min(min_clear_m,
                           hull_clearance_m({{sa.north_m, sa.east_m}, sa.heading_rad, p.length_m, p.beam_m},
                                            {{sb.north_m, sb.east_m}, sb.heading_rad, p.length_m, p.beam_m}));
    sim.step(dt);
  }
  RecordProperty("min_centre_distance_m", std::to_string(min_centre_m));
  RecordProperty("min_hull_clearance_m", std::to_string(min_clear_m));
  // A sensible port-to-port pass in a 60 m canal: 15..45 m centre to centre (at least one beam plus
  // d_safe/2 of hull clearance; at most both barges on their bank sides, 2 x (30 - 2.5 - 5) m).
  EXPECT_GT(min_centre_m, 15.0) << min_centre_m;
  EXPECT_LT(min_centre_m, 45.0) << min_centre_m;
  EXPECT_GT(min_clear_m, 0.5 * 15.0) << min_clear_m;  // half of d_safe = 15 m (the MMG lags the prediction)
  for (const BargeRecord* rec : {&a, &b}) {
    SCOPED_TRACE(rec->barge->id);
    EXPECT_FALSE(rec->left_water);
    EXPECT_EQ(rec->min_speed_factor, 1.0) << "no stopping: the canal has room to pass";
    EXPECT_GE(rec->min_lateral_m, 0.0) << "only starboard shifts (rule 14, CEVNI keep to starboard)";
    // Half canal width minus half beam (the HIL bound of the demo).
    EXPECT_LT(rec->max_abs_xte_m, 30.0 - 5.05 / 2) << rec->max_abs_xte_m;
    EXPECT_EQ(rec->final_mode, "track");  // back on the route after the pass
  }
  EXPECT_GT(a.max_lateral_m + b.max_lateral_m, 0.0);  // somebody moved aside
}

}  // namespace
}  // namespace bargepilot::autopilot
