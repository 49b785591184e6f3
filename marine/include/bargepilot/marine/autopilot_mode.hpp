// What the autopilot is doing: the `mode` of actuator_cmd_t and autopilot_status_t, as one enum for
// the autopilot that sets it, the message checks that accept it and the analysis that reads it.
// The wire spelling is the lower-case name (to_string / parse_autopilot_mode); the list is the one
// in lcmtypes/autopilot_status_t.lcm. There is no "manual" mode: nothing in bargepilot steers by
// hand, and ACTUATOR_CMD comes from the autopilot only (README's channel table).
#pragma once

#include <string_view>

namespace bargepilot::marine {

enum class AutopilotMode {
  kUnknown,        ///< not a mode: a string that is none of the below (never sent)
  kIdle,           ///< no route (or no own state yet): hold heading
  kTrack,          ///< following the route
  kColav,          ///< following the route with a collision-avoidance correction
  kFallback,       ///< own state stale: rudder midships, reduced rpm
  kArrived,        ///< at the last waypoint: stopped
  kManoeuvre,      ///< a manoeuvring trial is running
  kManoeuvreDone,  ///< the trial's programme has ended
};

/// "idle", "track", "colav", "fallback", "arrived", "manoeuvre", "manoeuvre_done"; "unknown" for
/// kUnknown.
std::string_view to_string(AutopilotMode mode);

/// The mode a wire string names; kUnknown for anything else (including "unknown" and "manual").
AutopilotMode parse_autopilot_mode(std::string_view mode);

}  // namespace bargepilot::marine
