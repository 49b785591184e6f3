// Unit tests of the MMG force model, the empirical set, the shallow-water factors and the actuator
// solution. Expected figures come from /work/shared/reference (section named at each test).
#include <gtest/gtest.h>
#include <spdlog/sinks/ringbuffer_sink.h>
#include <spdlog/spdlog.h>

#include <cmath>
#include <random>

#include "bargepilot/core/angles.hpp"
#include "bargepilot/plant/derivative_sets.hpp"
#include "bargepilot/plant/manoeuvres.hpp"
#include "bargepilot/plant/mmg_vessel.hpp"
#include "bargepilot/plant/shallow_water.hpp"

namespace bargepilot::plant {
namespace {

const std::string kVessels = std::string(BARGEPILOT_SOURCE_DIR) + "/configs/vessels/";
constexpr double kInf = std::numeric_limits<double>::infinity();

VesselParams kvlcc2() { return load_vessel_file(kVessels + "kvlcc2.yaml"); }
VesselParams barge() { return load_vessel_file(kVessels + "autobarge.yaml"); }

// ../shared/reference/mmg_kvlcc2.md §7: self-propulsion n ≈ 11.85 rps (J_P ≈ 0.276) at 1.179 m/s, R'_0 =
// 0.022, ρ = 1025. The sheet quotes 4 significant figures, so ±0.01 rps.
TEST(MmgModel, Kvlcc2SelfPropulsionPointHasZeroSurgeAcceleration) {
  const MmgModel m(kvlcc2());
  const double rpm = self_propulsion_rpm(m, 1.179);
  EXPECT_NEAR(rpm / 60.0, 11.85, 0.01);
  MmgState s;
  s.u_m_s = 1.179;
  const MmgDerivative d = m.derivative(s, 0.0, rpm, 0.0, 0.0);
  // u̇ L/U² is the non-dimensional surge acceleration; the bisection is converged to ~1e-12.
  EXPECT_NEAR(d.u_dot * 7.0 / (1.179 * 1.179), 0.0, 1e-9);
  EXPECT_EQ(d.v_dot, 0.0);
  EXPECT_EQ(d.r_dot, 0.0);
  const MmgForces f = m.forces(s, 0.0, rpm);
  EXPECT_NEAR(f.advance_ratio, 0.276, 0.002);
}

// ../shared/reference/mmg_kvlcc2.md §8.1: the wake parenthesis bug gives (1 - w_P0)(3 - C2) at β_P = 0; the
// model must give exactly w_P0.
TEST(MmgModel, WakeFractionAtZeroDriftIsStraightRunWake) {
  const MmgModel m(kvlcc2());
  EXPECT_DOUBLE_EQ(m.wake_fraction(0.0), 0.40);
  // Standard-method asymmetry: 1 - w_P grows faster for β_P > 0 (C2 = 1.6) than for β_P < 0 (1.1).
  const double wp_pos = m.wake_fraction(0.3), wp_neg = m.wake_fraction(-0.3);
  EXPECT_NEAR(1.0 - wp_pos, 0.6 * (1.0 + (1.0 - std::exp(-0.6)) * 0.6), 1e-12);
  EXPECT_NEAR(1.0 - wp_neg, 0.6 * (1.0 + (1.0 - std::exp(-0.6)) * 0.1), 1e-12);
}

// ../shared/reference/mmg_kvlcc2.md §5: δ > 0 (starboard) gives r > 0.
TEST(MmgModel, StarboardRudderTurnsToStarboard) {
  MmgVessel v(kvlcc2());
  v.reset({0, 0}, 0.0, 1.179, 711.1);
  v.set_command(deg_to_rad(10.0), 711.1);
  for (int i = 0; i < 100; ++i) v.step(0.05, open_water(), nullptr);
  EXPECT_GT(v.state().r_rad_s, 0.0);
  EXPECT_GT(v.state().psi_rad, 0.0);
  EXPECT_GT(v.state().east_m, 0.0);  // heading north, a starboard turn moves east
  MmgVessel p(kvlcc2());
  p.reset({0, 0}, 0.0, 1.179, 711.1);
  p.set_command(deg_to_rad(-10.0), 711.1);
  for (int i = 0; i < 100; ++i) p.step(0.05, open_water(), nullptr);
  EXPECT_LT(p.state().r_rad_s, 0.0);
}

// ../shared/reference/mmg_kvlcc2.md §8.3: as u -> 0+ with n > 0, u_R -> ε √η κ n D √(8 K_T(0)/π) ≈ 0.3725 n D
// for KVLCC2.
TEST(MmgModel, RudderInflowHasTheCorrectJZeroLimit) {
  const VesselParams v = kvlcc2();
  const MmgModel m(v);
  const double rpm = 600.0, nd = 10.0 * v.propeller.diameter_m;
  const double limit = 1.09 * std::sqrt(0.626) * 0.5 * nd * std::sqrt(8.0 * 0.2931 / kPi);
  EXPECT_NEAR(m.rudder_inflow_u(0.0, rpm, 0.4), limit, 1e-12);
  EXPECT_NEAR(m.rudder_inflow_u(0.0, rpm, 0.4) / nd, 0.3725, 0.0005);
  EXPECT_NEAR(m.rudder_inflow_u(1e-9, rpm, 0.4), limit, 1e-8);  // continuous at J -> 0
  // Propeller stopped: the rudder still sees ε u (1 - w_P) (the toolbox sets u_R = 0 here).
  EXPECT_NEAR(m.rudder_inflow_u(1.0, 0.0, 0.4), 1.09 * 0.6, 1e-12);
  // At an ordinary J the regular form equals the textbook formula of §5.
  const double u = 1.0, wp = 0.4, n = 10.0, D = v.propeller.diameter_m;
  const double J = u * (1 - wp) / (n * D);
  const double kt = kt_polynomial(v.propeller, J);
  const double textbook =
      1.09 * u * (1 - wp) *
      std::sqrt(0.626 * std::pow(1 + 0.5 * (std::sqrt(1 + 8 * kt / (kPi * J * J)) - 1), 2) + 1 - 0.626);
  EXPECT_NEAR(m.rudder_inflow_u(u, 600.0, wp), textbook, 1e-12);
}

// Twin rudders: the port and starboard normal forces are summed (same inflow), so at one state the
// rudder forces of a two-rudder vessel are exactly twice those of the same vessel with one rudder.
TEST(MmgModel, TwinRuddersSumTheirNormalForces) {
  VesselParams two = load_vessel_file(kVessels + "cemt_va.yaml");
  VesselParams one = two;
  one.rudder.count = 1;
  MmgState s;
  s.u_m_s = 3.5;
  s.v_m_s = -0.2;
  s.r_rad_s = 0.01;
  const MmgForces f2 = MmgModel(two).forces(s, 0.3, 250.0);
  const MmgForces f1 = MmgModel(one).forces(s, 0.3, 250.0);
  EXPECT_DOUBLE_EQ(f2.normal_force_n, 2.0 * f1.normal_force_n);
  EXPECT_DOUBLE_EQ(f2.n_r, 2.0 * f1.n_r);
  EXPECT_DOUBLE_EQ(f2.x_h, f1.x_h);
}

// K_T is held at zero beyond its first root (no windmilling drag): a propeller turning slower than
// the flow gives no thrust, and a stopped one none either.
TEST(MmgModel, ThrustIsZeroBeyondTheZeroThrustAdvanceRatio) {
  const VesselParams v = load_vessel_file(kVessels + "cemt_va.yaml");
  // 0.52 - 0.32 J - 0.19 J² = 0 at J = (-0.32 + √(0.32² + 4·0.19·0.52)) / 0.38.
  EXPECT_NEAR(v.propeller.j_zero_thrust, (-0.32 + std::sqrt(0.32 * 0.32 + 4 * 0.19 * 0.52)) / 0.38, 1e-9);
  const MmgModel m(v);
  MmgState s;
  s.u_m_s = 5.0;
  EXPECT_EQ(m.forces(s, 0.0, 30.0).thrust_n, 0.0);  // J = 5·0.615/(0.5·1.75) = 3.5
  EXPECT_EQ(m.forces(s, 0.0, 0.0).thrust_n, 0.0);
  EXPECT_GT(m.forces(s, 0.0, 300.0).thrust_n, 0.0);
}

// Robustness: the right-hand side is finite for any finite input, including rest, astern drift and
// extreme yaw rates (../shared/reference/mmg_kvlcc2.md §8.7 low-speed singularity).
TEST(MmgModel, DerivativeIsFiniteEverywhere) {
  for (const VesselParams& v : {kvlcc2(), barge()}) {
    MmgModel m(v);
    m.set_depth(v.draught_m * 1.3);
    std::mt19937_64 rng(42);
    std::uniform_real_distribution<double> uu(-3, 8), vv(-3, 3), rr(-1, 1), dd(-0.7, 0.7), nn(0, 2000);
    for (int i = 0; i < 20000; ++i) {
      MmgState s;
      s.u_m_s = uu(rng);
      s.v_m_s = vv(rng);
      s.r_rad_s = rr(rng);
      if (i % 10 == 0) s.u_m_s = s.v_m_s = 0.0;
      if (i % 20 == 0) s.r_rad_s = 0.0;
      const MmgDerivative d = m.derivative(s, dd(rng), nn(rng), 0.1, -0.2);
      ASSERT_TRUE(std::isfinite(d.u_dot) && std::isfinite(d.v_dot) && std::isfinite(d.r_dot)) << i;
    }
    MmgState rest;
    const MmgDerivative d0 = m.derivative(rest, 0.0, 0.0, 0.0, 0.0);
    EXPECT_EQ(d0.u_dot, 0.0);  // a ship at rest with the engine stopped feels no force
    EXPECT_EQ(d0.v_dot, 0.0);
    EXPECT_EQ(d0.r_dot, 0.0);
  }
}

// ../shared/reference/autobarge_vessel.md §3: the toolbox's coefficients for the default barge. The sheet
// gives 9-10 significant figures; tolerance 1e-6 relative covers rounding of the printed values.
TEST(EmpiricalSet, ReproducesTheToolboxCoefficientTable) {
  const VesselParams v = barge();
  const double q2 = 0.5 * 1000.0 * 38.5 * 38.5 * 2.8, q4 = q2 * 38.5 * 38.5;
  auto rel = [](double a, double b) { return std::abs(a - b) / std::abs(b); };
  EXPECT_LT(rel(v.mass.m_y_kg / q2, 0.2365557536), 1e-6);
  EXPECT_LT(rel(v.mass.m_x_kg / q2, 0.0121677951), 1e-6);
  EXPECT_LT(rel(v.mass.j_z_kg_m2 / q4, 0.01480127847), 1e-6);
  EXPECT_LT(rel(v.mass.i_zg_kg_m2, 48140581.9), 1e-6);
  EXPECT_LT(rel(v.hull.x_vv, -0.03820649351), 1e-6);
  EXPECT_LT(rel(v.hull.x_rr, -0.00248038961), 1e-6);
  EXPECT_LT(rel(v.hull.x_vr, -0.08105523409), 1e-6);
  EXPECT_LT(rel(v.hull.y_v, -0.4010976475), 1e-6);
  EXPECT_LT(rel(v.hull.y_r, 0.07057564513), 1e-6);
  EXPECT_LT(rel(v.hull.y_vvv, -1.89039604), 1e-6);
  EXPECT_LT(rel(v.hull.y_vrr, -0.2289306931), 1e-6);
  EXPECT_LT(rel(v.hull.n_v, -0.1454545455), 1e-6);
  EXPECT_LT(rel(v.hull.n_r, -0.05738842975), 1e-6);
  EXPECT_LT(rel(v.hull.n_vvr, -0.568887013), 1e-6);
  EXPECT_LT(rel(v.hull.n_vrr, 0.06369306931), 1e-6);
  EXPECT_LT(rel(v.hull.n_rrr, -0.02517532468), 1e-6);
  EXPECT_LT(rel(v.rudder.f_alpha, 1.7164), 1e-4);  // printed to 5 figures
  EXPECT_NEAR(v.resistance.c_f, 0.002027334391, 1e-11);
}

// ../shared/reference/autobarge_vessel.md §3 "R'_0 against water depth" (Millward Δk): the effective R'_0 of
// the model.
TEST(ShallowWater, MillwardResistanceMatchesTheToolboxTable) {
  VesselParams v = barge();
  v.shallow_water.derivatives = ShallowDerivativeSet::kNone;
  MmgModel m(v);
  const std::pair<double, double> table[] = {{3.5, 0.02666897}, {4.0, 0.02601507},  {5.0, 0.02520782},
                                             {6.0, 0.02474337}, {10.0, 0.02400617}, {100.0, 0.02349241}};
  for (const auto& [h, r0] : table) {
    m.set_depth(h);
    EXPECT_NEAR(m.coefficients().hull.r0, r0, 2e-8) << "h = " << h;
  }
  m.set_depth(kInf);
  EXPECT_NEAR(m.coefficients().hull.r0, 0.02349241 - 0.001374 * 0.002027334391 * 386.2 / (38.5 * 2.8), 2e-8);
}

// ../shared/reference/shallow_water.md §2 reference values for KVLCC2 L7 (printed to 3 decimals: tolerance
// 0.0015).
TEST(ShallowWater, SetAFactorsMatchTheKvlcc2ReferenceTable) {
  struct Row {
    double h_t, f_yv, f_nv, yv, yr, nr, nvvr, nvrr, wp0, tp, gam;
  };
  const Row rows[] = {{3.0, 1.074, 1.136, 1.104, 0.879, 0.922, 1.002, 0.580, 0.431, 0.212, 1.017},
                      {2.0, 1.259, 1.390, 1.359, 0.964, 0.976, 0.831, 0.515, 0.461, 0.203, 1.401},
                      {1.5, 1.840, 2.119, 2.005, 1.165, 1.187, 0.769, 1.275, 0.498, 0.192, 1.670},
                      {1.2, 3.735, 4.426, 4.133, 1.497, 1.902, 0.984, 3.411, 0.542, 0.179, 1.293}};
  for (const Row& r : rows) {
    const ShallowFactors f = kijima_taimuri_factors_raw(r.h_t, 7.0, 1.27, 0.46, 0.81);
    const double tol = 0.0015;
    EXPECT_NEAR(f.f_yv, r.f_yv, tol) << r.h_t;
    EXPECT_NEAR(f.f_nv, r.f_nv, tol) << r.h_t;
    EXPECT_NEAR(f.y_v, r.yv, tol) << r.h_t;
    EXPECT_NEAR(f.y_r, r.yr, tol) << r.h_t;
    EXPECT_NEAR(f.n_r, r.nr, tol) << r.h_t;
    EXPECT_NEAR(f.n_vvr, r.nvvr, tol) << r.h_t;
    EXPECT_NEAR(f.n_vrr, r.nvrr, tol) << r.h_t;
    EXPECT_NEAR(0.40 * f.w_p0, r.wp0, tol) << r.h_t;
    EXPECT_NEAR(1.0 - 0.78 * f.one_minus_t_p, r.tp, tol) << r.h_t;
    EXPECT_NEAR(f.gamma_r, r.gam, tol) << r.h_t;
  }
}

// ../shared/reference/shallow_water.md §2 barge values at h/T = 1.786 (two sign/size failures) and the clamp
// that must catch them; §5.3 deep-water limit.
TEST(ShallowWater, ImpossibleBargeFactorsAreClampedAndReported) {
  const VesselParams v = barge();
  const ShallowFactors raw = kijima_taimuri_factors_raw(5.0 / 2.8, 38.5, 5.05, 2.8, 0.94);
  EXPECT_NEAR(raw.n_vvr, -4.07, 0.01);
  EXPECT_NEAR(raw.n_vrr, 8.95, 0.01);
  EXPECT_NEAR(raw.one_minus_t_p, 0.364, 0.001);
  EXPECT_NEAR(raw.y_r, 1.881, 0.001);
  ClampMask mask = 0;
  const ShallowFactors f = kijima_taimuri_factors(5.0 / 2.8, v, mask);
  EXPECT_NE(mask, 0u);
  EXPECT_GT(f.n_vvr, 0.0);  // no derivative changes sign
  EXPECT_LE(f.n_vrr, 6.0);
  EXPECT_GE(f.one_minus_t_p, 0.7);
  EXPECT_DOUBLE_EQ(f.y_r, raw.y_r);  // in range: untouched
  const std::string text = describe_clamps(mask);
  EXPECT_NE(text.find("N'_vvr"), std::string::npos);
  EXPECT_NE(text.find("1-t_P"), std::string::npos);

  const ShallowFactors deep = kijima_taimuri_factors_raw(1e5, 38.5, 5.05, 2.8, 0.94);
  // Set A tends to 1 linearly in T/h (§5.3); at h/T = 1e5 every factor is within 1e-3 of its limit
  // (1 - t_P has a constant 1/250 term: its limit is 1 + 0.004·poly).
  for (double x : {deep.f_yv, deep.f_nr, deep.f_yr, deep.f_nv, deep.g_nr, deep.y_v, deep.y_r, deep.n_r,
                   deep.n_vvr, deep.n_vrr, deep.w_p0, deep.gamma_r}) {
    EXPECT_NEAR(x, 1.0, 1e-3);
  }
}

// The clamp is reported once per model, not once per step or per depth change.
TEST(ShallowWater, ClampWarningIsIssuedOnce) {
  auto sink = std::make_shared<spdlog::sinks::ringbuffer_sink_mt>(64);
  auto previous = spdlog::default_logger();
  spdlog::set_default_logger(std::make_shared<spdlog::logger>("capture", sink));
  {
    MmgModel m(barge());
    for (int i = 0; i < 200; ++i) m.set_depth(4.0 + 0.01 * i);  // h/T 1.43 ... 2.14, clamps throughout
    MmgVessel v(barge());
    const ConstantDepthWater water(5.0);
    for (int i = 0; i < 100; ++i) v.step(0.1, water, nullptr);
  }
  spdlog::set_default_logger(previous);
  const auto lines = sink->last_formatted();
  ASSERT_EQ(lines.size(), 2u);  // one per model instance
  EXPECT_NE(lines[0].find("clamped"), std::string::npos);
  EXPECT_NE(lines[0].find("N'_vvr"), std::string::npos);
}

// The closed-form actuator solution against a fine explicit integration of δ̇ = clamp((c - δ)/T, ±rate).
TEST(Actuators, ClosedFormRateLimitedLagMatchesFineIntegration) {
  for (double tau : {0.0, 0.5, 3.0}) {
    const double x0 = -0.2, target = 0.6, rate = 0.087;
    double x = x0;
    const double h = 1e-5;
    for (int k = 1; k <= 1'500'000; ++k) {
      const double want = tau > 0 ? (target - x) / tau : (target - x) / h;
      x += h * std::clamp(want, -rate, rate);
      if (k % 100'000 == 0) {
        EXPECT_NEAR(rate_limited_lag(x0, target, rate, tau, k * h), x, 2e-5)
            << "tau " << tau << " t " << k * h;
      }
    }
  }
  EXPECT_DOUBLE_EQ(rate_limited_lag(0.1, 0.1, 1.0, 0.0, 5.0), 0.1);
  EXPECT_DOUBLE_EQ(rate_limited_lag(0.0, -1.0, 0.1, 0.0, 2.0), -0.2);
}

TEST(Actuators, CommandsOutsideTheLimitsAreClampedAndReported) {
  MmgVessel v(barge());
  CommandClamps c = v.set_command(deg_to_rad(50.0), 600.0);
  EXPECT_TRUE(c.rudder);
  EXPECT_TRUE(c.rpm);
  EXPECT_DOUBLE_EQ(v.rudder_command_rad(), deg_to_rad(35.0));
  EXPECT_DOUBLE_EQ(v.rpm_command(), 480.0);
  c = v.set_command(std::nan(""), 200.0);
  EXPECT_TRUE(c.rudder);  // rejected, previous command holds
  EXPECT_FALSE(c.rpm);
  EXPECT_DOUBLE_EQ(v.rudder_command_rad(), deg_to_rad(35.0));
  // The rudder moves at 5 deg/s (../shared/reference/autobarge_vessel.md §1): after 2 s it is at 10 deg.
  v.reset({0, 0}, 0.0, 3.0, 250.0);
  v.set_command(deg_to_rad(35.0), 250.0);
  for (int i = 0; i < 40; ++i) v.step(0.05, open_water(), nullptr);
  EXPECT_NEAR(rad_to_deg(v.rudder_rad()), 10.0, 1e-9);
}

}  // namespace
}  // namespace bargepilot::plant
