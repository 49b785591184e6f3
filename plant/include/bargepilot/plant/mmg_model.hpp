// The MMG 3-DOF manoeuvring model (Yasukawa & Yoshimura 2015, "Introduction of MMG standard method
// for ship manoeuvring predictions", J. Mar. Sci. Technol. 20:37-52; equations as in
// ../shared/reference/mmg_kvlcc2.md §2-§5) and its fixed-step RK4 integrator.
//
// State (MmgState): midship position in N (north_m, east_m), heading ψ (clockwise from north, rad),
// and u, v, r of the MIDSHIP point RELATIVE TO THE WATER in the hull frame B (x fwd, y stbd).
// Working in water-relative velocities makes the equations exact in a current that is uniform and
// steady in N: m(ν̇ + ω×ν) is the same for ground and water-relative velocity when the current
// velocity is constant in N (Fossen 2021, Handbook of Marine Craft Hydrodynamics, 2nd ed., Property
// 8.1 / §10.3), and every hydrodynamic force depends on the relative flow. The current enters only
// the kinematics: ṅ = u cos ψ - v sin ψ + c_N, ė = u sin ψ + v cos ψ + c_E. For a spatially varying
// current the force from the current gradient is neglected (quasi-uniform approximation).
//
// Equations of motion (midship, ../shared/reference/mmg_kvlcc2.md §2):
//   (m+m_x) u̇ - (m+m_y) v r - x_G m r²              = X_H + X_P + X_R
//   (m+m_y) v̇ + (m+m_x) u r + x_G m ṙ               = Y_H + Y_R
//   (I_zG + x_G² m + J_z) ṙ + x_G m (v̇ + u r)        = N_H + N_R
// No explicit Munk moment: captive-test derivatives (KVLCC2) and the Kijima-type regressions of the
// empirical set are fitted to measured total yaw moments, which already contain it; adding
// (m_x - m_y) u v again (as AUTOBargeSim does) double-counts the destabilising moment. A vessel file
// may switch it on (`explicit_munk_moment: true`) only to reproduce the toolbox.
//
// Hull (§3): X_H = ½ρLdU²(-R'_0 + X'_vv v'² + X'_vr v'r' + X'_rr r'² + X'_vvvv v'⁴), Y_H, N_H cubic.
// Propeller (§4): X_P = (1 - t_P) ρ n² D⁴ K_T(J), J = u(1 - w_P)/(nD), standard-method wake
//   1 - w_P = (1 - w_P0)[1 + (1 - exp(-C1|β_P|))(C2 - 1)], β_P = β - x'_P r'.
// Rudder (§5): F_N = ½ρ A_R U_R² f_α sin α_R per rudder, summed over the rudders; the inflow
//   u_R = ε u_a √(η{1 + κ(√(1 + 8K_T/(πJ²)) - 1)}² + 1 - η), u_a = u(1 - w_P), is evaluated in the
//   algebraically equivalent form ε √(η[u_a(1-κ) + κ√(u_a² + 8K_T n²D²/π)]² + (1-η)u_a²), which is
//   regular at J -> 0 (limit ε √η κ nD √(8K_T(0)/π), ../shared/reference/mmg_kvlcc2.md §8.3) and at n = 0
//   (u_R = ε u_a).
//
// Low speed (../shared/reference/mmg_kvlcc2.md §8.7): v' = v/U_e, r' = rL/U_e with U_e = max(U,
// kLowSpeedFroude √(gL)); the resistance term uses U² times a smooth sign of u, so a ship at rest feels no
// force and one drifting slowly decays through linear damping. K_T is held at 0 beyond its zero-thrust J (no
// windmilling drag), so n = 0 gives no thrust. Astern propulsion is outside the model.
//
// Shallow water (shallow_water.hpp): set_depth() recomputes the effective coefficients (Millward
// resistance and set-A factors) only when the depth changes by more than max(1 mm, 0.2 %); the first clamped
// factor set produces one spdlog warning per model. h <= T is grounding (see MmgVessel).
#pragma once

