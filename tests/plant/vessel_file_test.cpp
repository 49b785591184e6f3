// Vessel files: the shipped ones load, and every invalid variant gets its own clear error naming the
// file, the key path and the value.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cstring>
#include <fstream>
#include <sstream>

#include "bargepilot/core/config.hpp"
#include "bargepilot/plant/vessel.hpp"

namespace bargepilot::plant {
namespace {

using ::testing::HasSubstr;

const std::string kVessels = std::string(BARGEPILOT_SOURCE_DIR) + "/configs/vessels/";

std::string read(const std::string& path) {
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

VesselParams parse(const std::string& text) {
  const ConfigDocument doc = ConfigDocument::parse(text, "bad_vessel.yaml");
  VesselParams v = load_vessel(doc.root());
  doc.finish();
  return v;
}

TEST(VesselFiles, ShippedFilesLoad) {
  for (const char* f : {"kvlcc2.yaml", "autobarge.yaml", "cemt_va.yaml"}) {
    const VesselParams v = load_vessel_file(kVessels + f);
    EXPECT_GT(v.mass.mass_kg, 0.0) << f;
    EXPECT_GT(v.propeller.j_zero_thrust, 0.5) << f;
  }
  const VesselParams va = load_vessel_file(kVessels + "cemt_va.yaml");
  EXPECT_EQ(va.rudder.count, 2);
  EXPECT_TRUE(va.propeller.ducted);
  EXPECT_EQ(va.derivative_method, "autobarge_empirical");
}

struct BadCase {
  const char* name;
  const char* from;  // text replaced in kvlcc2.yaml (must occur)
  const char* to;
  const char* expected;
};

class BadVesselFile : public ::testing::TestWithParam<BadCase> {};

TEST_P(BadVesselFile, GetsItsOwnClearError) {
  const BadCase& c = GetParam();
  std::string text = read(kVessels + "kvlcc2.yaml");
  const auto pos = text.find(c.from);
  ASSERT_NE(pos, std::string::npos) << c.name << ": fixture text not found";
  text.replace(pos, std::strlen(c.from), c.to);
  try {
    parse(text);
    FAIL() << c.name << ": no error";
  } catch (const ConfigError& e) {
    EXPECT_THAT(e.what(), HasSubstr("bad_vessel.yaml")) << c.name;
    EXPECT_THAT(e.what(), HasSubstr(c.expected)) << c.name;
  }
}

INSTANTIATE_TEST_SUITE_P(
    Table, BadVesselFile,
    ::testing::Values(
        BadCase{"missing length", "  length_pp_m: 7.00\n", "", "main.length_pp_m: required key is missing"},
        BadCase{"negative beam", "beam_m: 1.27", "beam_m: -1.27", "main.beam_m: value -1.27 is out of range"},
        BadCase{"beam above length", "beam_m: 1.27", "beam_m: 8",
                "main.beam_m: value 8 is not less than length_pp_m 7"},
        BadCase{"draught above beam", "draught_m: 0.46 ", "draught_m: 1.3 ",
                "main.draught_m: value 1.3 is not less than beam_m"},
        BadCase{"block coefficient above 1", "block_coefficient: 0.810", "block_coefficient: 1.2",
                "main.block_coefficient: value 1.2 is out of range [0.3, 1]"},
        BadCase{"displacement inconsistent", "displacement_m3: 3.27", "displacement_m3: 1.5",
                "implies C_b = 0.3"},
        BadCase{"NaN draught", "draught_m: 0.46 ", "draught_m: .nan ",
                "main.draught_m: value .nan is not finite"},
        BadCase{"text for number", "x_g_m: 0.25", "x_g_m: forward",
                "main.x_g_m: expected a number, found 'forward'"},
        BadCase{"unknown method", "method: explicit", "method: magic",
                "derivatives.method: value 'magic' is not one of"},
        BadCase{"unstable Y'_v", "y_v: -0.315", "y_v: 0.315", "derivatives.y_v: value 0.315 is out of range"},
        BadCase{"unstable N'_r", "n_r: -0.049", "n_r: 0.049", "derivatives.n_r: value 0.049 is out of range"},
        BadCase{"missing added mass", "  added_mass: {m_x: 0.022, m_y: 0.223, j_z: 0.011}", "",
                "derivatives.added_mass: required key is missing"},
        BadCase{"propeller larger than draught", "diameter_m: 0.216", "diameter_m: 0.6",
                "propeller.diameter_m: value 0.6 does not fit under draught_m 0.46"},
        BadCase{"wake fraction 0.9", "wake_fraction: 0.40", "wake_fraction: 0.9",
                "propeller.wake_fraction: value 0.9 is out of range [0, 0.8]"},
        BadCase{"negative bollard thrust", "[0.2931, -0.2753, -0.1385]", "[-0.2931, -0.2753, -0.1385]",
                "propeller.kt_coefficients: K_T(0) = -0.2931 must be positive"},
        BadCase{"too many K_T terms", "[0.2931, -0.2753, -0.1385]", "[0.2931, -0.2753, -0.1385, 0, 0, 0, 0]",
                "propeller.kt_coefficients: needs 1 to 6 coefficients, found 7"},
        BadCase{"K_T zero at tiny J", "[0.2931, -0.2753, -0.1385]", "[0.2931, -3.0]",
                "propeller.kt_coefficients: K_T falls to zero already at J = 0.098"},
        BadCase{"three rudders", "count: 1", "count: 3", "rudder.count: value 3 is out of range [1, 2]"},
        BadCase{"huge rudder", "area_m2: 0.0539", "area_m2: 0.5",
                "rudder.area_m2: total rudder area 0.5 m^2 exceeds 10 %"},
        BadCase{"chord and area", "area_m2: 0.0539", "area_m2: 0.0539\n  chord_m: 0.156",
                "either chord_m or area_m2"},
        BadCase{"zero rudder rate", "rudder_rate_deg_s: 15.68", "rudder_rate_deg_s: 0",
                "actuators.rudder_rate_deg_s: value 0 is out of range [0.1, 100] deg/s"},
        BadCase{"rpm range inverted", "rpm_min: 0", "rpm_min: 2000",
                "actuators.rpm_max: value 1500 is not above rpm_min 2000"},
        BadCase{"unknown shallow set", "derivatives: kijima_taimuri", "derivatives: tang",
                "shallow_water.derivatives: value 'tang' is not one of"},
        BadCase{"typo key", "kappa: 0.50", "kapa: 0.50", "rudder.kappa: required key is missing"},
        BadCase{"unknown extra key", "  t_r: 0.387", "  t_r: 0.387\n  t_rr: 0.1", "unknown key rudder.t_rr"}),
    [](const auto& param_info) {
      std::string n = param_info.param.name;
      for (char& ch : n)
        if (!std::isalnum(static_cast<unsigned char>(ch))) ch = '_';
      return n;
    });

}  // namespace
}  // namespace bargepilot::plant
