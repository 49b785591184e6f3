// Message <-> library struct conversion for the autopilot process: the inputs through the shared
// conversions (messages/conversions.hpp), the outputs from the autopilot's CycleOutput.
#pragma once

#include "bargepilot/actuator_cmd_t.hpp"
#include "bargepilot/autopilot/autopilot.hpp"
#include "bargepilot/autopilot_status_t.hpp"
#include "bargepilot/route_t.hpp"
#include "bargepilot/target_list_t.hpp"
#include "bargepilot/vessel_state_t.hpp"

namespace bargepilot::autopilot_app {

autopilot::OwnState to_own_state(const vessel_state_t& m);
std::vector<autopilot::Target> to_targets(const target_list_t& m);
autopilot::Route to_route(const route_t& m);
actuator_cmd_t to_actuator_cmd(const autopilot::CycleOutput& out);
autopilot_status_t to_status(const autopilot::CycleOutput& out);

}  // namespace bargepilot::autopilot_app
