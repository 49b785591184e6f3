// Plant library structs -> LCM messages, through the marine value types and the one conversion of
// each message (messages/conversions.hpp).
#pragma once

#include <string>

#include "bargepilot/core/frames.hpp"
#include "bargepilot/plant/simulation.hpp"
#include "bargepilot/target_list_t.hpp"
#include "bargepilot/vessel_state_t.hpp"

namespace bargepilot::plant_app {

vessel_state_t to_message(const plant::VesselState& s, const std::string& id, const GeoFrame& frame,
                          std::int64_t utime, std::int64_t seq);
target_list_t to_message(const std::vector<plant::TargetReport>& reports, const GeoFrame& frame,
                         std::int64_t utime, std::int64_t seq);

}  // namespace bargepilot::plant_app
