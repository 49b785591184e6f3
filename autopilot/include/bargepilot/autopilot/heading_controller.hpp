// Heading controllers behind one interface: PID (pid_controller.hpp) and NLopt-SLSQP MPC on a
// Nomoto model (mpc_controller.hpp). The autopilot picks one by the config value `controller`
// (make_heading_controller, heading_controller_factory.hpp); the PID is also the fallback whenever
// another controller refuses its result.
//
// Sign convention (core/frames.hpp): heading error e = wrap(psi_ref - psi) > 0 asks for a turn to
// starboard, and a positive rudder turns the ship to starboard.
#pragma once

#include <memory>
#include <string>

namespace bargepilot::autopilot {

struct HeadingControlInput {
  double heading_rad = 0.0;      ///< measured psi (-pi, pi]
  double yaw_rate_rad_s = 0.0;   ///< measured r
  double heading_ref_rad = 0.0;  ///< psi_ref (-pi, pi]
  double rudder_rad = 0.0;       ///< measured (actual) rudder angle
  double speed_m_s = 0.0;        ///< speed through water, for speed-scheduled models
  double dt_s = 0.1;             ///< control period
  double time_budget_s = 0.05;   ///< wall time the controller may use in this cycle
};

struct HeadingCommand {
  double rudder_rad = 0.0;  ///< command within the rudder limits (PID: also one period's slew; MPC: its plan
                            ///< obeys the rate per sample)
  bool ok = true;           ///< false: the controller refused its own result (caller falls back)
  std::string failure;      ///< why, when !ok
  int evaluations = 0;      ///< objective evaluations (MPC)
  double solve_time_s = 0.0;  ///< wall time spent
};

/// Rudder limits shared by every controller.
struct RudderLimits {
  double max_rad = 0.6108652381980153;          ///< 35 deg
  double max_rate_rad_s = 0.08726646259971647;  ///< 5 deg/s
};

class HeadingController {
 public:
  virtual ~HeadingController() = default;
  virtual HeadingCommand compute(const HeadingControlInput& in) = 0;
  /// Clears internal state (integrators, warm starts); `rudder_rad` is the current rudder.
  virtual void reset(double rudder_rad) = 0;
  /// Told the command that was applied when another controller's result was used this cycle, so
  /// this one starts from it when it takes over (bumpless fallback). Default: nothing to track.
  virtual void track(double /*applied_rudder_rad*/) {}
  /// The config value `controller` that selects this controller (also the status' controller).
  virtual const char* name() const = 0;
};

}  // namespace bargepilot::autopilot
