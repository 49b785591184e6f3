#include "bargepilot/plant/derivative_sets.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>

namespace bargepilot::plant {

double ittc57_friction(double reynolds) {
  const double lg = std::log10(reynolds) - 2.0;
  return 0.075 / (lg * lg);
}

double mumford_wetted_surface(double length_m, double draught_m, double displacement_m3) {
  return 1.7 * length_m * draught_m + displacement_m3 / draught_m;
}

namespace {

// ../shared/reference/autobarge_vessel.md §2 (AUTOBargeSim ship_params_calculator), formula by formula.
EmpiricalResult autobarge_empirical(const MainDimensions& d) {
  const double L = d.length_m, B = d.beam_m, T = d.draught_m, cb = d.block_coefficient;
  const double m = d.water_density_kg_m3 * d.displacement_m3;
  const double half_rho_l2d = 0.5 * d.water_density_kg_m3 * L * L * T;
  const double half_rho_l4d = half_rho_l2d * L * L;
  const double l_b = L / B, b_l = B / L, d_b = T / B, k = 2.0 * T / L;

  EmpiricalResult out;
  const double jz_root = 0.01 * L * (33.0 - 76.85 * cb * (1.0 - 0.784 * cb) + 3.43 * l_b * (1.0 - 0.63 * cb));
  const double j_z = m * jz_root * jz_root;
  const double m_x = 0.05 * m;
  const double m_y =
      m * (0.882 - 0.54 * cb * (1.0 - 1.6 * d_b) - 0.156 * (1.0 - 0.673 * cb) * l_b +
           0.826 * d_b * l_b * (1.0 - 0.678 * d_b) - 0.638 * cb * l_b * d_b * (1.0 - 0.669 * d_b));
  out.m_x_prime = m_x / half_rho_l2d;
  out.m_y_prime = m_y / half_rho_l2d;
  out.j_z_prime = j_z / half_rho_l4d;
  const double m_prime = m / half_rho_l2d;

  const double re = d.reynolds_speed_m_s * L / d.kinematic_viscosity_m2_s;
  out.c_f = ittc57_friction(re);
  // Holtrop-Mennen 1 + k1 with c14 = 1, in the toolbox's form (k = that expression - 1).
  out.form_factor_k = -0.07 + 0.487118 * std::pow(b_l, 1.06806) * std::pow(T / L, 0.46106) *
                                  std::pow(L / d.length_of_run_m, 0.121563) *
                                  std::pow(L * L * L / d.displacement_m3, 0.36486) *
                                  std::pow(1.0 - d.prismatic_coefficient, -0.604247);
  const double c_t = (1.0 + out.form_factor_k) * out.c_f + d.wave_resistance_coefficient;

  HullDerivatives& h = out.hull;
  h.r0 = c_t * d.wetted_surface_m2 / (L * T);
  h.x_vv = 1.15 * cb / l_b - 0.18;
  h.x_rr = -0.085 * cb / l_b + 0.008;
  h.x_vr = -out.m_y_prime + 1.91 * cb / l_b - 0.08;
  h.x_vvvv = 0.0;
  h.y_v = -0.5 * std::numbers::pi * k - 1.4 * cb * b_l;
  h.y_r = m_prime + out.m_x_prime - 1.5 * cb * b_l;
  h.y_vvv = -0.185 * l_b - 0.48;
  h.y_vvr = -0.75;
  h.y_vrr = -0.26 * (1.0 - cb) * l_b - 0.11;
  h.y_rrr = -0.051;
  h.n_v = -k;
  h.n_r = -0.54 * k + k * k;
  h.n_vvv = 0.69 * cb - 0.66;
  h.n_vvr = 1.55 * cb * b_l - 0.76;
  h.n_vrr = -0.075 * (1.0 - cb) * l_b + 0.098;
  h.n_rrr = 0.25 * cb * b_l - 0.056;
  return out;
}

struct NamedSet {
  const char* name;
  EmpiricalResult (*fn)(const MainDimensions&);
};

constexpr NamedSet kSets[] = {
    {"autobarge_empirical", &autobarge_empirical},
};

}  // namespace

std::vector<std::string> empirical_set_names() {
  std::vector<std::string> names;
  for (const auto& s : kSets) names.emplace_back(s.name);
  return names;
}

EmpiricalResult compute_empirical_set(const std::string& name, const MainDimensions& d) {
  for (const auto& s : kSets) {
    if (name == s.name) return s.fn(d);
  }
  throw std::invalid_argument("unknown empirical derivative set '" + name + "'");
}

}  // namespace bargepilot::plant
