#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <cstdint>

#include "index_stages.hpp"

namespace bargepilot::analysis::detail {
namespace {

// Sum of increments of a counter that resets to 0 when its process restarts.
std::int64_t counter_total(const std::vector<std::int64_t>& v) {
  if (v.empty()) return 0;
  std::int64_t total = std::max<std::int64_t>(v.front(), 0);
  for (std::size_t i = 1; i < v.size(); ++i) {
    if (v[i] >= v[i - 1]) {
      total += v[i] - v[i - 1];
    } else {
      total += std::max<std::int64_t>(v[i], 0);  // restart
    }
  }
  return total;
}

}  // namespace

void autopilot_health_indices(const RunRecord& record, const IndexOptions& opt, PerformanceIndices& out) {
  auto& notes = out.notes;
  auto& ap = out.autopilot;
  std::vector<std::int64_t> misses, rejected, fallbacks;
  double prev_t = kNaN;
  AutopilotMode prev_mode = AutopilotMode::kUnknown;
  int gaps = 0;
  for (const auto& s : record.autopilot) {
    if (!std::isfinite(s.t_s)) continue;
    ++ap.status_samples;
    misses.push_back(s.deadline_misses);
    rejected.push_back(s.rejected_inputs);
    fallbacks.push_back(s.controller_fallbacks);
    if (std::isfinite(s.cycle_time_ms) && !(s.cycle_time_ms <= ap.max_cycle_ms)) {
      ap.max_cycle_ms = s.cycle_time_ms;
    }
    if (std::isfinite(prev_t) && prev_mode == AutopilotMode::kFallback) {
      const double dt = s.t_s - prev_t;
      if (dt > 0.0 && dt <= opt.max_gap_s) {
        // Inside the voyage window only: after the last own state (or the arrival) a run that is
        // being stopped shows the autopilot noticing that its vessel data ended, which is not
        // time the voyage spent in fallback.
        const double lo = std::isfinite(out.t0_s) ? std::max(prev_t, out.t0_s) : prev_t;
        const double hi = std::isfinite(out.t_end_s) ? std::min(s.t_s, out.t_end_s) : s.t_s;
        if (hi > lo) ap.fallback_s += hi - lo;
      } else if (dt > opt.max_gap_s) {
        ++gaps;
      }
    }
    prev_t = s.t_s;
    prev_mode = s.mode;
  }
  ap.deadline_misses = counter_total(misses);
  ap.rejected_inputs = counter_total(rejected);
  ap.controller_fallbacks = counter_total(fallbacks);
  if (gaps > 0) {
    notes.push_back(
        fmt::format("time in fallback: {} status gap(s) longer than max_gap_s not counted", gaps));
  }
  if (ap.status_samples == 0) notes.push_back("no AUTOPILOT_STATUS in the record");
}

}  // namespace bargepilot::analysis::detail
