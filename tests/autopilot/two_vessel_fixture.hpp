// Two-barge encounter set-up shared by the closed-loop regressions canal_head_on_test.cpp and
// crossing_test.cpp: two MMG barges (configs/vessels/autobarge.yaml), each steered by the full
// autopilot with the shipped configs/autopilot.yaml (SB-MPC on), sailing in the planner's demo
// S-57 chart (60 m canal, 4 m main depth). Each barge sees the other as an AIS-like target built
// from its true state, so the encounter is decided by the autopilots alone.
//
// Time stepping: cycle(t) is one autopilot cycle of both barges on the states measured at t, then
// step(dt) integrates both hulls over dt in the chart's depth. The tests keep their bookkeeping
// (clearances, xte, ...) between the two calls.
#pragma once

#include <string>

#include "bargepilot/autopilot/autopilot.hpp"
#include "bargepilot/autopilot/types.hpp"
#include "bargepilot/charts/chart.hpp"
#include "bargepilot/core/clock.hpp"
#include "bargepilot/plant/mmg_vessel.hpp"
#include "bargepilot/plant/vessel.hpp"

namespace bargepilot::autopilot::two_vessel {

/// configs/vessels/autobarge.yaml of the source tree.
std::string autobarge_file();

/// The planner's demo S-57 chart (loaded once, from GDAL's in-memory file system).
const charts::Chart& demo_chart();

/// configs/autopilot.yaml, with its own target echo `echo_id` ignored (as the shell sets it).
AutopilotConfig shipped_config(const std::string& echo_id);

/// Perfect own-state measurement of an MMG hull at time t (course/SOG from u, v and psi; no current).
OwnState measure(const plant::MmgVessel& v, Micros t);

/// The target report another vessel receives of the measured state `o` (reported at o.utime).
Target as_target(const std::string& id, const OwnState& o, const plant::VesselParams& p);

/// One barge: its identity, its autopilot (on the demo chart) and its MMG hull.
struct SimBarge {
  SimBarge(std::string id_, const AutopilotConfig& cfg, const VesselModelInfo& info,
           const plant::VesselParams& p);
  /// Gives the autopilot `route` and puts the hull on its first waypoint at heading_rad, surging at
  /// speed_m_s with the propeller at the identified rpm for that speed.
  void start(const Route& route, double heading_rad, double speed_m_s, const VesselModelInfo& info);

  std::string id;
  Autopilot ap;
  plant::MmgVessel v;
};

/// Both barges' measured states and autopilot outputs of one cycle.
struct TwoVesselTick {
  OwnState sa, sb;
  CycleOutput oa, ob;
};

class TwoVesselFixture {
 public:
  /// Loads the autobarge, identifies its autopilot model at the demo's main depth and builds barges
  /// `id_a` and `id_b` with the shipped configuration (each ignoring its own echo).
  TwoVesselFixture(const std::string& id_a, const std::string& id_b);

  /// At time t: measures both hulls, gives each autopilot its own state and, when report_targets,
  /// the other barge as its one target; runs one cycle of each and applies the commands to the hulls.
  TwoVesselTick cycle(Micros t, bool report_targets);
  /// Integrates both hulls over dt_s in the demo chart's depth (no current).
  void step(double dt_s);

  const plant::VesselParams& params() const { return params_; }
  const VesselModelInfo& info() const { return info_; }
  SimBarge& a() { return a_; }
  SimBarge& b() { return b_; }

 private:
  plant::VesselParams params_;
  VesselModelInfo info_;
  SimBarge a_, b_;
};

}  // namespace bargepilot::autopilot::two_vessel