#include "bargepilot/plant/shallow_water.hpp"
#include "bargepilot/plant/vessel.hpp"

namespace bargepilot::plant {

/// Midship state; u, v relative to the water (see file comment).
struct MmgState {
  double north_m = 0.0;
  double east_m = 0.0;
  double psi_rad = 0.0;
  double u_m_s = 0.0;
  double v_m_s = 0.0;
  double r_rad_s = 0.0;
};

struct MmgDerivative {
  double north_dot = 0.0, east_dot = 0.0, psi_dot = 0.0;
  double u_dot = 0.0, v_dot = 0.0, r_dot = 0.0;
};

/// Force breakdown at one state, for tests and diagnostics [N, N m].
struct MmgForces {
  double x_h = 0.0, y_h = 0.0, n_h = 0.0;
  double x_p = 0.0;
  double x_r = 0.0, y_r = 0.0, n_r = 0.0;
  double thrust_n = 0.0;
  double wake_fraction = 0.0;   ///< manoeuvring w_P
  double advance_ratio = 0.0;   ///< J_P
  double u_r_m_s = 0.0;         ///< rudder inflow u_R
  double v_r_m_s = 0.0;         ///< rudder inflow v_R
  double normal_force_n = 0.0;  ///< total F_N of all rudders
};

/// Effective (depth-corrected) coefficients; computed by set_depth().
struct EffectiveCoefficients {
  HullDerivatives hull;
  double w_p0 = 0.0;
  double t_p = 0.0;
  double gamma_r_negative = 0.0;
  double gamma_r_positive = 0.0;
  double depth_ratio = 0.0;  ///< h/T used (inf in deep water)
  ClampMask clamped = 0;
};

class MmgModel {
 public:
  static constexpr double kLowSpeedFroude = 0.005;  ///< U_e floor = 0.005 √(gL) (0.04 m/s at L = 7 m)

  explicit MmgModel(const VesselParams& vessel);

  const VesselParams& vessel() const { return vessel_; }

  /// Water depth under the vessel [m]; NaN or +inf = deep water. Cheap when unchanged.
  void set_depth(double depth_m);
  double depth_m() const { return depth_m_; }
  const EffectiveCoefficients& coefficients() const { return coef_; }

  /// Time derivative of the state for rudder angle [rad], propeller speed [rpm] and the current
  /// velocity in N at the vessel [m/s]. Allocation-free; never NaN for finite input.
  MmgDerivative derivative(const MmgState& s, double rudder_rad, double rpm, double current_north_m_s,
                           double current_east_m_s) const;

  /// Forces at a state (same code path as derivative()).
  MmgForces forces(const MmgState& s, double rudder_rad, double rpm) const;

  /// Manoeuvring wake fraction w_P at β_P (standard method, C1/C2 form).
  double wake_fraction(double beta_p) const;

  /// Rudder inflow velocity u_R for water-relative surge u [m/s] and propeller speed [rpm], at
  /// manoeuvring wake fraction w_p.
  double rudder_inflow_u(double u_m_s, double rpm, double w_p) const;

  /// Net surge force X_H + X_P at v = r = δ = 0 and surge u [m/s], rpm: zero at self-propulsion.
  double straight_run_surge_force(double u_m_s, double rpm) const;

 private:
  void compute_forces(const MmgState& s, double rudder_rad, double rpm, MmgForces& f) const;

  VesselParams vessel_;
  EffectiveCoefficients coef_;
  double depth_m_ = -1.0;
  bool warned_clamp_ = false;
  // Constants derived once.
  double half_rho_ld_ = 0.0;
  double u_floor_m_s_ = 0.0;
  double m_plus_mx_ = 0.0, m_plus_my_ = 0.0, xg_m_ = 0.0;
  double inv_m_surge_ = 0.0;
  double inv_det_ = 0.0, m22_ = 0.0, m23_ = 0.0, m33_ = 0.0;
};

}  // namespace bargepilot::plant
