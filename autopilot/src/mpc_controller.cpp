#include "bargepilot/autopilot/mpc_controller.hpp"

#include <algorithm>
#include <cmath>
#include <nlopt.hpp>
#include <optional>
#include <stdexcept>
#include <string>

#include "bargepilot/core/angles.hpp"
#include "bargepilot/core/clock.hpp"

namespace bargepilot::autopilot {
namespace {

constexpr double kConstraintTol_rad = 1e-6;

struct Problem {
  const DiscreteNomoto* m = nullptr;
  const MpcConfig* cfg = nullptr;
  NomotoVector x0;
  double delta_prev = 0.0;  // measured rudder
  double max_step = 0.0;    // rate * Ts
  int evaluations = 0;
  bool throw_inside = false;
  std::vector<NomotoVector> xs;  // scratch
};

double objective(unsigned n, const double* u, double* grad, void* data) {
  auto* p = static_cast<Problem*>(data);
  ++p->evaluations;
  if (p->throw_inside) throw std::runtime_error("injected objective failure");
  return mpc_objective(*p->m, *p->cfg, p->x0, p->delta_prev, u, static_cast<int>(n), grad, p->xs);
}

// result[2k] = (u_k - u_{k-1}) - s <= 0, result[2k+1] = -(u_k - u_{k-1}) - s <= 0.
void rate_constraints(unsigned m, double* result, unsigned n, const double* u, double* grad, void* data) {
  auto* p = static_cast<Problem*>(data);
  if (grad != nullptr) std::fill(grad, grad + static_cast<std::size_t>(m) * n, 0.0);
  const std::size_t nn = n;
  for (std::size_t k = 0; k < nn; ++k) {
    const double du = u[k] - (k == 0 ? p->delta_prev : u[k - 1]);
    result[2 * k] = du - p->max_step;
    result[2 * k + 1] = -du - p->max_step;
    if (grad != nullptr) {
      grad[(2 * k) * nn + k] = 1.0;
      grad[(2 * k + 1) * nn + k] = -1.0;
      if (k > 0) {
        grad[(2 * k) * nn + k - 1] = -1.0;
        grad[(2 * k + 1) * nn + k - 1] = 1.0;
      }
    }
  }
}

// Runs SLSQP from *x; the reason when NLopt failed (roundoff_limited is not a failure here).
std::optional<std::string> solve(Problem* p, double umax, double budget_s, std::vector<double>* x) {
  const MpcConfig& cfg = *p->cfg;
  const int n = cfg.horizon_steps;
  nlopt::opt opt(nlopt::LD_SLSQP, static_cast<unsigned>(n));
  opt.set_lower_bounds(std::vector<double>(static_cast<std::size_t>(n), -umax));
  opt.set_upper_bounds(std::vector<double>(static_cast<std::size_t>(n), umax));
  opt.set_min_objective(objective, p);
  opt.add_inequality_mconstraint(rate_constraints, p,
                                 std::vector<double>(static_cast<std::size_t>(2 * n), 1e-9));
  opt.set_xtol_rel(cfg.xtol_rel);
  opt.set_ftol_rel(cfg.ftol_rel);
  opt.set_maxeval(cfg.max_evaluations);
  opt.set_maxtime(budget_s);

  double f = 0.0;
  try {
    const nlopt::result r = opt.optimize(*x, f);
    if (r < 0) return "nlopt result " + std::to_string(static_cast<int>(r));
  } catch (const nlopt::roundoff_limited&) {
    // Accepted after the checks of check_solution (nlopt issues #550, #350).
  } catch (const nlopt::forced_stop&) {
    return "nlopt forced stop";
  } catch (const std::invalid_argument& e) {
    return std::string("nlopt invalid argument: ") + e.what();
  } catch (const std::exception& e) {
    return std::string("nlopt: ") + e.what();
  }
  return std::nullopt;
}

// Why the solution *x must not be used, or nullptr; clips round-off beyond the bounds.
const char* check_solution(const Problem& p, double umax, std::vector<double>* x) {
  // Checks (nlopt issues #28, #552, #625): finite, bounds, constraints.
  for (double& v : *x) {
    if (!std::isfinite(v)) return "non-finite solution";
    if (v < -umax - 1e-9 || v > umax + 1e-9) return "solution outside the rudder bounds";
    v = std::clamp(v, -umax, umax);
  }
  for (std::size_t k = 0; k < x->size(); ++k) {
    const double du = (*x)[k] - (k == 0 ? p.delta_prev : (*x)[k - 1]);
    if (std::abs(du) > p.max_step + kConstraintTol_rad) return "rudder-rate constraint violated";
  }
  return nullptr;
}

}  // namespace

double mpc_objective(const DiscreteNomoto& m, const MpcConfig& c, const NomotoVector& x0, double delta_prev,
                     const double* u, int n, double* grad, std::vector<NomotoVector>& xs) {
  xs.resize(static_cast<std::size_t>(n) + 1);
  xs[0] = x0;
  double j = 0.0;
  for (int k = 0; k < n; ++k) {
    xs[k + 1] = m.a * xs[k] + m.b * u[k];
    const NomotoVector& x = xs[k + 1];
    const double r = m.c_r.dot(x);
    const double du = u[k] - (k == 0 ? delta_prev : u[k - 1]);
    j += c.w_heading * x(0) * x(0) + c.w_yaw_rate * r * r + c.w_rudder * u[k] * u[k] +
         c.w_rudder_rate * du * du;
  }
  if (grad != nullptr) {
    // Adjoint sweep: lambda_k = d(stage k)/dx_k + A^T lambda_{k+1}; dJ/du_{k-1} = B^T lambda_k + ...
    NomotoVector lambda = NomotoVector::Zero(x0.size());
    for (int k = n; k >= 1; --k) {
      const NomotoVector& x = xs[k];
      const NomotoVector next = m.a.transpose() * lambda;
      lambda = 2.0 * c.w_yaw_rate * m.c_r.dot(x) * m.c_r.transpose();
      lambda(0) += 2.0 * c.w_heading * x(0);
      if (k < n) lambda += next;
      grad[k - 1] = m.b.dot(lambda) + 2.0 * c.w_rudder * u[k - 1];
    }
    for (int k = 0; k < n; ++k) {
      const double du = u[k] - (k == 0 ? delta_prev : u[k - 1]);
      grad[k] += 2.0 * c.w_rudder_rate * du;
      if (k > 0) grad[k - 1] -= 2.0 * c.w_rudder_rate * du;
    }
  }
  return j;
}

MpcHeadingController::MpcHeadingController(const MpcConfig& cfg, const RudderLimits& limits)
    : cfg_(cfg), lim_(limits) {
  auto need = [](bool ok, const char* what) {
    if (!ok) throw std::invalid_argument(std::string("MpcConfig: ") + what);
  };
  need(cfg.horizon_steps >= 2 && cfg.horizon_steps <= 200, "horizon_steps must be in [2, 200]");
  need(std::isfinite(cfg.sample_time_s) && cfg.sample_time_s > 0.0, "sample_time_s must be > 0");
  for (double w : {cfg.w_heading, cfg.w_yaw_rate, cfg.w_rudder, cfg.w_rudder_rate}) {
    need(std::isfinite(w) && w >= 0.0, "weights must be finite and >= 0");
  }
  need(cfg.w_heading > 0.0, "w_heading must be > 0");
  need(cfg.xtol_rel > 0.0 && cfg.ftol_rel > 0.0, "xtol_rel and ftol_rel must be > 0 (SLSQP needs them)");
  need(cfg.max_evaluations > 0, "max_evaluations must be > 0");
  need(cfg.budget_fraction > 0.0 && cfg.budget_fraction <= 1.0, "budget_fraction must be in (0, 1]");
  need(cfg.min_speed_m_s > 0.0 && cfg.length_m > 0.0, "min_speed_m_s and length_m must be > 0");
  need(limits.max_rad > 0.0 && limits.max_rate_rad_s > 0.0, "rudder limits must be > 0");
  validate(cfg.model);
}

void MpcHeadingController::reset(double) { last_.clear(); }

HeadingCommand MpcHeadingController::compute(const HeadingControlInput& in) {
  const double t0 = monotonic_s();
  HeadingCommand out;
  auto refuse = [&](std::string why) {
    out.ok = false;
    out.failure = std::move(why);
    out.solve_time_s = monotonic_s() - t0;
    return out;
  };
  const double budget = in.time_budget_s * cfg_.budget_fraction;
  if (!(budget > 0.0)) return refuse("no time budget left");
  for (double v : {in.heading_rad, in.yaw_rate_rad_s, in.heading_ref_rad, in.rudder_rad, in.speed_m_s}) {
    if (!std::isfinite(v)) return refuse("non-finite input");
  }
  const double umax = lim_.max_rad;
  update_model(in.speed_m_s);
  Problem p;
  p.m = &model_;
  p.cfg = &cfg_;
  p.x0 = model_.initial_state(angle_diff(in.heading_rad, in.heading_ref_rad), in.yaw_rate_rad_s);
  p.delta_prev = std::clamp(in.rudder_rad, -umax, umax);
  p.max_step = lim_.max_rate_rad_s * cfg_.sample_time_s;
  p.throw_inside = fault_ == MpcFault::kObjectiveThrows;

  std::vector<double> x = warm_start(p.delta_prev);
  if (auto why = solve(&p, umax, budget, &x)) return refuse(std::move(*why));
  out.evaluations = p.evaluations;

  if (fault_ == MpcFault::kNanSolution) x[0] = std::nan("");
  if (fault_ == MpcFault::kViolateRate) x[0] = std::clamp(p.delta_prev + 3.0 * p.max_step, -umax, umax);
  if (const char* why = check_solution(p, umax, &x)) return refuse(why);
  last_ = x;
  out.rudder_rad = x[0];
  out.solve_time_s = monotonic_s() - t0;
  return out;
}

void MpcHeadingController::update_model(double speed_m_s) {
  // The matrix exponential is redone only when the speed moved by more than 1 cm/s (K, T ~ U).
  if (!model_valid_ || std::abs(speed_m_s - model_speed_m_s_) > 0.01) {
    model_ = discretise(cfg_.model, cfg_.length_m, speed_m_s, cfg_.sample_time_s, cfg_.min_speed_m_s);
    model_speed_m_s_ = speed_m_s;
    model_valid_ = true;
  }
}

std::vector<double> MpcHeadingController::warm_start(double delta_prev) const {
  // Previous solution shifted by one step (last element repeated), else hold the rudder.
  const int n = cfg_.horizon_steps;
  const double umax = lim_.max_rad;
  std::vector<double> x(static_cast<std::size_t>(n), delta_prev);
  if (static_cast<int>(last_.size()) == n) {
    for (int k = 0; k + 1 < n; ++k) x[k] = last_[k + 1];
    x[n - 1] = last_[n - 1];
  }
  for (double& v : x) v = std::clamp(v, -umax, umax);
  return x;
}

}  // namespace bargepilot::autopilot
