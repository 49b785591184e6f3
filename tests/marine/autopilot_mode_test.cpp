// The autopilot mode's wire strings: one list for the autopilot, the message checks and the
// analysis (marine/autopilot_mode.hpp). "manual" is not a mode: nothing in bargepilot steers by hand.
#include "bargepilot/marine/autopilot_mode.hpp"

#include <gtest/gtest.h>

#include <string>

namespace bargepilot::marine {
namespace {

TEST(AutopilotMode, EveryModeRoundTripsThroughItsWireString) {
  for (AutopilotMode m :
       {AutopilotMode::kIdle, AutopilotMode::kTrack, AutopilotMode::kColav, AutopilotMode::kFallback,
        AutopilotMode::kArrived, AutopilotMode::kManoeuvre, AutopilotMode::kManoeuvreDone}) {
    EXPECT_EQ(parse_autopilot_mode(to_string(m)), m) << to_string(m);
  }
}

TEST(AutopilotMode, WireStringsAreThoseOfTheContract) {
  // lcmtypes/autopilot_status_t.lcm: "idle", "track", "colav", "fallback", "arrived", "manoeuvre",
  // "manoeuvre_done".
  EXPECT_EQ(to_string(AutopilotMode::kIdle), "idle");
  EXPECT_EQ(to_string(AutopilotMode::kTrack), "track");
  EXPECT_EQ(to_string(AutopilotMode::kColav), "colav");
  EXPECT_EQ(to_string(AutopilotMode::kFallback), "fallback");
  EXPECT_EQ(to_string(AutopilotMode::kArrived), "arrived");
  EXPECT_EQ(to_string(AutopilotMode::kManoeuvre), "manoeuvre");
  EXPECT_EQ(to_string(AutopilotMode::kManoeuvreDone), "manoeuvre_done");
}

TEST(AutopilotMode, AnythingElseIsUnknown) {
  // "maneuver": the project spells it manoeuvre, and the wire accepts only that spelling.
  for (const std::string s : {"manual", "unknown", "", "Track", "maneuver", "idle "})
    EXPECT_EQ(parse_autopilot_mode(s), AutopilotMode::kUnknown) << "'" << s << "'";
  EXPECT_EQ(to_string(AutopilotMode::kUnknown), "unknown");
}

}  // namespace
}  // namespace bargepilot::marine
