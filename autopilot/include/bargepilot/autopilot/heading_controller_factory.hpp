// The one place that knows which heading controllers exist: make_heading_controller() builds the
// controller named by the config value `controller` from its own config section.
//
// Adding a controller: a class implementing HeadingController (its own header and source), its
// config struct in AutopilotConfig with a reader section in autopilot_config.cpp, and one line in
// the table of heading_controller_factory.cpp. The autopilot runs the configured controller with
// the PID (kFallbackController) beside it as the fallback (autopilot.hpp, "Heading control").
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "bargepilot/autopilot/autopilot_config.hpp"
#include "bargepilot/autopilot/heading_controller.hpp"
#include "bargepilot/autopilot/types.hpp"

namespace bargepilot::autopilot {

/// The controller that never refuses a result: used whenever another controller does.
inline constexpr const char* kFallbackController = "pid";

/// Names accepted for the config value `controller`, in the factory table's order.
const std::vector<std::string>& heading_controller_names();

/// Builds controller `name` from its section of `cfg` for `vessel` (rudder limits, identified
/// model). Throws std::invalid_argument naming the key and value for an unknown name, and the
/// controller's own std::invalid_argument for a bad section.
std::unique_ptr<HeadingController> make_heading_controller(const std::string& name,
                                                           const AutopilotConfig& cfg,
                                                           const VesselModelInfo& vessel);

/// Builds every known controller once and drops it, so a bad section shows at start even when
/// another controller is selected.
void check_heading_controllers(const AutopilotConfig& cfg, const VesselModelInfo& vessel);

}  // namespace bargepilot::autopilot
