// Shallow-water corrections as functions of the depth ratio h/T.
//
// 1. Resistance: Millward (1989) form-factor increment Δk = 0.644 (h/T)^-1.72, added to (1 + k):
//    ΔR'_0 = Δk C_F S/(L d) (../shared/reference/autobarge_vessel.md §2, §4; the toolbox's only depth
//    effect).
// 2. Derivatives: correction set A of ../shared/reference/shallow_water.md §2 (Kijima-type factors for Y'_v,
// Y'_r,
//    N'_r, N'_vvr, N'_vrr; Ankudinov-type K0/K1/K2 factors f_yv, f_nr, f_yr, f_nv, g_nr for the
//    other hull terms; w_P0, 1 - t_P and γ_R factors), as coded in nikpau/mmgdynamics and attributed
//    there to Taimuri et al. 2020 (Ocean Eng., doi:10.1016/j.oceaneng.2020.108103). Set A SCALES the
//    deep-water (captive or empirical) values; it leaves R'_0 and the added masses unchanged.
//
// Validity (../shared/reference/shallow_water.md §5): the polynomials were fitted to conventional hulls. For
// very full hulls (the C_b 0.94 barge) they give sign changes (f(N'_vvr) = -4.07 at h/T = 1.79) and t_P > 1
// near h/T = 1.25. Every factor is therefore clamped to a documented range (kFactorRanges below)
// and the caller is told which ones were clamped so it can warn once. h/T itself is clamped to
// min_depth_ratio (default 1.2) before any factor is evaluated: the formulas are singular at h = T.
// Every factor tends to 1 as h/T -> infinity (slowly, linearly in T/h).
#pragma once

#include <cstdint>
#include <string>

#include "bargepilot/plant/vessel.hpp"

namespace bargepilot::plant {

/// Multipliers of set A, one per corrected quantity (1 = no change).
struct ShallowFactors {
  double f_yv = 1.0;  ///< X'_vv, X'_vvvv, Y'_vvv, N'_vvv, Y'_vvr, Y'_vrr
  double f_nr = 1.0;  ///< X'_rr
  double f_yr = 1.0;  ///< X'_vr
  double f_nv = 1.0;  ///< N'_v
  double g_nr = 1.0;  ///< Y'_rrr, N'_rrr
  double y_v = 1.0, y_r = 1.0, n_r = 1.0, n_vvr = 1.0, n_vrr = 1.0;
  double w_p0 = 1.0;           ///< multiplies w_P0
  double one_minus_t_p = 1.0;  ///< multiplies (1 - t_P)
  double gamma_r = 1.0;        ///< multiplies both γ_R values
};

/// Bit i set when factor i (in the order of factor_name(i)) was clamped.
using ClampMask = std::uint32_t;
inline constexpr int kShallowFactorCount = 13;
const char* shallow_factor_name(int i);

/// Raw set-A factors at depth ratio h_over_t (> 1; no clamping of anything). For tests.
ShallowFactors kijima_taimuri_factors_raw(double h_over_t, double length_m, double beam_m, double draught_m,
                                          double block_coefficient);

/// Set-A factors with h/T clamped to min_depth_ratio and every factor clamped to its range;
/// `clamped` receives the mask of clamped factors.
ShallowFactors kijima_taimuri_factors(double h_over_t, const VesselParams& v, ClampMask& clamped);

/// Millward Δk at depth ratio h/T (0 for deep water, i.e. h/T = +inf).
double millward_delta_k(double h_over_t);

/// Applies the factors to deep-water derivatives.
HullDerivatives apply_shallow_factors(const HullDerivatives& deep, const ShallowFactors& f);

/// Human-readable list of clamped factors (for the one warning).
std::string describe_clamps(ClampMask mask);

}  // namespace bargepilot::plant
