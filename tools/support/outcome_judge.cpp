#include "outcome_judge.hpp"

#include <fmt/format.h>

namespace bargepilot::tools {

OutcomeJudge::OutcomeJudge(double own_length_m, double own_beam_m,
                           std::map<std::string, std::pair<double, double>> target_dims, double max_time_s)
    : own_hull_{{0, 0}, 0, own_length_m, own_beam_m},
      target_dims_(std::move(target_dims)),
      max_time_s_(max_time_s) {}

std::optional<Verdict> OutcomeJudge::judge_own_state(const LiveRecorder& live) const {
  const auto& s = live.record().own.back();
  if (s.grounded) {
    return Verdict{"grounding", fmt::format("grounded at north {:.1f} m, east {:.1f} m (depth {:.2f} m)",
                                            s.north_m, s.east_m, s.water_depth_m)};
  }
  marine::HullOutline own = own_hull_;
  own.center = {s.north_m, s.east_m};
  own.heading_rad = s.heading_rad;
  // Every target is checked; with several in contact at once the last one is named.
  std::optional<Verdict> contact;
  for (const auto& v : live.record().other_vessels) {
    if (v.samples.empty()) continue;
    const auto& o = v.samples.back();
    const auto it = target_dims_.find(v.id);
    const auto dims = it != target_dims_.end() ? it->second : std::make_pair(0.0, 0.0);
    if (!(dims.first > 0 && dims.second > 0)) continue;
    if (marine::hulls_touch(own, {{o.north_m, o.east_m}, o.heading_rad, dims.first, dims.second})) {
      contact = Verdict{"collision",
                        fmt::format("hull contact with {} at t={:.1f} s", v.id, s.t_s - live.time_zero_s)};
    }
  }
  if (contact) return contact;
  if (live.sim_time_s >= max_time_s_) {
    return Verdict{"timeout", fmt::format("max_time_s {} reached", max_time_s_)};
  }
  return std::nullopt;
}

std::optional<Verdict> OutcomeJudge::judge_mode(const LiveRecorder& live) {
  if (live.last_mode == analysis::AutopilotMode::kArrived) return Verdict{"arrived", ""};
  if (live.last_mode == analysis::AutopilotMode::kManoeuvreDone) return Verdict{"completed", ""};
  return std::nullopt;
}

std::optional<Verdict> OutcomeJudge::judge_plant_kill(const LiveRecorder& live, double killed_wall_s,
                                                      nlohmann::json& summary) {
  if (killed_wall_s <= 0) return std::nullopt;
  const bool fallback = live.last_mode == analysis::AutopilotMode::kFallback;
  if (!fallback && monotonic_s() - killed_wall_s <= 3.0) return std::nullopt;
  summary["fallback_detected_after_s"] =
      fallback ? nlohmann::json(live.last_status_wall_s - killed_wall_s) : nlohmann::json(nullptr);
  return Verdict{"error", fallback
                              ? fmt::format("plant killed by fault; autopilot in fallback after {:.2f} s",
                                            live.last_status_wall_s - killed_wall_s)
                              : "plant killed by fault; autopilot did not report fallback within 3 s"};
}

}  // namespace bargepilot::tools
