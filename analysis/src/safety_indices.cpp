#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "bargepilot/charts/water.hpp"
#include "bargepilot/core/angles.hpp"
#include "index_series.hpp"
#include "index_stages.hpp"

namespace bargepilot::analysis {
namespace detail {

void depth_and_land_indices(const RunRecord& record, const std::vector<OwnShipSample>& own,
                            const IndexOptions& opt, double t0, PerformanceIndices& out) {
  auto& notes = out.notes;
  bool was_grounded = false;
  for (const auto& s : record.own) {
    if (s.grounded && !was_grounded) ++out.groundings;
    was_grounded = s.grounded;
  }
  if (std::isfinite(opt.own_draught_m)) {
    double best = kInf;
    for (const auto& s : own) {
      if (!std::isfinite(s.water_depth_m)) continue;
      const double ukc = s.water_depth_m - opt.own_draught_m;
      if (ukc < best) {
        best = ukc;
        out.time_of_min_under_keel_clearance_s = s.t_s - t0;
      }
    }
    if (std::isfinite(best)) {
      out.min_under_keel_clearance_m = best;
    } else {
      notes.push_back("under-keel clearance not computed: no finite water depth in VESSEL_STATE");
    }
  } else {
    notes.push_back("under-keel clearance not computed: own draught unknown");
  }
  if (opt.distance_to_land && !own.empty()) {
    double best = kInf;
    double since = kInf;
    for (std::size_t i = 0; i < own.size(); ++i) {
      if (i > 0) since += std::hypot(own[i].north_m - own[i - 1].north_m, own[i].east_m - own[i - 1].east_m);
      if (since >= opt.land_sample_spacing_m || i + 1 == own.size()) {
        best = std::min(best, opt.distance_to_land({own[i].north_m, own[i].east_m}));
        since = 0.0;
      }
    }
    out.min_distance_to_land_m = best;
  }
}

}  // namespace detail

using detail::kInf;

DistanceToLandFn distance_to_land_from(const WaterModel& water, double max_range_m, int rays, double step_m,
                                       double tolerance_m) {
  if (!(max_range_m > 0.0) || rays < 4 || !(step_m > 0.0) || !(tolerance_m > 0.0)) {
    throw std::invalid_argument(
        "distance_to_land_from: need max_range_m > 0, rays >= 4, step_m > 0, tolerance_m > 0");
  }
  const WaterModel* w = &water;
  return [w, max_range_m, rays, step_m, tolerance_m](NedPoint p) {
    auto land = [w](NedPoint q) { return !w->is_navigable(q, 0.0); };
    if (land(p)) return 0.0;
    double best = kInf;
    for (int k = 0; k < rays; ++k) {
      const double a = kTwoPi * k / rays;
      const double cn = std::cos(a), ce = std::sin(a);
      double inside = 0.0;
      // Stop a ray once it is past the best hit so far, but test the step that crosses it.
      while (inside < std::min(max_range_m, best)) {
        const double r = std::min(inside + step_m, max_range_m);
        if (land({p.north_m + r * cn, p.east_m + r * ce})) {
          double lo = inside, hi = r;
          while (hi - lo > tolerance_m) {
            const double mid = 0.5 * (lo + hi);
            (land({p.north_m + mid * cn, p.east_m + mid * ce}) ? hi : lo) = mid;
          }
          best = std::min(best, hi);
          break;
        }
        inside = r;
      }
    }
    return best;
  };
}

}  // namespace bargepilot::analysis
