// What the plant needs besides its config, prepared once for every host (bargepilot-plant and the
// in-process stack of `bargepilot run`): the water (a chart if configured: the same files and origin
// as the planner and autopilot), the frame of the published positions, and the targets' autopilots.
#pragma once

#include <memory>
#include <vector>

#include "bargepilot/charts/water.hpp"
#include "bargepilot/core/frames.hpp"
#include "plant_component_config.hpp"

namespace bargepilot::plant_app {

struct PlantSetup {
  std::shared_ptr<const WaterModel> water;  ///< the chart, else open_water(); never null
  GeoFrame frame;                           ///< the chart's frame, else the configured origin's
  std::vector<TargetAutopilotSetup> target_autopilots;
};

/// Loads the configured chart (ConfigError / std::runtime_error naming the file) and identifies
/// every autopiloted target's vessel.
PlantSetup prepare_plant(const PlantComponentConfig& cfg);

}  // namespace bargepilot::plant_app
