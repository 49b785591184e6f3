// Hydrodynamic derivatives, added masses and resistance computed from main dimensions by a named
// empirical formula set. A vessel file selects one with `derivatives: {method: <name>}`; new sets
// are added to the table in derivative_sets.cpp (one function each) without touching the model.
//
// "autobarge_empirical" is the parameter calculator of the AUTOBargeSim toolbox (commit 775a599),
// transcribed from ../shared/reference/autobarge_vessel.md §2 with the signs the toolbox uses:
//   linear Y'_v, Y'_r, N'_v, N'_r: Kijima et al. 1990 with k = 2d/L;
//   surge and cubic terms: Yoshimura-Masumoto 2012 regression form (no X'_vvvv term);
//   m_x = 0.05 m, m_y and J_z: Zhou et al. 1983-type regressions;
//   R'_0 = C_T S/(L d), C_T = (1 + k) C_F + C_W (ITTC-1957 C_F, Holtrop-Mennen 1 + k with c14 = 1).
// The depth effect (Millward Δk) is NOT part of the set: the model adds it for the actual depth.
// The set is a rough empirical model (../shared/reference/shallow_water.md §1.3): several non-linear terms
// are off by a factor of several for a conventional hull and it is not validated for C_b = 0.94 barges.
#pragma once

#include <string>
#include <vector>

#include "bargepilot/plant/vessel.hpp"

namespace bargepilot::plant {

/// Main dimensions an empirical set may use (SI units).
struct MainDimensions {
  double length_m = 0.0;
  double beam_m = 0.0;
  double draught_m = 0.0;
  double block_coefficient = 0.0;
  double prismatic_coefficient = 0.0;
  double displacement_m3 = 0.0;
  double water_density_kg_m3 = 1000.0;
  double length_of_run_m = 0.0;
  double wetted_surface_m2 = 0.0;
  double reynolds_speed_m_s = 0.0;
  double kinematic_viscosity_m2_s = 1.306e-6;
  double wave_resistance_coefficient = 0.0033;
  double x_g_m = 0.0;
};

/// What a set returns: non-dimensional hull derivatives (deep water), added masses, R'_0 basis.
struct EmpiricalResult {
  HullDerivatives hull;
  double m_x_prime = 0.0;
  double m_y_prime = 0.0;
  double j_z_prime = 0.0;
  double form_factor_k = 0.0;  ///< k of (1 + k)
  double c_f = 0.0;
};

/// Names accepted in `derivatives.method` besides "explicit".
std::vector<std::string> empirical_set_names();

/// Computes the named set. Throws std::invalid_argument for an unknown name.
EmpiricalResult compute_empirical_set(const std::string& name, const MainDimensions& d);

/// ITTC-1957 model-ship correlation line C_F = 0.075 / (log10 Re - 2)².
double ittc57_friction(double reynolds);

/// Denny-Mumford wetted surface estimate S = 1.7 L d + ∇/d (used when a file gives no S).
double mumford_wetted_surface(double length_m, double draught_m, double displacement_m3);

}  // namespace bargepilot::plant
