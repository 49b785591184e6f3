// Vessel description for the MMG 3-DOF plant: main particulars, hull derivatives, propeller,
// rudder(s), actuator limits and the shallow-water options, all in SI units and radians.
//
// A VesselParams is complete and validated when it leaves load_vessel(): the derivative method
// (explicit values or a named empirical set, see derivative_sets.hpp) has already been applied, so
// the model never needs to know where a number came from. Non-dimensional quantities follow the
// MMG standard method (Yasukawa & Yoshimura 2015, J. Mar. Sci. Technol. 20:37-52, §2):
// forces by ½ρLdU², moments by ½ρL²dU², masses by ½ρL²d, inertias by ½ρL⁴d, lengths by L.
//
// The vessel file format is documented in docs/plant.md and by configs/vessels/*.yaml; every field
// carries its unit in its name or its comment. load_vessel() rejects physically impossible values
// with a ConfigError naming the file, the key and the value.
#pragma once

#include <array>
#include <string>

namespace bargepilot {
class ConfigNode;
}

namespace bargepilot::plant {

/// Hull-only non-dimensional derivatives (../shared/reference/mmg_kvlcc2.md §3; added mass is NOT folded into
/// X'_vr / Y'_r: the (m+m_y)vr and (m+m_x)ur terms stay on the inertia side).
struct HullDerivatives {
  double r0 = 0.0;  ///< R'_0 deep-water straight-run resistance coefficient
  double x_vv = 0.0, x_vr = 0.0, x_rr = 0.0, x_vvvv = 0.0;
  double y_v = 0.0, y_r = 0.0, y_vvv = 0.0, y_vvr = 0.0, y_vrr = 0.0, y_rrr = 0.0;
  double n_v = 0.0, n_r = 0.0, n_vvv = 0.0, n_vvr = 0.0, n_vrr = 0.0, n_rrr = 0.0;
};

/// Dimensional masses and inertias about the axes of the MMG equations (midship origin).
struct MassProperties {
  double mass_kg = 0.0;     ///< m = ρ∇
  double i_zg_kg_m2 = 0.0;  ///< yaw inertia about the centre of gravity
  double m_x_kg = 0.0;      ///< surge added mass
  double m_y_kg = 0.0;      ///< sway added mass
  double j_z_kg_m2 = 0.0;   ///< added yaw inertia
  double x_g_m = 0.0;       ///< centre of gravity forward of midship
};

/// What the Millward shallow-water resistance increment needs: ΔR'_0 = Δk · C_F · S / (L d).
struct ResistanceBasis {
  double c_f = 0.0;                ///< ITTC-1957 friction coefficient at the reference Reynolds number
  double wetted_surface_m2 = 0.0;  ///< S
};

/// Propeller (single screw, MMG §4). K_T(J) = Σ k_i J^i; a ducted propeller is described by its
/// own (total, propeller + nozzle) K_T polynomial.
struct PropellerParams {
  static constexpr int kMaxKtTerms = 6;
  double diameter_m = 0.0;
  double x_p_prime = 0.0;                ///< x'_P longitudinal position / L (negative aft)
  double t_p = 0.0;                      ///< thrust deduction factor
  double w_p0 = 0.0;                     ///< straight-run effective wake fraction
  double c1 = 2.0;                       ///< wake-change coefficients of the standard method
  double c2_positive = 1.6;              ///< C2 for β_P > 0
  double c2_negative = 1.1;              ///< C2 for β_P <= 0
  std::array<double, kMaxKtTerms> kt{};  ///< k0, k1, ... (unused entries 0)
  int kt_terms = 0;
  bool ducted = false;
  double j_zero_thrust = 0.0;  ///< first J > 0 with K_T(J) = 0 (derived); K_T is held at 0 beyond it
};

/// Rudder(s) (MMG §5). With count = 2 the port and starboard normal forces are summed
/// (identical inflow, as in Dhyani et al. 2025 eq. for X_R, Y_R, N_R).
struct RudderParams {
  int count = 1;
  double area_m2 = 0.0;           ///< A_R of ONE rudder
  double span_m = 0.0;            ///< H_R
  double f_alpha = 0.0;           ///< lift-gradient coefficient
  double epsilon = 0.0;           ///< wake ratio rudder / propeller
  double kappa = 0.0;             ///< propeller-race acceleration factor
  double eta = 0.0;               ///< D_P / H_R (capped at 1: the race cannot cover more than the rudder)
  double gamma_r_negative = 0.0;  ///< flow straightening for β_R < 0
  double gamma_r_positive = 0.0;  ///< flow straightening for β_R > 0
  double l_r_prime = 0.0;
  double t_r = 0.0;
  double a_h = 0.0;
  double x_h_prime = 0.0;
  double x_r_prime = 0.0;
};

/// Steering gear and engine limits (../shared/reference/autobarge_vessel.md §1 for the barge defaults).
struct ActuatorLimits {
  double rudder_max_rad = 0.0;
  double rudder_rate_rad_s = 0.0;
  double rudder_time_constant_s = 0.0;  ///< optional first-order lag (0 = pure rate limit)
  double rpm_min = 0.0;
  double rpm_max = 0.0;
  double rpm_rate_rpm_s = 0.0;
};

enum class ShallowDerivativeSet { kNone, kKijimaTaimuri };

struct ShallowWaterOptions {
  bool millward_resistance = true;  ///< Δk = 0.644 (h/T)^-1.72 on the form factor (Millward 1989)
  ShallowDerivativeSet derivatives = ShallowDerivativeSet::kKijimaTaimuri;
  double min_depth_ratio =
      1.2;  ///< factors are evaluated at max(h/T, this) (../shared/reference/shallow_water.md §5.2)
};

struct VesselParams {
  std::string name;
  std::string source_file;
  std::string derivative_method;  ///< "explicit" or the empirical set name
  double length_m = 0.0;          ///< L_pp
  double beam_m = 0.0;
  double draught_m = 0.0;
  double block_coefficient = 0.0;
  double displacement_m3 = 0.0;
  double water_density_kg_m3 = 1000.0;
  double service_speed_m_s = 0.0;  ///< reference speed (Reynolds number, default approach speed)
  double scale = 1.0;              ///< geometric scale λ (model runs: IMO L/V is √λ·L/V)
  HullDerivatives hull;
  MassProperties mass;
  ResistanceBasis resistance;
  PropellerParams propeller;
  RudderParams rudder;
  ActuatorLimits actuators;
  ShallowWaterOptions shallow_water;
  bool explicit_munk_moment = false;  ///< add (m_x - m_y) u v to N (toolbox compatibility only)
  double grounding_friction = 0.1;    ///< bottom friction coefficient × fraction of weight borne
};

/// Thrust coefficient K_T(J) of the polynomial (no clamping).
double kt_polynomial(const PropellerParams& p, double j);

/// Reads a vessel description from a map (the root of a vessel file). Throws ConfigError.
VesselParams load_vessel(const ConfigNode& node);
/// Loads, validates and finishes (unknown keys rejected) one vessel file.
VesselParams load_vessel_file(const std::string& file);

}  // namespace bargepilot::plant
