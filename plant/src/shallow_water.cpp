#include "bargepilot/plant/shallow_water.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace bargepilot::plant {

namespace {

struct FactorRange {
  const char* name;
  double min;
  double max;
};

// Physically sensible ranges. Hull-derivative factors must stay positive (a derivative must never
// change sign) and below 6 (about the largest linear-derivative growth measured at h/T = 1.2 for
// KVLCC2, ../shared/reference/shallow_water.md §2 table: f(Y'_v) = 4.1, f_nv = 4.4). w_P0 may at most double;
// 1 - t_P stays within ±30 % (t_P < 1 always); γ_R within [0.5, 2.5] (the KVLCC2 peak is 1.67).
constexpr FactorRange kFactorRanges[kShallowFactorCount] = {
    {"f_yv", 0.5, 6.0},    {"f_nr", 0.5, 6.0},   {"f_yr", 0.5, 6.0}, {"f_nv", 0.5, 6.0},
    {"g_nr", 0.5, 6.0},    {"Y'_v", 0.5, 6.0},   {"Y'_r", 0.5, 6.0}, {"N'_r", 0.5, 6.0},
    {"N'_vvr", 0.5, 6.0},  {"N'_vrr", 0.5, 6.0}, {"w_P0", 0.5, 2.0}, {"1-t_P", 0.7, 1.3},
    {"gamma_R", 0.5, 2.5},
};

double* factor_ptr(ShallowFactors& f, int i) {
  double* table[kShallowFactorCount] = {&f.f_yv, &f.f_nr,          &f.f_yr,   &f.f_nv,  &f.g_nr,
                                        &f.y_v,  &f.y_r,           &f.n_r,    &f.n_vvr, &f.n_vrr,
                                        &f.w_p0, &f.one_minus_t_p, &f.gamma_r};
  return table[i];
}

}  // namespace

const char* shallow_factor_name(int i) { return kFactorRanges[i].name; }

ShallowFactors kijima_taimuri_factors_raw(double h_over_t, double L, double B, double T, double cb) {
  ShallowFactors f;
  if (!(h_over_t > 1.0) || std::isinf(h_over_t)) return f;
  const double th = 1.0 / h_over_t;  // T/h
  const double ht = h_over_t - 1.0;  // h/T - 1
  const double ht2 = ht * ht, ht3 = ht2 * ht, ht5 = ht3 * ht2;

  // Ankudinov-type K0/K1/K2 and the f/g factors (../shared/reference/shallow_water.md §2).
  const double b1 = cb * B * (1.0 + B / L) * (1.0 + B / L);
  const double k0 = 1.0 + 0.0775 / ht2 - 0.011 / ht3 + 0.000068 / ht5;
  const double k1 = -0.0643 / ht + 0.0724 / ht2 - 0.0113 / ht3 + 0.0000767 / ht5;
  const double k2 = (B / T <= 4.0) ? 0.0342 / ht : 0.137 * B / (ht * T);
  const double q = b1 / T;
  f.f_nr = k0 + 0.5 * k1 * q + (1.0 / 3.0) * k2 * q * q;
  f.f_yv = 1.5 * f.f_nr - 0.5;
  f.f_yr = k0 + 0.4 * k1 * q + (24.0 / 105.0) * k2 * q * q;
  f.f_nv = k0 + k1 * q + k2 * q * q;
  f.g_nr = k0 + (8.0 / 15.0) * k1 * q + (40.0 / 105.0) * k2 * q * q;

  // Kijima-type factors.
  const double th2 = th * th, th3 = th2 * th;
  f.y_v = -th + 1.0 / std::pow(1.0 - th, 0.4 * cb * B / T);
  const double c = cb * B / T;
  const double a1 = -5.5 * c * c + 26.0 * c - 31.5;
  const double a2 = 37.0 * c * c - 185.0 * c + 230.0;
  const double a3 = -38.0 * c * c + 197.0 * c - 250.0;
  f.y_r = 1.0 + a1 * th + a2 * th2 + a3 * th3;
  f.n_r = -th + 1.0 / std::pow(1.0 - th, -14.28 * T / L + 1.5);
  const double ctb = cb * T / B;
  f.n_vvr = 1.0 + (91.0 * ctb - 25.0) * th + (-515.0 * ctb + 144.0) * th2 + (508.0 * ctb - 143.0) * th3;
  const double cbt = cb * B / T;
  f.n_vrr = 1.0 + (40.0 * cbt - 88.0) * th + (-295.0 * cbt + 645.0) * th2 + (312.0 * cbt - 678.0) * th3;

  // Propeller and rudder.
  const double clt = cb * L / T;
  f.w_p0 = 1.0 + (-4.932 + 0.6425 * clt - 0.0165 * clt * clt) * std::pow(th, 1.655);
  const double clb = cb * L / B;
  f.one_minus_t_p = 1.0 + (29.495 - 14.089 * clb + 1.6486 * clb * clb) *
                              (1.0 / 250.0 - 7.0 * th / 200.0 - 13.0 * th2 / 125.0);
  const double cbl = cb * B / L;
  if (th <= -0.332 * T / B + 0.581) {
    f.gamma_r = 1.0 + (-541.0 / 4.0 + 2432.95 * cbl - 10137.7 * cbl * cbl) * std::pow(th, 4.81);
  } else {
    f.gamma_r = 1.0 + (-5129.0 / 500.0 + 178.207 * cbl - 2745.0 / 4.0 * cbl * cbl) *
                          (-1927.0 / 500.0 + 2733.0 * th / 200.0 - 2617.0 * th2 / 250.0);
  }
  return f;
}

