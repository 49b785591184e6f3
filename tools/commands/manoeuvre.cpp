// `bargepilot manoeuvre turning|zigzag|straight --vessel FILE [...]`: the standard manoeuvres of the
// plant library (../shared/reference/imo_manoeuvring.md §4) with the IMO MSC.137(76) criteria. Degrees on the
// command line, radians inside. With --json the output is one JSON object; without, a table. Exit code 2 when
// an evaluated IMO criterion fails.
#include <fmt/format.h>

#include <cmath>
#include <fstream>
#include <iostream>
#include <limits>
#include <memory>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string>

#include "bargepilot/core/angles.hpp"
#include "bargepilot/core/log.hpp"
#include "bargepilot/plant/manoeuvres.hpp"
#include "command.hpp"

namespace bargepilot::tools {
namespace {

using plant::ImoCheck;

struct ManoeuvreArgs {
  std::string kind;
  std::string vessel;
  double rudder_deg = std::numeric_limits<double>::quiet_NaN();
  double heading_deg = std::numeric_limits<double>::quiet_NaN();
  double rpm = std::numeric_limits<double>::quiet_NaN();
  double speed_mps = std::numeric_limits<double>::quiet_NaN();
  double depth_m = std::numeric_limits<double>::infinity();
  double dt_s = 0.05;
  bool json = false;
  bool from_rest = false;
  std::string csv;
};

nlohmann::json num(double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr); }

std::string fmt_num(double v, int prec = 2) {
  return std::isfinite(v) ? fmt::format("{:.{}f}", v, prec) : "n/a";
}

void write_csv(const std::string& path, const std::vector<plant::TrajectorySample>& tr) {
  std::ofstream out(path);
  if (!out) throw std::runtime_error(fmt::format("cannot write CSV file '{}'", path));
  out << "t_s,north_m,east_m,heading_deg,heading_change_deg,u_m_s,v_m_s,r_deg_s,rudder_deg,rpm\n";
  for (const auto& s : tr) {
    out << fmt::format("{:.3f},{:.4f},{:.4f},{:.4f},{:.4f},{:.5f},{:.5f},{:.5f},{:.4f},{:.2f}\n", s.t_s,
                       s.north_m, s.east_m, rad_to_deg(s.heading_rad), rad_to_deg(s.heading_change_rad),
                       s.u_m_s, s.v_m_s, rad_to_deg(s.r_rad_s), rad_to_deg(s.rudder_rad), s.rpm);
  }
  if (!out) throw std::runtime_error(fmt::format("error writing CSV file '{}'", path));
}

nlohmann::json imo_json(const std::vector<ImoCheck>& checks) {
  nlohmann::json a = nlohmann::json::array();
  for (const auto& c : checks) {
    a.push_back({{"criterion", c.criterion},
                 {"value", num(c.value)},
                 {"limit", c.limit},
                 {"unit", c.unit},
                 {"pass", c.pass}});
  }
  return a;
}

void print_imo(const std::vector<ImoCheck>& checks) {
  if (checks.empty()) {
    std::cout << "IMO MSC.137(76): no criterion applies to this manoeuvre\n";
    return;
  }
  std::cout << "IMO MSC.137(76) criteria:\n";
  for (const auto& c : checks) {
    std::cout << fmt::format("  {:<62} {:>8} {:<3} limit {:>6.2f}  {}\n", c.criterion, fmt_num(c.value),
                             c.unit, c.limit, c.pass ? "PASS" : "FAIL");
  }
}

std::string depth_text(double depth_m) {
  return std::isfinite(depth_m) ? fmt::format("{:g} m", depth_m) : "deep";
}

void print_turning(const plant::VesselParams& v, const plant::TurningResult& r, double depth_m) {
  const double L = r.length_m;
  std::cout << fmt::format(
      "Turning circle: {}, rudder {:.1f} deg, {:.1f} rpm, approach {:.3f} m/s, depth {}\n", v.name,
      r.rudder_deg, r.rpm, r.approach_speed_mps, depth_text(depth_m));
  std::cout << fmt::format("  {:<26} {:>10} m {:>8} L\n", "advance", fmt_num(r.advance_m),
                           fmt_num(r.advance_m / L, 3));
  std::cout << fmt::format("  {:<26} {:>10} m {:>8} L\n", "transfer", fmt_num(r.transfer_m),
                           fmt_num(r.transfer_m / L, 3));
  std::cout << fmt::format("  {:<26} {:>10} m {:>8} L\n", "tactical diameter", fmt_num(r.tactical_diameter_m),
                           fmt_num(r.tactical_diameter_m / L, 3));
  std::cout << fmt::format("  {:<26} {:>10} m {:>8} L\n", "steady turning radius",
                           fmt_num(r.steady_turning_radius_m), fmt_num(r.steady_turning_radius_m / L, 3));
  std::cout << fmt::format("  {:<26} {:>10} m/s (ratio {})\n", "steady speed", fmt_num(r.steady_speed_mps, 3),
                           fmt_num(r.speed_loss_ratio, 3));
  std::cout << fmt::format("  {:<26} {:>10} deg\n", "steady drift angle", fmt_num(r.steady_drift_deg, 1));
  std::cout << fmt::format("  {:<26} {:>10} s / {} s\n", "time to 90 / 180 deg", fmt_num(r.time_to_90_s, 1),
                           fmt_num(r.time_to_180_s, 1));
  if (!r.completed) std::cout << "  the heading never changed by 180 deg: turn not completed\n";
}

// The turning circle; fills its figures into j, returns the IMO checks.
std::vector<ImoCheck> turning(const ManoeuvreArgs& a, const plant::VesselParams& v, plant::ManoeuvreOptions o,
                              nlohmann::json& j, std::vector<plant::TrajectorySample>& trajectory) {
  o.rudder_rad = deg_to_rad(std::isfinite(a.rudder_deg) ? a.rudder_deg : 35.0);
  const plant::TurningResult r = plant::run_turning(v, o);
  std::vector<ImoCheck> checks = plant::imo_turning_checks(v, r);
  trajectory = r.trajectory;
  j["advance_m"] = num(r.advance_m);
  j["transfer_m"] = num(r.transfer_m);
  j["tactical_diameter_m"] = num(r.tactical_diameter_m);
  j["steady_turning_radius_m"] = num(r.steady_turning_radius_m);
  j["length_m"] = r.length_m;
  j["approach_speed_mps"] = num(r.approach_speed_mps);
  j["speed_loss_ratio"] = num(r.speed_loss_ratio);
  j["rpm"] = num(r.rpm);
  j["rudder_deg"] = r.rudder_deg;
  j["steady_speed_mps"] = num(r.steady_speed_mps);
  j["steady_drift_deg"] = num(r.steady_drift_deg);
  j["time_to_90_s"] = num(r.time_to_90_s);
  j["time_to_180_s"] = num(r.time_to_180_s);
  j["completed"] = r.completed;
  j["grounded"] = r.grounded;
  if (!a.json) print_turning(v, r, a.depth_m);
  return checks;
}

void print_zigzag(const plant::VesselParams& v, const plant::ZigzagResult& z, double depth_m) {
  std::cout << fmt::format("Zig-zag {:g}/{:g}: {}, {:.1f} rpm, approach {:.3f} m/s, depth {}\n", z.rudder_deg,
                           z.heading_deg, v.name, z.rpm, z.approach_speed_mps, depth_text(depth_m));
  std::cout << fmt::format("  {:<32} {:>8} deg\n", "first overshoot", fmt_num(z.overshoot1_deg));
  std::cout << fmt::format("  {:<32} {:>8} deg\n", "second overshoot", fmt_num(z.overshoot2_deg));
  std::cout << fmt::format("  {:<32} {:>8} s ({} L travelled)\n", "initial turning time",
                           fmt_num(z.initial_turning_time_s, 1),
                           fmt_num(z.initial_turning_distance_m / z.length_m, 3));
  std::cout << fmt::format("  {:<32} {:>8} s\n", "period (2nd to 4th execute)", fmt_num(z.period_s, 1));
  if (!z.completed) std::cout << "  the zig-zag did not reach its second overshoot in the time limit\n";
}

// The zig-zag; fills its figures into j, returns the IMO checks.
std::vector<ImoCheck> zigzag(const ManoeuvreArgs& a, const plant::VesselParams& v, plant::ManoeuvreOptions o,
                             nlohmann::json& j, std::vector<plant::TrajectorySample>& trajectory) {
  const double rd = std::isfinite(a.rudder_deg) ? a.rudder_deg : 10.0;
  o.rudder_rad = deg_to_rad(rd);
  o.heading_change_rad = deg_to_rad(std::isfinite(a.heading_deg) ? a.heading_deg : std::abs(rd));
  const plant::ZigzagResult z = plant::run_zigzag(v, o);
  std::vector<ImoCheck> checks = plant::imo_zigzag_checks(v, z);
  trajectory = z.trajectory;
  j["overshoot1_deg"] = num(z.overshoot1_deg);
  j["overshoot2_deg"] = num(z.overshoot2_deg);
  j["initial_turning_time_s"] = num(z.initial_turning_time_s);
  j["period_s"] = num(z.period_s);
  j["initial_turning_distance_m"] = num(z.initial_turning_distance_m);
  j["length_m"] = z.length_m;
  j["approach_speed_mps"] = num(z.approach_speed_mps);
  j["rpm"] = num(z.rpm);
  j["rudder_deg"] = z.rudder_deg;
  j["heading_deg"] = z.heading_deg;
  j["execute_times_s"] = z.execute_times_s;
  j["completed"] = z.completed;
  j["grounded"] = z.grounded;
  if (!a.json) print_zigzag(v, z, a.depth_m);
  return checks;
}

void print_straight(const plant::VesselParams& v, const plant::StraightResult& s, double depth_m) {
  std::cout << fmt::format("Straight run: {}, {:.1f} rpm, from {:.3f} m/s, depth {}\n", v.name, s.rpm,
                           s.initial_speed_mps, depth_text(depth_m));
  std::cout << fmt::format("  {:<30} {:>8} m/s ({} km/h)\n", "steady speed", fmt_num(s.steady_speed_mps, 3),
                           fmt_num(s.steady_speed_mps * 3.6, 2));
  std::cout << fmt::format("  {:<30} {:>8} s\n", "time to 95 % of the change",
                           fmt_num(s.time_to_95_percent_s, 1));
  std::cout << fmt::format("  {:<30} {:>8} m in {:.1f} s\n", "distance run", fmt_num(s.distance_m, 1),
                           s.time_s);
  if (!s.completed) std::cout << "  no steady state within the time limit\n";
}

// The straight run (no IMO criterion); fills its figures into j.
void straight(const ManoeuvreArgs& a, const plant::VesselParams& v, plant::ManoeuvreOptions o,
              nlohmann::json& j, std::vector<plant::TrajectorySample>& trajectory) {
  o.start_from_rest = !std::isfinite(a.speed_mps);
  if (std::isfinite(a.speed_mps) && !std::isfinite(a.rpm)) {
    // "from the given speed to steady state at the given rpm": without --rpm hold that speed's rpm.
    o.start_from_rest = false;
  }
  const plant::StraightResult s = plant::run_straight(v, o);
  trajectory = s.trajectory;
  j["steady_speed_mps"] = num(s.steady_speed_mps);
  j["rpm"] = s.rpm;
  j["initial_speed_mps"] = s.initial_speed_mps;
  j["time_to_95_percent_s"] = num(s.time_to_95_percent_s);
  j["distance_m"] = s.distance_m;
  j["time_s"] = s.time_s;
  j["length_m"] = s.length_m;
  j["completed"] = s.completed;
  if (!a.json) print_straight(v, s, a.depth_m);
}

void run(const ManoeuvreArgs& a, int& exit_code) {
  // Warnings (e.g. clamped shallow-water factors) must not mix into the JSON on stdout: if nobody
  // has set up logging yet, send it to stderr.
  if (spdlog::default_logger()->name().empty()) setup_logging("bargepilot", "warn");
  const plant::VesselParams v = plant::load_vessel_file(a.vessel);
  if (!(a.dt_s > 0.0) || a.dt_s > 1.0) {
    throw std::invalid_argument(fmt::format("--dt {:g} must be in (0, 1] s", a.dt_s));
  }
  if (!(a.depth_m > v.draught_m)) {
    throw std::invalid_argument(fmt::format("--depth-m {:g} is not deeper than the draught {:g} m (grounded)",
                                            a.depth_m, v.draught_m));
  }
  plant::ManoeuvreOptions o;
  o.rpm = a.rpm;
  o.approach_speed_m_s = a.speed_mps;
  o.depth_m = a.depth_m;
  o.dt_s = a.dt_s;
  o.record_trajectory = !a.csv.empty();
  std::vector<ImoCheck> checks;
  nlohmann::json j;
  j["manoeuvre"] = a.kind;
  j["vessel"] = v.name;
  j["depth_m"] = num(a.depth_m);
  j["dt_s"] = a.dt_s;
  std::vector<plant::TrajectorySample> trajectory;

  if (a.kind == "turning") {
    checks = turning(a, v, o, j, trajectory);
  } else if (a.kind == "zigzag") {
    checks = zigzag(a, v, o, j, trajectory);
  } else {
    straight(a, v, o, j, trajectory);
  }
  bool all_pass = true;
  for (const auto& c : checks) all_pass = all_pass && c.pass;
  j["imo"] = imo_json(checks);
  j["imo_pass"] = all_pass;
  if (a.json) {
    std::cout << j.dump(2) << "\n";
  } else {
    print_imo(checks);
  }
  if (!a.csv.empty()) write_csv(a.csv, trajectory);
  if (!all_pass) exit_code = 2;
}

void register_manoeuvre(CLI::App& app, int& exit_code) {
  auto args = std::make_shared<ManoeuvreArgs>();
  CLI::App* cmd =
      app.add_subcommand("manoeuvre", "standard manoeuvres (turning, zig-zag, straight) with IMO criteria");
  cmd->add_option("kind", args->kind, "turning | zigzag | straight")
      ->required()
      ->check(CLI::IsMember({"turning", "zigzag", "straight"}));
  cmd->add_option("--vessel", args->vessel, "vessel file (configs/vessels/*.yaml)")->required();
  cmd->add_option("--rudder-deg", args->rudder_deg, "rudder angle, + starboard (turning 35, zigzag 10)");
  cmd->add_option("--heading-deg", args->heading_deg, "zig-zag heading change (default |rudder|)");
  cmd->add_option("--rpm", args->rpm,
                  "propeller speed held constant (default: self-propulsion at the speed)");
  cmd->add_option("--speed-mps", args->speed_mps,
                  "approach speed through the water (default: service speed)");
  cmd->add_option("--depth-m", args->depth_m, "water depth (default: deep)");
  cmd->add_option("--dt", args->dt_s, "RK4 step [s]")->capture_default_str();
  cmd->add_flag("--json", args->json, "one JSON object on stdout");
  cmd->add_option("--csv", args->csv, "write the trajectory to this CSV file");
  cmd->callback([args, &exit_code]() { run(*args, exit_code); });
}

}  // namespace

BARGEPILOT_REGISTER_COMMAND(register_manoeuvre);

}  // namespace bargepilot::tools
