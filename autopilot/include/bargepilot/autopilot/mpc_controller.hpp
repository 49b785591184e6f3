// Heading MPC solved with NLopt LD_SLSQP (../shared/reference/nlopt_ompl.md §1).
//
// Decision variables: the rudder sequence delta_0..delta_{N-1} [rad], bounds |delta_k| <= delta_max.
// Model: discrete Nomoto (nomoto.hpp) in heading-error coordinates, speed-scheduled at the current
// speed through water, sample time Ts (zero-order hold), single shooting.
// Cost:
//   J = sum_{k=1..N} ( w_psi e_k^2 + w_r r_k^2 ) + sum_{k=0..N-1} ( w_delta delta_k^2
//       + w_ddelta (delta_k - delta_{k-1})^2 ),   delta_{-1} = measured rudder
// Constraints (2N linear inequalities, one vector constraint, exact Jacobian):
//   |delta_k - delta_{k-1}| <= rate_max Ts
// Gradient: exact, by a backward adjoint sweep (lambda_k = dl/dx_k + A^T lambda_{k+1},
// dJ/d delta_j = B^T lambda_{j+1} + rudder terms).
// Real-time guards: warm start from the last solution shifted by one step, set_maxtime() inside the
// cycle's budget, xtol_rel/ftol_rel and max evaluations always set. Every result is checked before
// it is used: finite, within bounds (clipped only by round-off), rate constraints met within 1e-6 rad,
// NLopt did not fail. Otherwise ok = false, the failure is named, and the caller uses the PID.
// The controller never throws from compute(): NLopt exceptions (roundoff_limited is accepted after
// the checks; forced_stop, runtime_error, invalid_argument are refused) are caught here.
#pragma once

#include <vector>

#include "bargepilot/autopilot/heading_controller.hpp"
#include "bargepilot/autopilot/nomoto.hpp"

namespace bargepilot::autopilot {

struct MpcConfig {
  int horizon_steps = 20;      ///< N
  double sample_time_s = 1.0;  ///< Ts
  double w_heading = 1.0;      ///< [1/rad^2]
  double w_yaw_rate = 50.0;    ///< [s^2/rad^2]
  double w_rudder = 0.01;      ///< [1/rad^2]
  double w_rudder_rate = 0.1;  ///< [1/rad^2]
  double xtol_rel = 1e-4;
  double ftol_rel = 1e-6;
  int max_evaluations = 200;
  double budget_fraction = 0.8;  ///< share of the cycle's time budget given to set_maxtime
  double min_speed_m_s = 0.5;    ///< model speed floor
  NomotoIndices model;           ///< identified or given
  double length_m = 38.5;        ///< hull length for the speed scheduling
};

/// The MPC cost J(u) of the file header for initial state x0 and measured rudder delta_prev, with its
/// exact gradient into grad[0..n) when grad != nullptr. `xs` is scratch (state trajectory).
double mpc_objective(const DiscreteNomoto& m, const MpcConfig& c, const NomotoVector& x0, double delta_prev,
                     const double* u, int n, double* grad, std::vector<NomotoVector>& xs);

/// Test seam: forces a failure path so the fallback can be exercised deterministically.
enum class MpcFault { kNone, kNanSolution, kObjectiveThrows, kViolateRate };

class MpcHeadingController final : public HeadingController {
 public:
  /// Throws std::invalid_argument on a bad config.
  MpcHeadingController(const MpcConfig& cfg, const RudderLimits& limits);
  HeadingCommand compute(const HeadingControlInput& in) override;
  void reset(double rudder_rad) override;
  const char* name() const override { return "mpc"; }

  void inject_fault(MpcFault f) { fault_ = f; }
  /// The full optimal sequence of the last accepted solve (for tests).
  const std::vector<double>& last_solution() const { return last_; }
  const MpcConfig& config() const { return cfg_; }

 private:
  /// Rediscretises the model when the speed moved by more than 1 cm/s.
  void update_model(double speed_m_s);
  /// The initial guess: the last solution shifted by one step, else the rudder held.
  std::vector<double> warm_start(double delta_prev) const;

  MpcConfig cfg_;
  RudderLimits lim_;
  std::vector<double> last_;  ///< last accepted solution (warm start), empty = cold
  MpcFault fault_ = MpcFault::kNone;
  DiscreteNomoto model_;  ///< discretised at model_speed_m_s_
  double model_speed_m_s_ = 0.0;
  bool model_valid_ = false;
};

}  // namespace bargepilot::autopilot
