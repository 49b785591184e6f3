// COLREGS predicates, one rule at a time, in the NED frame of core/frames.hpp: vectors are
// (north, east), bearings clockwise from north, positive relative bearing = starboard.
#include "bargepilot/marine/colregs.hpp"

#include <gtest/gtest.h>

#include "bargepilot/core/angles.hpp"

namespace bargepilot::marine {
namespace {

const ColregsParams kP{};  // ../shared/reference/sbmpc.md §4 angles, d_close 150 m
const Vec2 kOrigin(0.0, 0.0);
const Vec2 kNorth3 = velocity(0.0, 3.0);  // own ship: due north at 3 m/s

Vec2 bearing_point(double bearing_deg, double range_m) {
  return velocity(deg_to_rad(bearing_deg), range_m);  // same construction: range along a bearing
}

TEST(ColregsFrame, TargetAtRelativeBearingPlus45IsStarboard) {
  // ../shared/reference/sbmpc.md §5 pitfall 3: +45 deg must be STARBOARD in NED.
  EXPECT_NEAR(relative_bearing(kOrigin, 0.0, bearing_point(45, 100)), deg_to_rad(45), 1e-12);
  EXPECT_TRUE(is_starboard(kOrigin, 0.0, bearing_point(45, 100)));
  EXPECT_FALSE(is_starboard(kOrigin, 0.0, bearing_point(-45, 100)));
  // Own course east: a target to the south is on the starboard side.
  EXPECT_TRUE(is_starboard(kOrigin, kPi / 2, Vec2(-100, 0)));
  // Across the +-pi seam: heading 170 deg, target at bearing -170 deg (= 190) is 20 deg to starboard.
  EXPECT_NEAR(relative_bearing(kOrigin, deg_to_rad(170), bearing_point(-170, 100)), deg_to_rad(20), 1e-12);
}

TEST(ColregsPredicates, Close) {
  EXPECT_TRUE(is_close(150.0, kP));
  EXPECT_FALSE(is_close(150.1, kP));
}

TEST(ColregsPredicates, HeadOnNeedsReciprocalCourseAndTargetAhead) {
  const Vec2 ahead(500, 0);
  EXPECT_TRUE(is_head_on(kOrigin, kNorth3, ahead, velocity(kPi, 3.0), kP));
  // 20 deg off reciprocal: inside phi_HO = 22.5 deg.
  EXPECT_TRUE(is_head_on(kOrigin, kNorth3, ahead, velocity(deg_to_rad(160), 3.0), kP));
  // 30 deg off: not head-on (crossing).
  EXPECT_FALSE(is_head_on(kOrigin, kNorth3, ahead, velocity(deg_to_rad(150), 3.0), kP));
  // Reciprocal course but astern (already passed): not head-on (pitfall 2: v0.L, not v0.vi).
  EXPECT_FALSE(is_head_on(kOrigin, kNorth3, Vec2(-500, 0), velocity(kPi, 3.0), kP));
  // Target abeam at 80 deg: outside the 68.5 deg ahead sector.
  EXPECT_FALSE(is_head_on(kOrigin, kNorth3, bearing_point(80, 500), velocity(kPi, 3.0), kP));
  // Stationary target: never head-on.
  EXPECT_FALSE(is_head_on(kOrigin, kNorth3, ahead, Vec2(0.0, 0.0), kP));
}

TEST(ColregsPredicates, OvertakenWhenAFasterShipFollowsOurCourse) {
  EXPECT_TRUE(is_overtaken(kNorth3, velocity(0.2, 4.0), kP));
  EXPECT_FALSE(is_overtaken(kNorth3, velocity(0.2, 2.0), kP));             // slower: we overtake it
  EXPECT_FALSE(is_overtaken(kNorth3, velocity(deg_to_rad(90), 4.0), kP));  // 90 deg: crossing
}

TEST(ColregsPredicates, CrossedWhenCoursesDifferMoreThanPhiCr) {
  EXPECT_TRUE(is_crossed(kNorth3, velocity(deg_to_rad(-90), 3.0), kP));
  EXPECT_TRUE(is_crossed(kNorth3, velocity(deg_to_rad(70), 3.0), kP));
  EXPECT_FALSE(is_crossed(kNorth3, velocity(deg_to_rad(60), 3.0), kP));
}

TEST(ColregsPredicates, ViolationOnlyCloseOnStarboardInHeadOnOrCrossing) {
  const Vec2 vi_west = velocity(deg_to_rad(-90), 3.0);  // crossing from starboard toward west
  // Crossing target 40 deg to starboard at 100 m: close, starboard, crossed -> mu.
  EXPECT_TRUE(colregs_violation(kOrigin, kNorth3, 0.0, bearing_point(40, 100), vi_west, kP));
  // Same on the port side: no violation (we are the stand-on vessel).
  EXPECT_FALSE(
      colregs_violation(kOrigin, kNorth3, 0.0, bearing_point(-40, 100), velocity(deg_to_rad(90), 3.0), kP));
  // Far: no violation (pitfall 8).
  EXPECT_FALSE(colregs_violation(kOrigin, kNorth3, 0.0, bearing_point(40, 300), vi_west, kP));
  // A faster ship overtaking us on our starboard side: not a crossing.
  EXPECT_FALSE(colregs_violation(kOrigin, kNorth3, 0.0, bearing_point(100, 50), velocity(0.1, 4.5), kP));
  // Passed: abaft the beam beyond 112.5 deg.
  EXPECT_FALSE(colregs_violation(kOrigin, kNorth3, 0.0, bearing_point(130, 50), vi_west, kP));
}

TEST(ColregsRules, Rule14HeadOn) {
  EXPECT_EQ(classify_encounter(kOrigin, kNorth3, Vec2(800, 5), velocity(kPi, 3.0), 1000, kP),
            Encounter::kHeadOn);
}

TEST(ColregsRules, Rule15CrossingFromStarboardGivesWay) {
  // Target 45 deg to starboard heading west, on a collision course (both reach (300, 0) at t = 100 s).
  const Vec2 pi(300, 300);
  EXPECT_EQ(classify_encounter(kOrigin, kNorth3, pi, velocity(deg_to_rad(-90), 3.0), 1000, kP),
            Encounter::kCrossingGiveWay);
}

TEST(ColregsRules, Rule17CrossingFromPortStandsOn) {
  const Vec2 pi(300, -300);
  EXPECT_EQ(classify_encounter(kOrigin, kNorth3, pi, velocity(deg_to_rad(90), 3.0), 1000, kP),
            Encounter::kCrossingStandOn);
}

TEST(ColregsRules, Rule13OvertakingAndOvertaken) {
  // We are 200 m astern of a slower ship on the same course: we overtake (give way).
  EXPECT_EQ(classify_encounter(kOrigin, kNorth3, Vec2(200, 10), velocity(0.0, 1.5), 1000, kP),
            Encounter::kOvertaking);
  // A faster ship 200 m astern of us: it overtakes us, we stand on.
  EXPECT_EQ(classify_encounter(kOrigin, kNorth3, Vec2(-200, 10), velocity(0.0, 4.5), 1000, kP),
            Encounter::kOvertaken);
}

TEST(ColregsRules, FarDivergingOrStationaryIsNoSituation) {
  EXPECT_EQ(classify_encounter(kOrigin, kNorth3, Vec2(2000, 0), velocity(kPi, 3.0), 1000, kP),
            Encounter::kNone);
  EXPECT_EQ(classify_encounter(kOrigin, kNorth3, Vec2(-300, 0), velocity(kPi, 3.0), 1000, kP),
            Encounter::kNone);
  EXPECT_EQ(classify_encounter(kOrigin, kNorth3, Vec2(300, 0), Vec2(0, 0), 1000, kP), Encounter::kNone);
  // Converging but passing 400 m apart (CPA beyond d_close): no risk of collision.
  EXPECT_EQ(classify_encounter(kOrigin, kNorth3, Vec2(800, 400), velocity(kPi, 3.0), 1000, kP),
            Encounter::kNone);
}

TEST(ColregsCpa, ClosestApproachOfReciprocalTracks) {
  const Cpa c = closest_approach(kOrigin, kNorth3, Vec2(600, 30), velocity(kPi, 3.0));
  EXPECT_NEAR(c.t_s, 100.0, 1e-9);  // 600 m at 6 m/s closing
  EXPECT_NEAR(c.d_m, 30.0, 1e-9);
}

}  // namespace
}  // namespace bargepilot::marine
