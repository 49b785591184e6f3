// The manoeuvre figures recovered from a record (manoeuvre_indices.hpp) against the in-process
// manoeuvre of the plant library: the record is written the way the processes log a trial (own
// states, ACTUATOR_CMD in mode "manoeuvre" with the rudder reversals at the executes, AUTOPILOT_STATUS
// naming the trial with the next execute heading, "manoeuvre_done" at the end) from the in-process
// trajectory, so the same samples reach the same functions and the figures must agree to rounding.
#include <gtest/gtest.h>

#include <cmath>

#include "bargepilot/analysis/performance_indices.hpp"
#include "bargepilot/core/angles.hpp"
#include "bargepilot/plant/manoeuvres.hpp"
#include "bargepilot/plant/vessel.hpp"

namespace bargepilot::analysis {
namespace {

const std::string kVessel = std::string(BARGEPILOT_SOURCE_DIR) + "/configs/vessels/autobarge.yaml";

RunRecord record_of(const std::vector<plant::TrajectorySample>& tr, const std::string& trial,
                    const std::vector<double>& executes, double rudder_rad, double psi_z_rad) {
  RunRecord r;
  const double t_off = 10.0;  // the trial starts 10 s into the record: times must be made relative
  for (const auto& s : tr) {
    OwnShipSample o;
    o.t_s = s.t_s + t_off;
    o.north_m = s.north_m;
    o.east_m = s.east_m;
    o.heading_rad = wrap_pi(s.heading_rad);
    o.course_rad = wrap_pi(s.heading_rad + std::atan2(s.v_m_s, s.u_m_s));
    o.sog_m_s = o.stw_m_s = std::hypot(s.u_m_s, s.v_m_s);
    o.u_m_s = s.u_m_s;
    o.v_m_s = s.v_m_s;
    o.r_rad_s = s.r_rad_s;
    o.rudder_rad = s.rudder_rad;
    o.propeller_rpm = s.rpm;
    r.own.push_back(o);
  }
  // A straight approach before the execute, rudder midships.
  for (int k = 0; k < 10; ++k) {
    OwnShipSample o = r.own.front();
    o.t_s = k;
    o.north_m -= (10 - k) * o.stw_m_s;
    r.own.insert(r.own.begin() + k, o);
  }
  double sign = rudder_rad > 0 ? 1.0 : -1.0;
  const double psi0 = tr.front().heading_rad;
  r.actuator.push_back({5.0, "manoeuvre", 0.0, tr.front().rpm});
  for (std::size_t i = 0; i < executes.size(); ++i) {
    r.actuator.push_back({executes[i] + t_off, "manoeuvre", sign * std::abs(rudder_rad), tr.front().rpm});
    AutopilotSample a;
    a.t_s = executes[i] + t_off;
    a.mode = AutopilotMode::kManoeuvre;
    a.controller = trial;
    a.course_ref_rad = psi0;
    a.heading_ref_rad = trial == "zigzag" ? wrap_pi(psi0 + sign * psi_z_rad) : psi0;
    r.autopilot.push_back(a);
    sign = -sign;
  }
  AutopilotSample done;
  done.t_s = tr.back().t_s + t_off;
  done.mode = AutopilotMode::kManoeuvreDone;
  done.controller = trial;
  r.autopilot.push_back(done);
  r.actuator.push_back({done.t_s, "manoeuvre_done", 0.0, tr.front().rpm});
  return r;
}

TEST(ManoeuvreIndices, ZigzagFromTheRecordEqualsTheInProcessZigzag) {
  const plant::VesselParams v = plant::load_vessel_file(kVessel);
  plant::ManoeuvreOptions o;
  o.rudder_rad = deg_to_rad(-10.0);
  o.heading_change_rad = deg_to_rad(10.0);
  o.approach_speed_m_s = 3.0;
  o.record_trajectory = true;
  const plant::ZigzagResult z = plant::run_zigzag(v, o);
  ASSERT_TRUE(z.completed);
  // The record ends at the 5th execute, as a logged trial does ("manoeuvre_done").
  const std::vector<double> executes(z.execute_times_s.begin(), z.execute_times_s.begin() + 4);
  const RunRecord r = record_of(z.trajectory, "zigzag", executes, o.rudder_rad, o.heading_change_rad);

  IndexOptions io;
  io.imo_vessel = plant::imo_vessel(v);
  const PerformanceIndices x = compute_indices(r, io);
  ASSERT_TRUE(x.manoeuvre.has_value());
  const ManoeuvreIndices& m = *x.manoeuvre;
  EXPECT_EQ(m.type, "zigzag");
  EXPECT_TRUE(m.completed) << testing::PrintToString(m.notes);
  EXPECT_NEAR(m.execute_time_s, 10.0, 1e-12);
  EXPECT_NEAR(m.rudder_deg, -10.0, 1e-12);
  EXPECT_NEAR(m.heading_change_deg, 10.0, 1e-9);
  EXPECT_NEAR(m.approach_speed_m_s, 3.0, 1e-9);
  EXPECT_NEAR(m.overshoot1_deg, z.overshoot1_deg, 1e-9);
  EXPECT_NEAR(m.overshoot2_deg, z.overshoot2_deg, 1e-9);
  EXPECT_NEAR(m.initial_turning_time_s, z.initial_turning_time_s, 1e-9);
  EXPECT_NEAR(m.initial_turning_distance_m, z.initial_turning_distance_m, 1e-6);
  EXPECT_NEAR(m.period_s, z.period_s, 1e-9);
  const auto ref = plant::imo_zigzag_checks(v, z);
  ASSERT_EQ(m.imo.size(), ref.size());
  for (std::size_t i = 0; i < ref.size(); ++i) {
    EXPECT_EQ(m.imo[i].criterion, ref[i].criterion);
    EXPECT_NEAR(m.imo[i].value, ref[i].value, 1e-6) << ref[i].criterion;
    EXPECT_EQ(m.imo[i].pass, ref[i].pass);
  }
  // The trial's window: nothing after "manoeuvre_done" and no path-keeping indices without a route.
  EXPECT_TRUE(std::isnan(x.nominal_distance_m));
}

TEST(ManoeuvreIndices, TurningCircleFromTheRecordEqualsTheInProcessTurn) {
  const plant::VesselParams v = plant::load_vessel_file(kVessel);
  plant::ManoeuvreOptions o;
  o.rudder_rad = deg_to_rad(35.0);
  o.approach_speed_m_s = 3.0;
  o.record_trajectory = true;
  const plant::TurningResult t = plant::run_turning(v, o);
  ASSERT_TRUE(t.completed);
  const RunRecord r = record_of(t.trajectory, "turning_circle", {0.0}, o.rudder_rad, 0.0);
  IndexOptions io;
  io.imo_vessel = plant::imo_vessel(v);
  const auto m = compute_indices(r, io).manoeuvre;
  ASSERT_TRUE(m.has_value());
  EXPECT_TRUE(m->completed);
  EXPECT_NEAR(m->advance_m, t.advance_m, 1e-6);
  EXPECT_NEAR(m->transfer_m, t.transfer_m, 1e-6);
  EXPECT_NEAR(m->tactical_diameter_m, t.tactical_diameter_m, 1e-6);
  EXPECT_NEAR(m->steady_turning_radius_m, t.steady_turning_radius_m, 1e-6);
  EXPECT_NEAR(m->steady_drift_deg, t.steady_drift_deg, 1e-6);
  ASSERT_EQ(m->imo.size(), 2u);  // 35 deg: advance and tactical diameter
  EXPECT_TRUE(m->imo[0].pass && m->imo[1].pass);
}

TEST(ManoeuvreIndices, MissingPiecesAreNotesNotNumbers) {
  RunRecord r;
  // No trial at all: no manoeuvre block.
  EXPECT_FALSE(compute_indices(r).manoeuvre.has_value());
  // A trial status but no rudder command: the block says why it has no figures.
  AutopilotSample a;
  a.t_s = 1.0;
  a.mode = AutopilotMode::kManoeuvre;
  a.controller = "zigzag";
  r.autopilot.push_back(a);
  const auto m = compute_indices(r).manoeuvre;
  ASSERT_TRUE(m.has_value());
  EXPECT_FALSE(m->completed);
  EXPECT_TRUE(std::isnan(m->overshoot1_deg));
  ASSERT_FALSE(m->notes.empty());
  EXPECT_NE(m->notes[0].find("ACTUATOR_CMD"), std::string::npos) << m->notes[0];
  // The IMO criteria need the vessel's particulars, which the caller reads from its vessel file.
  r.actuator.push_back({1.0, "manoeuvre", 0.17, 250.0});
  for (int k = 0; k < 5; ++k) {
    OwnShipSample o;
    o.t_s = 1.0 + k;
    o.north_m = 3.0 * k;
    o.east_m = 0.0;
    o.heading_rad = 0.01 * k;
    r.own.push_back(o);
  }
  a.heading_ref_rad = deg_to_rad(10.0);
  a.course_ref_rad = 0.0;
  r.autopilot[0] = a;
  IndexOptions io;
  const auto without = compute_indices(r, io).manoeuvre;
  ASSERT_TRUE(without.has_value());
  EXPECT_TRUE(without->imo.empty());
  EXPECT_TRUE(std::isnan(without->length_m));
  io.imo_vessel = plant::imo_vessel(plant::load_vessel_file(kVessel));
  const auto with = compute_indices(r, io).manoeuvre;
  ASSERT_TRUE(with.has_value());
  EXPECT_EQ(with->length_m, io.imo_vessel->length_m);
}

}  // namespace
}  // namespace bargepilot::analysis

