// The autopilot's open-loop trials (manoeuvre_trial.hpp) on the MMG barge, against the in-process
// standard manoeuvres of the plant library (plant/manoeuvres.hpp) that follow the same definitions.
// The only difference is where the rudder is switched: the in-process zig-zag re-integrates the
// step to switch at the interpolated crossing; the autopilot switches at its first cycle (10 Hz)
// after the crossing, as a trials autopilot on a ship does. The tolerances below follow from that
// delay of at most one period (0.1 s).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <limits>

#include "bargepilot/autopilot/autopilot.hpp"
#include "bargepilot/core/angles.hpp"
#include "bargepilot/core/config.hpp"
#include "bargepilot/identification/plant_vessel_model.hpp"
#include "bargepilot/plant/manoeuvres.hpp"
#include "bargepilot/plant/mmg_vessel.hpp"
#include "plant_measurement.hpp"

namespace bargepilot::autopilot {

using identification::identify_vessel_file;

namespace {

const std::string kVesselFile = std::string(BARGEPILOT_SOURCE_DIR) + "/configs/vessels/autobarge.yaml";
constexpr double kDeep = std::numeric_limits<double>::infinity();

struct TrialRun {
  std::vector<plant::TrajectorySample> trajectory;  ///< from the first execute, one per plant step
  std::vector<double> executes_s;                   ///< rudder command sign changes
  double approach_speed_m_s = 0.0;
  bool done = false;
  std::string last_mode;
};

// Plant at dt = 0.05 s (the scenario default), autopilot at 10 Hz, deep water; the autopilot sees
// the true state. Starts from the steady straight run at `speed` (the plant's self-propulsion rpm),
// which is also what a scenario's plant starts from.
TrialRun run_trial(const ManoeuvreConfig& m, double speed_m_s, double depth_m) {
  const plant::VesselParams p = plant::load_vessel_file(kVesselFile);
  plant::MmgVessel ves(p);
  ves.model().set_depth(depth_m);
  const ConstantDepthWater water(depth_m);
  const double rpm0 = plant::self_propulsion_rpm(ves.model(), speed_m_s);
  ves.reset({0.0, 0.0}, 0.0, speed_m_s, rpm0);
  ves.set_command(0.0, rpm0);
  AutopilotConfig cfg;
  cfg.colav_enabled = false;
  cfg.manoeuvre = m;
  Autopilot ap(cfg, identify_vessel_file(kVesselFile, depth_m), open_water());

  TrialRun run;
  const double dt = 0.05;
  double dpsi = 0.0, last_psi = 0.0, last_cmd = 0.0, t_exec = -1.0;
  for (int k = 0; k < 40000 && !run.done; ++k) {
    const double t = k * dt;
    const plant::MmgState& s = ves.state();
    if (k % 2 == 0) {
      const OwnState o = testing::measure_own_state(ves, static_cast<Micros>(std::llround(t * 1e6)));
      EXPECT_TRUE(ap.on_own_state(o, o.utime));
      const CycleOutput out = ap.cycle(o.utime);
      run.last_mode = std::string(to_string(out.mode));
      run.done = to_string(out.mode) == "manoeuvre_done";
      if (out.rudder_rad != 0.0 && (last_cmd == 0.0 || out.rudder_rad * last_cmd < 0.0) && !run.done) {
        if (t_exec < 0.0) {
          t_exec = t;
          last_psi = s.psi_rad;
          run.approach_speed_m_s = out.speed_ref_m_s;
        }
        run.executes_s.push_back(t - t_exec);
      }
      if (out.rudder_rad != 0.0) last_cmd = out.rudder_rad;
      ves.set_command(out.rudder_rad, out.propeller_rpm);
    }
    if (t_exec >= 0.0) {
      dpsi += angle_diff(s.psi_rad, last_psi);
      last_psi = s.psi_rad;
      run.trajectory.push_back({t - t_exec, s.north_m, s.east_m, s.psi_rad, dpsi, s.u_m_s, s.v_m_s, s.r_rad_s,
                                ves.rudder_rad(), ves.rpm()});
    }
    ves.step(dt, water, nullptr);
  }
  return run;
}

ManoeuvreConfig zigzag(double deg) {
  ManoeuvreConfig m;
  m.kind = ManoeuvreConfig::Kind::kZigzag;
  m.rudder_rad = deg_to_rad(deg);
  m.heading_change_rad = deg_to_rad(std::abs(deg));
  return m;
}

TEST(ManoeuvreTrial, ZigzagThroughTheAutopilotMatchesTheInProcessZigzag) {
  const plant::VesselParams p = plant::load_vessel_file(kVesselFile);
  for (double deg : {10.0, -20.0}) {
    const double speed = p.service_speed_m_s;
    const TrialRun run = run_trial(zigzag(deg), speed, kDeep);
    ASSERT_TRUE(run.done) << "last mode " << run.last_mode;
    // Four rudder commands (the 5th execute ends the trial: "manoeuvre_done", rudder midships).
    ASSERT_EQ(run.executes_s.size(), 4u);
    const plant::ZigzagResult z = plant::zigzag_metrics(run.trajectory, run.executes_s,
                                                        deg_to_rad(std::abs(deg)), deg > 0 ? 1.0 : -1.0);
    ASSERT_TRUE(z.completed);

    plant::ManoeuvreOptions o;
    o.rudder_rad = deg_to_rad(deg);
    o.heading_change_rad = deg_to_rad(std::abs(deg));
    o.approach_speed_m_s = speed;
    o.depth_m = kDeep;
    const plant::ZigzagResult ref = plant::run_zigzag(p, o);
    ASSERT_TRUE(ref.completed);
    // The trial's approach speed comes from the autopilot's identified speed-rpm table, the
    // reference's from the exact self-propulsion point: within the table's 0.01 m/s.
    EXPECT_NEAR(run.approach_speed_m_s, speed, 1e-9);
    // A switch up to 0.1 s late lets the heading run on by r·0.1 s (r <= ~3 deg/s for this barge at
    // the switch) before the rudder even starts to move: <= 0.3 deg more overshoot per execute, and
    // the later executes inherit the shift. 0.6 deg covers two.
    std::printf(
        "zig-zag %+.0f: OS1 %.3f vs %.3f, OS2 %.3f vs %.3f, t_2nd %.3f vs %.3f s, period %.2f vs %.2f s\n",
        deg, z.overshoot1_deg, ref.overshoot1_deg, z.overshoot2_deg, ref.overshoot2_deg,
        z.initial_turning_time_s, ref.initial_turning_time_s, z.period_s, ref.period_s);
    EXPECT_NEAR(z.overshoot1_deg, ref.overshoot1_deg, 0.6) << deg;
    EXPECT_NEAR(z.overshoot2_deg, ref.overshoot2_deg, 0.6) << deg;
    EXPECT_GE(z.overshoot1_deg, ref.overshoot1_deg - 0.05) << "a late switch cannot shrink the overshoot";
    // Executes are up to one period late each; the 2nd execute's time within 0.1 s + a step.
    EXPECT_NEAR(z.initial_turning_time_s, ref.initial_turning_time_s, 0.15) << deg;
    EXPECT_NEAR(z.period_s, ref.period_s, 0.03 * ref.period_s) << deg;
  }
}

TEST(ManoeuvreTrial, TurningCircleThroughTheAutopilotMatchesTheInProcessTurn) {
  const plant::VesselParams p = plant::load_vessel_file(kVesselFile);
  ManoeuvreConfig m;
  m.kind = ManoeuvreConfig::Kind::kTurningCircle;
  m.rudder_rad = deg_to_rad(-35.0);
  const TrialRun run = run_trial(m, p.service_speed_m_s, kDeep);
  ASSERT_TRUE(run.done) << "last mode " << run.last_mode;
  const plant::TurningResult r = plant::turning_metrics(run.trajectory, run.approach_speed_m_s);
  ASSERT_TRUE(r.completed);
  EXPECT_GE(std::abs(run.trajectory.back().heading_change_rad), plant::kTurningCircleEndRad);

  plant::ManoeuvreOptions o;
  o.rudder_rad = deg_to_rad(-35.0);
  o.approach_speed_m_s = p.service_speed_m_s;
  o.depth_m = kDeep;
  const plant::TurningResult ref = plant::run_turning(p, o);
  // The execute lands on the same plant step in both (t = 0 of the trial), so only the sampling of
  // the events (linear between 0.05 s steps in both) differs: mm.
  std::printf("turning: advance %.3f vs %.3f m, TD %.3f vs %.3f m, R %.3f vs %.3f m\n", r.advance_m,
              ref.advance_m, r.tactical_diameter_m, ref.tactical_diameter_m, r.steady_turning_radius_m,
              ref.steady_turning_radius_m);
  EXPECT_NEAR(r.advance_m, ref.advance_m, 0.01);
  EXPECT_NEAR(r.tactical_diameter_m, ref.tactical_diameter_m, 0.01);
  EXPECT_NEAR(r.steady_turning_radius_m, ref.steady_turning_radius_m, 0.02 * ref.steady_turning_radius_m);
}

TEST(ManoeuvreTrial, ApproachHoldsTheRudderMidshipsUntilTheExecute) {
  AutopilotConfig cfg;
  cfg.colav_enabled = false;
  cfg.manoeuvre.kind = ManoeuvreConfig::Kind::kTurningCircle;
  cfg.manoeuvre.execute_after_s = 5.0;
  Autopilot ap(cfg, identify_vessel_file(kVesselFile), open_water());
  OwnState o;
  o.stw_m_s = o.sog_m_s = o.u_m_s = 2.0;
  for (int k = 0; k <= 60; ++k) {
    o.utime = k * 100'000;
    ASSERT_TRUE(ap.on_own_state(o, o.utime));
    const CycleOutput out = ap.cycle(o.utime);
    EXPECT_EQ(to_string(out.mode), "manoeuvre");
    EXPECT_EQ(out.controller, "turning_circle");
    if (k < 50) {
      EXPECT_EQ(out.rudder_rad, 0.0) << k;
    } else {
      EXPECT_GT(out.rudder_rad, 0.0) << k;
    }
    EXPECT_GT(out.propeller_rpm, 0.0);
  }
}

// The heading step is closed loop: the configured heading controller steers to the stepped
// reference, and the status names both the trial and the controller.
TEST(ManoeuvreTrial, HeadingStepSteersWithTheConfiguredController) {
  const plant::VesselParams p = plant::load_vessel_file(kVesselFile);
  plant::MmgVessel ves(p);
  const double rpm0 = plant::self_propulsion_rpm(ves.model(), 3.0);
  ves.reset({0.0, 0.0}, 0.0, 3.0, rpm0);
  ves.set_command(0.0, rpm0);
  AutopilotConfig cfg;
  cfg.colav_enabled = false;
  cfg.manoeuvre.kind = ManoeuvreConfig::Kind::kHeadingStep;
  cfg.manoeuvre.heading_change_rad = deg_to_rad(-30.0);
  cfg.manoeuvre.duration_s = 90.0;
  Autopilot ap(cfg, identify_vessel_file(kVesselFile), open_water());
  CycleOutput out;
  for (int k = 0; k < 2000 && to_string(out.mode) != "manoeuvre_done"; ++k) {
    const OwnState o = testing::measure_own_state(ves, static_cast<Micros>(k) * 100'000);
    ASSERT_TRUE(ap.on_own_state(o, o.utime));
    out = ap.cycle(o.utime);
    EXPECT_EQ(out.controller, "heading_step:pid");
    if (k == 0) {
      EXPECT_NEAR(out.heading_ref_rad, deg_to_rad(-30.0), 1e-12);
    }
    ves.set_command(out.rudder_rad, out.propeller_rpm);
    ves.step(0.1, open_water(), nullptr);
  }
  EXPECT_EQ(to_string(out.mode), "manoeuvre_done");
  // 90 s after a 30 deg step the shipped PID has the barge within the 5 % band (1.5 deg).
  EXPECT_NEAR(wrap_pi(ves.state().psi_rad), deg_to_rad(-30.0), deg_to_rad(1.5));
}

TEST(ManoeuvreTrial, ConfigErrorsNameTheKey) {
  auto load = [](const std::string& yaml) {
    const ConfigDocument doc = ConfigDocument::parse(yaml, "trial.yaml");
    AutopilotConfig c = load_autopilot_config(doc.root());
    doc.finish();
    return c;
  };
  EXPECT_EQ(load("manoeuvre: {type: zigzag, rudder_deg: -20}\n").manoeuvre.heading_change_rad,
            deg_to_rad(20.0));
  try {
    load("manoeuvre: {type: zigzag, rudder_deg: 0}\n");
    FAIL() << "a zero rudder was accepted";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("manoeuvre.rudder_deg"), std::string::npos) << e.what();
  }
  EXPECT_EQ(load("manoeuvre: {type: heading_step, heading_change_deg: -30, duration_s: 60}\n").manoeuvre.kind,
            ManoeuvreConfig::Kind::kHeadingStep);
  try {
    load("manoeuvre: {type: heading_step}\n");
    FAIL() << "a heading step without a step was accepted";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("manoeuvre.heading_change_deg"), std::string::npos) << e.what();
  }
  try {
    load("manoeuvre: {type: spiral}\n");
    FAIL() << "an unknown trial was accepted";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("manoeuvre.type"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace bargepilot::autopilot
