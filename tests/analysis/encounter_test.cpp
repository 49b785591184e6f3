// COLREGS situations on textbook geometries (rules 13-15); the expected labels follow from the
// sector definitions in encounter.hpp.
#include "bargepilot/analysis/encounter.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "bargepilot/autopilot/sbmpc.hpp"
#include "bargepilot/marine/colregs.hpp"

namespace bargepilot::analysis {
namespace {

const VesselKinematics kOwn{{0, 0}, 0.0, 0.0, 3.0};  // heading north at 3 m/s

VesselKinematics tgt(double n, double e, double course_deg, double speed) {
  return {{n, e}, deg_to_rad(course_deg), deg_to_rad(course_deg), speed};
}

TEST(Encounter, HeadOn) {
  EXPECT_EQ(classify_encounter(kOwn, tgt(1000, 20, 180, 3)), EncounterSituation::kHeadOn);
  // 15 deg off reciprocal, on a collision course (both reach (500, 0)... within 10 m): still
  // head-on (phi_HO = 22.5 deg).
  const double c = deg_to_rad(195);
  // Target placed so that it meets the own ship at (600, 0) after 200 s at 3 m/s.
  EXPECT_EQ(classify_encounter(kOwn, tgt(600 - 600 * std::cos(c), -600 * std::sin(c), 195, 3)),
            EncounterSituation::kHeadOn);
  // Same course 30 deg off reciprocal: a crossing from starboard.
  const double c30 = deg_to_rad(210);
  EXPECT_EQ(classify_encounter(kOwn, tgt(600 - 600 * std::cos(c30), -600 * std::sin(c30), 210, 3)),
            EncounterSituation::kCrossingGiveWay);
  // Closing but passing 320 m clear (CPA > 150 m risk distance): no situation.
  EXPECT_EQ(classify_encounter(kOwn, tgt(1000, 600, 210, 3)), EncounterSituation::kNone);
}

TEST(Encounter, CrossingSides) {
  // Target on the starboard bow heading west: own ship gives way (rule 15).
  EXPECT_EQ(classify_encounter(kOwn, tgt(500, 500, 270, 3)), EncounterSituation::kCrossingGiveWay);
  // Mirror image on the port side: own ship stands on.
  EXPECT_EQ(classify_encounter(kOwn, tgt(500, -500, 90, 3)), EncounterSituation::kCrossingStandOn);
}

TEST(Encounter, Overtaking) {
  // Slower target ahead on the same course: own ship is abaft its beam and faster (rule 13).
  EXPECT_EQ(classify_encounter(kOwn, tgt(300, 10, 0, 1.5)), EncounterSituation::kOvertaking);
  // Faster target astern: own ship is being overtaken.
  EXPECT_EQ(classify_encounter(kOwn, tgt(-300, 10, 0, 5)), EncounterSituation::kOvertaken);
}

TEST(Encounter, DivergingAndStatic) {
  // Target astern, going away south.
  EXPECT_EQ(classify_encounter(kOwn, tgt(-300, 0, 180, 3)), EncounterSituation::kDiverging);
  // Moored vessel ahead.
  EXPECT_EQ(classify_encounter(kOwn, tgt(300, 10, 0, 0.0)), EncounterSituation::kStatic);
  EXPECT_EQ(classify_encounter({{0, 0}, 0, std::nan(""), 3}, tgt(300, 10, 0, 1)),
            EncounterSituation::kUnknown);
}

TEST(Encounter, BearingIsRelativeToTheCourseLikeTheAutopilot) {
  // Own ship crabbing: heading 20 deg, course 0. A slow target at bearing 10 deg heading west meets
  // it at (984.8, 0) after 328 s: on the starboard side of the course (give way), although it is
  // on the port side of the heading. Course-based, as SB-MPC decides.
  const VesselKinematics own{{0, 0}, deg_to_rad(20), 0.0, 3.0};
  const double n = 1000 * std::cos(deg_to_rad(10)), e = 1000 * std::sin(deg_to_rad(10));
  EXPECT_EQ(classify_encounter(own, tgt(n, e, 270, e / (n / 3.0))), EncounterSituation::kCrossingGiveWay);
}

TEST(Encounter, Names) {
  EXPECT_EQ(to_string(EncounterSituation::kHeadOn), "head_on");
  EXPECT_EQ(to_string(EncounterSituation::kCrossingGiveWay), "crossing_give_way");
}

// The index's distances are the autopilot's defaults, so the index and the controller classify
// the same targets at the same moment (EncounterThresholds field comments).
TEST(Encounter, DistancesAreTheAutopilotDefaults) {
  const EncounterThresholds th;
  EXPECT_EQ(th.risk_distance_m, marine::ColregsParams{}.d_close_m);
  EXPECT_EQ(th.relevant_range_m, autopilot::SbMpcConfig{}.d_relevant_m);
}

}  // namespace
}  // namespace bargepilot::analysis
