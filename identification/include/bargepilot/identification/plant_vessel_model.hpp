// Adapter from the plant library's MMG vessel (plant/include/bargepilot/plant/mmg_vessel.hpp) to the
// ManoeuvringModel that vessel identification drives; the identification itself does not depend on
// the plant.
#pragma once

#include <limits>
#include <string>

#include "bargepilot/charts/water.hpp"
#include "bargepilot/identification/vessel_identification.hpp"
#include "bargepilot/plant/mmg_vessel.hpp"
#include "bargepilot/plant/vessel.hpp"

namespace bargepilot::identification {

/// The MMG vessel in calm water of constant depth (inf = deep), no current.
class PlantManoeuvringModel final : public ManoeuvringModel {
 public:
  explicit PlantManoeuvringModel(const plant::VesselParams& params,
                                 double depth_m = std::numeric_limits<double>::infinity());
  void reset(double u_m_s, double rpm) override;
  void step(double rudder_cmd_rad, double rpm_cmd, double dt_s) override;
  ManoeuvringSample sample() const override;
  VesselModelInfo description() const override;

 private:
  plant::MmgVessel vessel_;
  ConstantDepthWater water_;
  bool deep_;
};

/// Loads a vessel file with the plant's loader (ConfigError on a bad file) and identifies the
/// speed-rpm table and Nomoto indices at water depth `depth_m` (inf = deep water).
VesselModelInfo identify_vessel_file(const std::string& vessel_file,
                                     double depth_m = std::numeric_limits<double>::infinity(),
                                     const IdentificationOptions& opt = {});

}  // namespace bargepilot::identification
