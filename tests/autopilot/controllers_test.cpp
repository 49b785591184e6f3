#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <memory>

#include "bargepilot/autopilot/mpc_controller.hpp"
#include "bargepilot/autopilot/nomoto.hpp"
#include "bargepilot/autopilot/pid_controller.hpp"
#include "bargepilot/core/angles.hpp"

namespace bargepilot::autopilot {
namespace {

const RudderLimits kLim{deg_to_rad(35.0), deg_to_rad(5.0)};

TEST(Pid, UsesTheWrappedHeadingError) {
  PidConfig c;
  c.ki = 0.0;
  c.kd = 0.0;
  PidHeadingController pid(c, kLim);
  pid.reset(0.0);
  HeadingControlInput in;
  in.heading_rad = deg_to_rad(175);
  in.heading_ref_rad = deg_to_rad(-175);  // 10 deg to starboard across the seam, not 350 to port
  in.dt_s = 100.0;                        // long period: no slew limit in this check
  const HeadingCommand cmd = pid.compute(in);
  EXPECT_NEAR(cmd.rudder_rad, c.kp * deg_to_rad(10), 1e-12);
}

TEST(Pid, SlewLimitsTheCommandAndSaturates) {
  PidHeadingController pid(PidConfig{}, kLim);
  pid.reset(0.0);
  HeadingControlInput in;
  in.heading_ref_rad = deg_to_rad(90);
  in.dt_s = 0.1;
  double last = 0.0;
  for (int i = 0; i < 200; ++i) {
    const double cmd = pid.compute(in).rudder_rad;
    EXPECT_LE(std::abs(cmd - last), deg_to_rad(5.0) * 0.1 + 1e-12);
    last = cmd;
  }
  EXPECT_NEAR(last, deg_to_rad(35.0), 1e-12);
}

TEST(Pid, AntiWindupFreezesTheIntegratorInSaturation) {
  PidConfig c;
  c.ki = 0.05;
  c.max_integral_rad = 1.0;  // large clamp, so only conditional integration can stop the windup
  PidHeadingController pid(c, kLim);
  pid.reset(deg_to_rad(35.0));
  HeadingControlInput in;
  in.heading_ref_rad = deg_to_rad(90);  // kp * 1.57 >> 35 deg: saturated the whole time
  in.dt_s = 0.1;
  for (int i = 0; i < 1000; ++i) pid.compute(in);
  EXPECT_DOUBLE_EQ(pid.integral(), 0.0);
  // The integral clamp: |ki I| <= max_integral_rad when integrating freely.
  PidConfig c2;
  c2.kp = 0.0;
  c2.kd = 0.0;
  c2.ki = 0.1;
  c2.max_integral_rad = deg_to_rad(2.0);
  PidHeadingController p2(c2, kLim);
  HeadingControlInput small;
  small.heading_ref_rad = deg_to_rad(1.0);
  small.dt_s = 0.1;
  for (int i = 0; i < 5000; ++i) p2.compute(small);
  EXPECT_NEAR(c2.ki * p2.integral(), deg_to_rad(2.0), 1e-12);
}

TEST(Nomoto, ExactDiscretisationMatchesTheAnalyticStepResponse) {
  NomotoIndices n;  // K' 1.24, T' 0.53 (../shared/reference/autobarge_vessel.md §3)
  const double L = 38.5, U = 3.0, dt = 1.0;
  const DiscreteNomoto d = discretise(n, L, U, dt);
  const double k = 1.24 * U / L, t = 0.53 * L / U;
  NomotoVector x = d.initial_state(0.0, 0.0);
  const double delta = 0.1;
  for (int i = 0; i < 30; ++i) x = d.a * x + d.b * delta;
  const double tt = 30.0;
  // r(t) = K delta (1 - e^{-t/T}); psi(t) = K delta (t - T (1 - e^{-t/T})).
  EXPECT_NEAR(x(1), k * delta * (1 - std::exp(-tt / t)), 1e-12);
  EXPECT_NEAR(x(0), k * delta * (tt - t * (1 - std::exp(-tt / t))), 1e-10);
}

TEST(Mpc, AdjointGradientMatchesFiniteDifferences) {
  for (int order : {1, 2}) {
    NomotoIndices n;
    n.order = order;
    n.t1_prime = 0.6;
    n.t2_prime = 0.1;
    n.t3_prime = 0.05;
    MpcConfig c;
    c.model = n;
    const DiscreteNomoto d = discretise(n, 38.5, 3.0, c.sample_time_s);
    const NomotoVector x0 = d.initial_state(0.4, 0.01);
    std::vector<double> u(20), g(20);
    for (int i = 0; i < 20; ++i) u[i] = 0.3 * std::sin(0.7 * i);
    std::vector<NomotoVector> xs;
    mpc_objective(d, c, x0, 0.05, u.data(), 20, g.data(), xs);
    for (int i = 0; i < 20; ++i) {
      const double h = 1e-6;
      std::vector<double> up = u, um = u;
      up[i] += h;
      um[i] -= h;
      const double fd = (mpc_objective(d, c, x0, 0.05, up.data(), 20, nullptr, xs) -
                         mpc_objective(d, c, x0, 0.05, um.data(), 20, nullptr, xs)) /
                        (2 * h);
      // Central differences of a quadratic are exact up to round-off (~1e-10 relative here).
      EXPECT_NEAR(g[i], fd, 1e-6 * std::max(1.0, std::abs(fd))) << "order " << order << " i " << i;
    }
  }
}

// Closed loop on the same first-order Nomoto model the MPC predicts with (servo: 5 deg/s).
struct StepResult {
  double overshoot_deg = 0.0;
  double settle_s = -1.0;  // last time |e| > 2 deg
  double max_rudder_rate_deg_s = 0.0;
  bool all_ok = true;
};

StepResult nomoto_step(HeadingController& ctl, double step_deg) {
  const double L = 38.5, U = 3.0, dt = 0.1;
  const double k = 1.24 * U / L, t = 0.53 * L / U;
  double psi = 0.0, r = 0.0, rudder = 0.0;
  const double ref = deg_to_rad(step_deg);
  StepResult res;
  ctl.reset(0.0);
  for (int i = 0; i < 3000; ++i) {
    HeadingControlInput in;
    in.heading_rad = psi;
    in.yaw_rate_rad_s = r;
    in.heading_ref_rad = ref;
    in.rudder_rad = rudder;
    in.speed_m_s = U;
    in.dt_s = dt;
    in.time_budget_s = 0.05;
    const HeadingCommand cmd = ctl.compute(in);
    res.all_ok = res.all_ok && cmd.ok;
    const double prev = rudder;
    rudder += std::clamp(cmd.rudder_rad - rudder, -deg_to_rad(5.0) * dt, deg_to_rad(5.0) * dt);
    res.max_rudder_rate_deg_s = std::max(res.max_rudder_rate_deg_s, rad_to_deg(std::abs(rudder - prev) / dt));
    const double e = std::exp(-dt / t);
    psi += dt * r;
    r = e * r + (1 - e) * k * rudder;
    res.overshoot_deg = std::max(res.overshoot_deg, rad_to_deg(psi - ref));
    if (std::abs(psi - ref) > deg_to_rad(2.0)) res.settle_s = (i + 1) * dt;
  }
  return res;
}

TEST(Mpc, PlannedSequenceRespectsRudderAndRateLimits) {
  MpcConfig c;
  MpcHeadingController mpc(c, kLim);
  HeadingControlInput in;
  in.heading_ref_rad = deg_to_rad(60);
  in.speed_m_s = 3.0;
  in.time_budget_s = 0.05;
  const HeadingCommand cmd = mpc.compute(in);
  ASSERT_TRUE(cmd.ok) << cmd.failure;
  const std::vector<double>& u = mpc.last_solution();
  ASSERT_EQ(u.size(), 20u);
  double prev = 0.0;
  for (double v : u) {
    EXPECT_LE(std::abs(v), deg_to_rad(35.0) + 1e-12);
    EXPECT_LE(std::abs(v - prev), deg_to_rad(5.0) * c.sample_time_s + 1e-6);
    prev = v;
  }
  // A 60 deg error asks for full rate from the first sample.
  EXPECT_NEAR(u[0], deg_to_rad(5.0), 1e-4);
}

TEST(Mpc, SettlesAStepOnItsOwnModel) {
  MpcConfig c;
  c.w_yaw_rate = 50.0;  // configs/autopilot.yaml
  c.w_rudder = 0.01;
  c.w_rudder_rate = 0.1;
  MpcHeadingController mpc(c, kLim);
  const StepResult r = nomoto_step(mpc, 30.0);
  EXPECT_TRUE(r.all_ok);
  EXPECT_LT(r.overshoot_deg, 3.0);
  EXPECT_GT(r.settle_s, 0.0);
  EXPECT_LT(r.settle_s, 120.0);
}

TEST(Mpc, FaultsAreRefusedNotUsed) {
  for (MpcFault f : {MpcFault::kNanSolution, MpcFault::kObjectiveThrows, MpcFault::kViolateRate}) {
    MpcHeadingController mpc(MpcConfig{}, kLim);
    mpc.inject_fault(f);
    HeadingControlInput in;
    in.heading_ref_rad = 0.5;
    in.speed_m_s = 3.0;
    const HeadingCommand cmd = mpc.compute(in);
    EXPECT_FALSE(cmd.ok) << static_cast<int>(f);
    EXPECT_FALSE(cmd.failure.empty());
  }
  MpcHeadingController mpc(MpcConfig{}, kLim);
  HeadingControlInput in;
  in.time_budget_s = 0.0;
  EXPECT_FALSE(mpc.compute(in).ok);
  in.time_budget_s = 0.05;
  in.heading_rad = std::nan("");
  EXPECT_FALSE(mpc.compute(in).ok);
}

TEST(Mpc, RejectsConfigWithoutTolerances) {
  MpcConfig c;
  c.xtol_rel = 0.0;
  EXPECT_THROW(MpcHeadingController(c, kLim), std::invalid_argument);
  c = MpcConfig{};
  c.model.k_prime = -1.0;
  EXPECT_THROW(MpcHeadingController(c, kLim), std::invalid_argument);
}

}  // namespace
}  // namespace bargepilot::autopilot
