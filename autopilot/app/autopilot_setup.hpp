// What the autopilot needs besides its config, prepared once for every host (bargepilot-autopilot
// and the in-process stack of `bargepilot run`): the identified model of the own vessel and the
// chart's water for the grounding cost, if charts are configured.
#pragma once

#include <memory>
#include <string>

#include "autopilot_component.hpp"
#include "bargepilot/autopilot/autopilot.hpp"
#include "bargepilot/charts/water.hpp"

namespace bargepilot::autopilot_app {

struct AutopilotSetup {
  autopilot::VesselModelInfo vessel;
  std::shared_ptr<const WaterModel> water;  ///< the chart, else open water; never null
};

/// Identifies the vessel of `cfg` (read from `config_file`, named in errors: ConfigError if it has
/// no vessel_file) at the configured water depth, and loads the configured charts.
AutopilotSetup prepare_autopilot(const AutopilotComponentConfig& cfg, const std::string& config_file);

}  // namespace bargepilot::autopilot_app
