// Standard manoeuvres: KVLCC2 against the MMG standard-method predictions, the AUTOBargeSim barge,
// shallow-water trends, grounding and the numerics (dt convergence, decay, determinism).
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>

#include "bargepilot/core/angles.hpp"
#include "bargepilot/plant/manoeuvres.hpp"

namespace bargepilot::plant {
namespace {

const std::string kVessels = std::string(BARGEPILOT_SOURCE_DIR) + "/configs/vessels/";

VesselParams kvlcc2() { return load_vessel_file(kVessels + "kvlcc2.yaml"); }
VesselParams barge() { return load_vessel_file(kVessels + "autobarge.yaml"); }

ManoeuvreOptions turning(double rudder_deg) {
  ManoeuvreOptions o;
  o.rudder_rad = deg_to_rad(rudder_deg);
  return o;
}

ManoeuvreOptions zigzag(double deg) {
  ManoeuvreOptions o;
  o.rudder_rad = deg_to_rad(deg);
  o.heading_change_rad = deg_to_rad(std::abs(deg));
  return o;
}

// KVLCC2 L7, standard condition of ../shared/reference/mmg_kvlcc2.md §7 (deep water, U0 = 1.179 m/s at the
// self- propulsion n, rudder 15.68 °/s, k_zz = 0.25 L). Expected: the MMG standard-method prediction of
// Yasukawa & Yoshimura 2015 (J. Mar. Sci. Technol. 20:37-52) for this ship and coefficient set, about
// 3.1 L advance and 3.2-3.3 L tactical diameter, close to the SIMMAN free-running tests. The reference
// sheets do not print these figures; they are the approximate published values as known to the
// author, so the tolerance is ±0.3 L (≈ 10 %, also the spread between the public implementations,
// which differ in k2, x'_P and the wake model, ../shared/reference/mmg_kvlcc2.md §6.4). Tighten it against
// the paper's table when it is at hand.
TEST(Kvlcc2, TurningCircle35DegMatchesTheStandardMethod) {
  const VesselParams v = kvlcc2();
  const TurningResult r = run_turning(v, turning(35.0));
  ASSERT_TRUE(r.completed);
  EXPECT_NEAR(r.approach_speed_mps, 1.179, 1e-12);
  EXPECT_NEAR(r.rpm / 60.0, 11.85, 0.01);
  EXPECT_NEAR(r.advance_m / v.length_m, 3.1, 0.3);
  EXPECT_NEAR(r.tactical_diameter_m / v.length_m, 3.25, 0.3);
  // The ship must turn "inside" its tactical diameter in the steady turn and lose speed.
  EXPECT_LT(r.steady_turning_radius_m * 2.0, r.tactical_diameter_m);
  EXPECT_GT(r.speed_loss_ratio, 0.25);
  EXPECT_LT(r.speed_loss_ratio, 0.6);
  EXPECT_GT(r.steady_drift_deg, 10.0);  // β > 0 in a starboard turn (../shared/reference/mmg_kvlcc2.md §1)
  // IMO criteria (advance <= 4.5 L, TD <= 5 L) hold comfortably for this ship.
  for (const ImoCheck& c : imo_turning_checks(v, r)) EXPECT_TRUE(c.pass) << c.criterion;
}

// Port and starboard turns differ only through γ_R± and C2± (../shared/reference/imo_manoeuvring.md §4.8);
// for KVLCC2 the difference in advance and tactical diameter is a few percent.
TEST(Kvlcc2, PortAndStarboardTurnsAreNearlySymmetric) {
  const VesselParams v = kvlcc2();
  const TurningResult s = run_turning(v, turning(35.0));
  const TurningResult p = run_turning(v, turning(-35.0));
  ASSERT_TRUE(s.completed && p.completed);
  EXPECT_NEAR(p.advance_m / s.advance_m, 1.0, 0.03);
  EXPECT_NEAR(p.tactical_diameter_m / s.tactical_diameter_m, 1.0, 0.03);
  EXPECT_NEAR(p.steady_drift_deg, -s.steady_drift_deg, 1.0);
  // Not bit-identical: the asymmetric coefficients must actually act.
  EXPECT_NE(p.advance_m, s.advance_m);
}

// Zig-zags. The standard-method predictions for KVLCC2 are first overshoots of roughly 5-8° (10/10)
// and 10-14° (20/20), second overshoots of roughly 9-20° (10/10) and 12-16° (20/20), starboard- and
// port-first differing by a few degrees (approximate published values, not in the reference sheets;
// bands widened by ±2°). The IMO criteria at full-scale L/V ≈ 40 s are 20°/40° (10/10), 25° (20/20).
TEST(Kvlcc2, ZigZag10And20MatchTheStandardMethod) {
  const VesselParams v = kvlcc2();
  for (double side : {1.0, -1.0}) {
    const ZigzagResult z10 = run_zigzag(v, zigzag(10.0 * side));
    ASSERT_TRUE(z10.completed);
    EXPECT_GT(z10.overshoot1_deg, 3.0);
    EXPECT_LT(z10.overshoot1_deg, 10.0);
    EXPECT_GT(z10.overshoot2_deg, 7.0);
    EXPECT_LT(z10.overshoot2_deg, 22.0);
    const ZigzagResult z20 = run_zigzag(v, zigzag(20.0 * side));
    ASSERT_TRUE(z20.completed);
    EXPECT_GT(z20.overshoot1_deg, 8.0);
    EXPECT_LT(z20.overshoot1_deg, 16.0);
    EXPECT_GT(z20.overshoot2_deg, 10.0);
    EXPECT_LT(z20.overshoot2_deg, 18.0);
    EXPECT_GT(z20.overshoot1_deg, z10.overshoot1_deg);  // larger helm, larger overshoot
    EXPECT_NEAR(imo_length_over_speed_s(v, z10.approach_speed_mps), 40.2,
                0.2);  // ../shared/reference/imo_manoeuvring.md §2
    for (const ImoCheck& c : imo_zigzag_checks(v, z10)) EXPECT_TRUE(c.pass) << c.criterion;
    for (const ImoCheck& c : imo_zigzag_checks(v, z20)) EXPECT_TRUE(c.pass) << c.criterion;
    // Period and initial turning time are positive and ordered.
    EXPECT_GT(z10.period_s, 2.0 * z10.initial_turning_time_s);
  }
}

// Steady straight-run speed of the barge against the closed-form equilibrium
// (1 - t_P) ρ (k0 n²D⁴ + k1 n D³ a u + k2 D² a² u²) = ½ ρ L d R'_0 u², a = 1 - w_P0, with the
// effective (depth-corrected) coefficients of the model: the integrated run must settle on the
// algebraic root to 1e-4 relative (the steady-state detector stops at |u̇|L/U² < 1e-6).
TEST(Barge, StraightRunSpeedAt250And340Rpm) {
  const VesselParams v = barge();
  for (double depth : {5.0, std::numeric_limits<double>::infinity()}) {
    MmgModel m(v);
    m.set_depth(depth);
    const EffectiveCoefficients& c = m.coefficients();
    double prev = 0.0;
    for (double rpm : {250.0, 340.0}) {
      const double n = rpm / 60.0, D = 1.2, a = 1.0 - c.w_p0, tp = 1.0 - c.t_p;
      const double A = tp * -0.5 * D * D * a * a - 0.5 * 38.5 * 2.8 * c.hull.r0;
      const double B = tp * -0.3 * n * D * D * D * a;
      const double C = tp * 0.6 * n * n * D * D * D * D;
      const double u_exact = (-B - std::sqrt(B * B - 4 * A * C)) / (2 * A);
      ManoeuvreOptions o;
      o.rpm = rpm;
      o.depth_m = depth;
      o.start_from_rest = true;
      o.dt_s = 0.1;
      const StraightResult s = run_straight(v, o);
      ASSERT_TRUE(s.completed) << rpm;
      EXPECT_NEAR(s.steady_speed_mps / u_exact, 1.0, 1e-4) << "rpm " << rpm << " depth " << depth;
      EXPECT_GT(s.steady_speed_mps, prev);
      prev = s.steady_speed_mps;
      // Plausibility: an inland barge of this size runs at 2.5-4.5 m/s (9-16 km/h) at these rpm.
      EXPECT_GT(s.steady_speed_mps, 2.3);
      EXPECT_LT(s.steady_speed_mps, 4.6);
    }
  }
}

// The barge's 35° turning circle in the toolbox's 5 m water (h/T = 1.79), IMO criteria evaluated. The
// empirical set is only indicative for this hull (../shared/reference/shallow_water.md §1.3, §5), so the
// checks are physical: it completes the turn, the IMO turning criteria are computed for it (a very full barge
// with a rudder of 1/12 L d turns tightly: both pass), and shallow water widens the turn.
TEST(Barge, TurningCircle35DegIn5mWater) {
  const VesselParams v = barge();
  ManoeuvreOptions o = turning(35.0);
  o.rpm = 250.0;
  o.depth_m = 5.0;
  o.dt_s = 0.1;  // dt U/L = 0.007 <= 0.01 (../shared/reference/mmg_kvlcc2.md §9)
  const TurningResult r = run_turning(v, o);
  ASSERT_TRUE(r.completed);
  EXPECT_FALSE(r.grounded);
  const auto checks = imo_turning_checks(v, r);
  ASSERT_EQ(checks.size(), 2u);
  for (const ImoCheck& c : checks) {
    EXPECT_TRUE(std::isfinite(c.value));
    EXPECT_TRUE(c.pass) << c.criterion << " " << c.value;
  }
  EXPECT_GT(r.advance_m / v.length_m, 1.5);
  EXPECT_GT(r.tactical_diameter_m, r.transfer_m * 1.5);
  o.depth_m = std::numeric_limits<double>::infinity();
  const TurningResult deep = run_turning(v, o);
  EXPECT_GT(r.tactical_diameter_m / deep.tactical_diameter_m, 1.0);
}

// ../shared/reference/shallow_water.md §5.1: test monotonic growth of the turning diameter only in the very
// shallow band h/T = 1.5 -> 1.2; at the same rpm the resistance rises and the straight-run speed falls.
TEST(ShallowWater, TacticalDiameterGrowsAndSpeedFallsTowardsHOverT12) {
  const VesselParams v = kvlcc2();
  double prev_td = 0.0, prev_r0 = 0.0, prev_speed = 1e9;
  const double rpm = 711.1;
  for (double ratio : {1.5, 1.4, 1.3, 1.2}) {
    ManoeuvreOptions o = turning(35.0);
    o.depth_m = ratio * v.draught_m;
    o.rpm = rpm;
    const TurningResult r = run_turning(v, o);
    ASSERT_TRUE(r.completed) << ratio;
    EXPECT_GT(r.tactical_diameter_m / r.length_m, prev_td) << "h/T " << ratio;
    prev_td = r.tactical_diameter_m / r.length_m;
    MmgModel m(v);
    m.set_depth(o.depth_m);
    EXPECT_GT(m.coefficients().hull.r0, prev_r0);
    prev_r0 = m.coefficients().hull.r0;
    EXPECT_LT(r.approach_speed_mps, prev_speed);
    prev_speed = r.approach_speed_mps;
  }
  ManoeuvreOptions deep = turning(35.0);
  deep.rpm = rpm;
  const TurningResult d = run_turning(v, deep);
  EXPECT_GT(prev_td, 1.3 * d.tactical_diameter_m / d.length_m);  // strongly shallow at h/T = 1.2
}

// A WaterModel with a shoal: depth 10 m for north < 30 m, 2 m (< T = 2.8 m) beyond.
class Shoal final : public WaterModel {
 public:
  double depth_m(NedPoint p) const override { return p.north_m < 30.0 ? 10.0 : 2.0; }
  bool is_navigable(NedPoint p, double min_depth_m) const override { return depth_m(p) >= min_depth_m; }
};

// h <= T is grounding: flag set, the vessel stops within a plausible distance (friction 0.1 g:
// u²/(2a) ≈ 4.1²/2 ≈ 8.6 m at full speed) and stays stopped with the engine running; no NaN.
TEST(Grounding, DetectedAndStopsTheVessel) {
  const VesselParams v = barge();
  MmgVessel ves(v);
  const Shoal shoal;
  ves.reset({0, 0}, 0.0, 3.5, 340.0);
  ves.set_command(0.0, 340.0);
  bool grounded = false;
  double north_at_grounding = 0.0;
  for (int i = 0; i < 3000; ++i) {
    ves.step(0.1, shoal, nullptr);
    const MmgState& s = ves.state();
    ASSERT_TRUE(std::isfinite(s.u_m_s) && std::isfinite(s.north_m) && std::isfinite(s.r_rad_s)) << i;
    if (ves.grounded() && !grounded) {
      grounded = true;
      north_at_grounding = s.north_m;
    }
  }
  ASSERT_TRUE(grounded);
  EXPECT_TRUE(ves.grounded());
  EXPECT_LT(std::abs(ves.state().u_m_s), 1e-9);
  EXPECT_LT(ves.state().north_m - north_at_grounding, 15.0);
  EXPECT_LT(ves.state().north_m, 50.0);
}

// ../shared/reference/imo_manoeuvring.md §4.7: halving dt must change the advance by less than 0.5 %.
TEST(Numerics, HalvingDtChangesAdvanceByLessThanHalfAPercent) {
  for (const VesselParams& v : {kvlcc2(), barge()}) {
    ManoeuvreOptions o = turning(35.0);
    o.dt_s = v.length_m > 20 ? 0.2 : 0.05;
    const TurningResult a = run_turning(v, o);
    o.dt_s *= 0.5;
    const TurningResult b = run_turning(v, o);
    ASSERT_TRUE(a.completed && b.completed);
    EXPECT_LT(std::abs(a.advance_m / b.advance_m - 1.0), 0.005) << v.name;
    EXPECT_LT(std::abs(a.tactical_diameter_m / b.tactical_diameter_m - 1.0), 0.005) << v.name;
  }
}

// Zero thrust and zero rudder: the ship decays towards rest without reversing or oscillating. With
// quadratic resistance the speed falls like u0/(1 + k u0 t) (k = ½ρLdR'_0/(m + m_x)), i.e. only
// asymptotically; below the low-speed floor U_e the damping is linear and the decay exponential.
// After 6 h the speed must be below 0.5 % of the service speed and the yaw rate negligible.
TEST(Numerics, ZeroThrustAndRudderDecaysToRest) {
  for (const VesselParams& v : {kvlcc2(), barge()}) {
    MmgVessel ves(v);
    ves.reset({0, 0}, 0.3, v.service_speed_m_s, 0.0);
    MmgState s = ves.state();
    s.v_m_s = 0.1 * v.service_speed_m_s;
    s.r_rad_s = 0.01;
    ves.set_state(s);
    ves.set_command(0.0, 0.0);
    double prev_speed = 1e9;
    const double dt = 0.1;
    for (int i = 0; i < static_cast<int>(6 * 3600 / dt); ++i) {
      ves.step(dt, open_water(), nullptr);
      const double speed = std::hypot(ves.state().u_m_s, ves.state().v_m_s);
      ASSERT_TRUE(std::isfinite(speed));
      ASSERT_LE(speed, prev_speed + 1e-12) << i;
      prev_speed = speed;
    }
    EXPECT_GE(ves.state().u_m_s, 0.0);
    EXPECT_LT(prev_speed, 0.005 * v.service_speed_m_s) << v.name;
    EXPECT_LT(std::abs(ves.state().r_rad_s) * v.length_m, 0.005 * v.service_speed_m_s) << v.name;
  }
}

// Deterministic: the same manoeuvre twice gives bit-identical trajectories.
TEST(Numerics, SameRunTwiceIsBitIdentical) {
  ManoeuvreOptions o = zigzag(20.0);
  o.record_trajectory = true;
  const ZigzagResult a = run_zigzag(kvlcc2(), o);
  const ZigzagResult b = run_zigzag(kvlcc2(), o);
  ASSERT_EQ(a.trajectory.size(), b.trajectory.size());
  ASSERT_GT(a.trajectory.size(), 100u);
  EXPECT_EQ(
      std::memcmp(a.trajectory.data(), b.trajectory.data(), a.trajectory.size() * sizeof(TrajectorySample)),
      0);
  EXPECT_EQ(std::memcmp(&a.overshoot1_deg, &b.overshoot1_deg, sizeof(double)), 0);
}

}  // namespace
}  // namespace bargepilot::plant