namespace bargepilot::analysis {
namespace {

// First-order response y = S (1 - exp(-t/T)): rise time 10->90 % = T ln 9, no overshoot, 5 % band
// entered at T ln 20, steady-state error S exp(-t/T) averaged over the last 10 % of the span.
TEST(StepResponse, FirstOrderLagHasTheTextbookFigures) {
  const double T = 8.0, S = deg_to_rad(-30.0), dt = 0.01;
  std::vector<double> t, y;
  for (int k = 0; k <= 20000; ++k) {
    t.push_back(k * dt);
    y.push_back(S * (1.0 - std::exp(-k * dt / T)));
  }
  const StepResponse r = step_response(t, y, S, 0.05 * std::abs(S));
  EXPECT_NEAR(r.rise_time_s, T * std::log(9.0), 1e-6);
  EXPECT_NEAR(r.overshoot, 0.0, 1e-12);
  EXPECT_NEAR(r.settling_time_s, T * std::log(20.0), dt);  // first sample after the band is entered
  EXPECT_NEAR(r.steady_state_error, 0.0, 1e-9);
}

// Underdamped second order, zeta = 0.5, wn = 0.2 rad/s: peak overshoot exp(-zeta pi / sqrt(1 -
// zeta^2)) = 16.3 % of the step (any control text, e.g. Ogata §5-3).
TEST(StepResponse, UnderdampedSecondOrderOvershootIsTheTextbookPeak) {
  const double z = 0.5, wn = 0.2, S = 1.0, dt = 0.001;
  const double wd = wn * std::sqrt(1.0 - z * z), phi = std::acos(z);
  std::vector<double> t, y;
  for (int k = 0; k <= 200000; ++k) {
    const double tk = k * dt;
    t.push_back(tk);
    y.push_back(S * (1.0 - std::exp(-z * wn * tk) / std::sqrt(1.0 - z * z) * std::sin(wd * tk + phi)));
  }
  const StepResponse r = step_response(t, y, S, 0.05);
  EXPECT_NEAR(r.overshoot, std::exp(-z * kPi / std::sqrt(1.0 - z * z)), 1e-6);
  // 5 % settling of the envelope: ~ -ln(0.05 sqrt(1 - zeta^2)) / (zeta wn) = 31.4 s; the response
  // itself leaves the band last a little before the envelope does.
  EXPECT_GT(r.settling_time_s, 20.0);
  EXPECT_LT(r.settling_time_s, 31.5);
  // Not settled: a response that ends outside the band.
  y.back() = 2.0;
  EXPECT_TRUE(std::isnan(step_response(t, y, S, 0.05).settling_time_s));
}

}  // namespace
}  // namespace bargepilot::analysis