ShallowFactors kijima_taimuri_factors(double h_over_t, const VesselParams& v, ClampMask& clamped) {
  clamped = 0;
  const double ratio = std::max(h_over_t, v.shallow_water.min_depth_ratio);
  ShallowFactors f =
      kijima_taimuri_factors_raw(ratio, v.length_m, v.beam_m, v.draught_m, v.block_coefficient);
  for (int i = 0; i < kShallowFactorCount; ++i) {
    double* p = factor_ptr(f, i);
    const double lo = kFactorRanges[i].min, hi = kFactorRanges[i].max;
    if (!(*p >= lo) || !(*p <= hi)) {  // NaN also counts as out of range
      *p = std::isnan(*p) ? 1.0 : std::clamp(*p, lo, hi);
      clamped |= (1u << i);
    }
  }
  return f;
}

double millward_delta_k(double h_over_t) {
  if (!(h_over_t > 0.0) || std::isinf(h_over_t)) return 0.0;
  return 0.644 * std::pow(h_over_t, -1.72);
}

HullDerivatives apply_shallow_factors(const HullDerivatives& d, const ShallowFactors& f) {
  HullDerivatives s = d;
  s.x_vv *= f.f_yv;
  s.x_vvvv *= f.f_yv;
  s.y_vvv *= f.f_yv;
  s.n_vvv *= f.f_yv;
  s.y_vvr *= f.f_yv;
  s.y_vrr *= f.f_yv;
  s.x_rr *= f.f_nr;
  s.x_vr *= f.f_yr;
  s.n_v *= f.f_nv;
  s.y_rrr *= f.g_nr;
  s.n_rrr *= f.g_nr;
  s.y_v *= f.y_v;
  s.y_r *= f.y_r;
  s.n_r *= f.n_r;
  s.n_vvr *= f.n_vvr;
  s.n_vrr *= f.n_vrr;
  return s;
}

std::string describe_clamps(ClampMask mask) {
  std::string out;
  for (int i = 0; i < kShallowFactorCount; ++i) {
    if (mask & (1u << i)) {
      if (!out.empty()) out += ", ";
      out += kFactorRanges[i].name;
      out += " to [";
      out += std::to_string(kFactorRanges[i].min).substr(0, 3);
      out += ", ";
      out += std::to_string(kFactorRanges[i].max).substr(0, 3);
      out += "]";
    }
  }
  return out;
}

}  // namespace bargepilot::plant
