#include "bargepilot/autopilot/sbmpc.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "bargepilot/autopilot/los_guidance.hpp"
#include "bargepilot/core/angles.hpp"
#include "bargepilot/marine/hull_geometry.hpp"

namespace bargepilot::autopilot {

using marine::hull_clearance_m;

namespace {

constexpr double kMinClearance_m = 0.1;

// Half-extent of an L x B rectangle with heading psi along the unit direction (cos b, sin b).
double half_extent(double length_m, double beam_m, double psi_rad, double bearing_rad) {
  const double th = bearing_rad - psi_rad;
  return 0.5 * length_m * std::abs(std::cos(th)) + 0.5 * beam_m * std::abs(std::sin(th));
}

void require(bool ok, const std::string& what) {
  if (!ok) throw std::invalid_argument("SbMpcConfig: " + what);
}

}  // namespace

TargetMotion predict_target_motion(const Vec2& p0_m, double course_rad, double speed_m_s, double rate_rad_s,
                                   double turn_left_rad, double t_s) {
  TargetMotion m;
  const double t_turn = (rate_rad_s == 0.0 || !(turn_left_rad > 0.0))
                            ? 0.0
                            : std::min(t_s, turn_left_rad / std::abs(rate_rad_s));
  double n = p0_m.x(), e = p0_m.y();
  double chi = course_rad;
  if (t_turn > 0.0) {
    // Exact integral of n' = U cos chi, e' = U sin chi with chi = chi_0 + r t.
    const double chi1 = course_rad + rate_rad_s * t_turn;
    const double rad = speed_m_s / rate_rad_s;
    n += rad * (std::sin(chi1) - std::sin(course_rad));
    e -= rad * (std::cos(chi1) - std::cos(course_rad));
    chi = chi1;
  }
  const double t_straight = t_s - t_turn;
  n += t_straight * speed_m_s * std::cos(chi);
  e += t_straight * speed_m_s * std::sin(chi);
  m.p_m = Vec2(n, e);
  m.course_rad = wrap_pi(chi);
  return m;
}

SbMpcConfig SbMpcConfig::defaults() {
  SbMpcConfig c;
  for (int deg = -90; deg <= 90; deg += 15) c.course_offsets_rad.push_back(deg_to_rad(deg));
  c.speed_factors = {1.0, 0.5, 0.0};
  for (int m = -20; m <= 20; m += 5) c.lateral_offsets_m.push_back(m);
  return c;
}

// What does not depend on the behaviour: sample grid, target tracks, situations at t0.
struct SbMpc::TargetSituation {
  double d_safe_m = 0.0;
  bool ignored = false;      // stand-on rule, not yet critical
  bool starboard0 = false;   // side at t0
  bool overtaking0 = false;  // own ship overtaking the target at t0
  bool overtaken0 = false;   // own ship overtaken at t0
  bool crossing0 = false;
  bool head_on0 = false;
  bool meeting_port0 = false;  // reciprocal courses, target to port (ahead, alongside or passing)
  double reach_m = 0.0;        // max half-extent of the two hulls (quick distance reject)
  Encounter encounter = Encounter::kNone;
};

// A target's predicted track on the sample grid (k = 1..steps at index k - 1).
struct SbMpc::TargetTrack {
  std::vector<Vec2> p, v;
  std::vector<double> heading;
};

struct SbMpc::Prepared {
  const SbMpcInput* in = nullptr;
  int steps = 0;
  bool lateral = false;              // behaviours are lateral offsets of in->path
  std::vector<int> relevant;         // indices into in->targets
  std::vector<TargetSituation> sit;  // per input target
  std::vector<TargetTrack> track;    // per input target (filled for relevant ones)
  // First grounding time of the zero-offset behaviour per speed factor, filled on first use.
  mutable std::vector<std::pair<double, double>> nominal_grounding;
};

SbMpc::SbMpc(const SbMpcConfig& cfg, const WaterModel& water) : cfg_(cfg), water_(water) {
  require(std::isfinite(cfg.horizon_s) && cfg.horizon_s > 0.0, "horizon_s must be > 0");
  require(std::isfinite(cfg.dt_s) && cfg.dt_s > 0.0 && cfg.dt_s <= cfg.horizon_s,
          "dt_s must be in (0, horizon_s]");
  require(cfg.horizon_s / cfg.dt_s <= 100000.0, "horizon_s / dt_s is too large");
  require(cfg.t_chi_s > 0.0 && cfg.t_u_s > 0.0, "t_chi_s and t_u_s must be > 0");
  require(!cfg.course_offsets_rad.empty(), "course_offsets_rad is empty");
  require(!cfg.speed_factors.empty(), "speed_factors is empty");
  for (double o : cfg.course_offsets_rad) {
    require(std::isfinite(o) && std::abs(o) <= kPi, "course offset outside [-pi, pi]");
  }
  for (double p : cfg.speed_factors) {
    require(std::isfinite(p) && p >= 0.0 && p <= 1.0, "speed factor outside [0, 1]");
  }
  require(cfg.d_safe_m > 0.0 && cfg.colregs.d_close_m > 0.0 && cfg.d_relevant_m > 0.0,
          "distances must be > 0");
  require(cfg.own_length_m > 0.0 && cfg.own_beam_m > 0.0 && cfg.own_draught_m > 0.0,
          "own dimensions must be > 0");
  require(cfg.grounding_check_step_s > 0.0, "grounding_check_step_s must be > 0");
  require(std::isfinite(cfg.lateral_lookahead_m) && cfg.lateral_lookahead_m > 0.0 &&
              std::isfinite(cfg.route_lookahead_m) && cfg.route_lookahead_m > 0.0,
          "lateral_lookahead_m and route_lookahead_m must be > 0");
  for (double y : cfg.lateral_offsets_m) {
    require(std::isfinite(y) && std::abs(y) <= 1000.0, "lateral offset outside [-1000, 1000] m");
  }
  require(cfg.offset_kind != SbMpcConfig::OffsetKind::kLateral || !cfg.lateral_offsets_m.empty(),
          "offset kind lateral needs lateral_offsets_m");
  require(std::isfinite(cfg.target_turn_baseline_s) && cfg.target_turn_baseline_s > 0.0 &&
              std::isfinite(cfg.target_turn_min_rate_rad_s) && cfg.target_turn_min_rate_rad_s >= 0.0 &&
              std::isfinite(cfg.target_turn_max_rad) && cfg.target_turn_max_rad >= 0.0 &&
              std::isfinite(cfg.target_turn_min_rad) && cfg.target_turn_min_rad >= 0.0 &&
              cfg.target_turn_max_rad <= 2.0 * kPi && std::isfinite(cfg.target_turn_min_speed_m_s) &&
              cfg.target_turn_min_speed_m_s >= 0.0,
          "target_turn_*: baseline > 0, min rate >= 0, max turn in [0, 2 pi], min speed >= 0");
  for (double w : {cfg.k_coll, cfg.p_time, cfg.q_dist, cfg.kappa, cfg.kappa_tc, cfg.k_p, cfg.k_dp,
                   cfg.k_chi_sb, cfg.k_chi_p, cfg.k_dchi_sb, cfg.k_dchi_p, cfg.grounding_weight, cfg.ukc_m,
                   cfg.grounding_margin_m, cfg.stand_on_critical_tcpa_s}) {
    require(std::isfinite(w) && w >= 0.0, "weights and exponents must be finite and >= 0");
  }
}

void SbMpc::reset() {
  p_last_ = 1.0;
  chi_last_ = 0.0;
}

SbMpc::Prepared SbMpc::prepare(const SbMpcInput& in) const {
  Prepared pr;
  pr.in = &in;
  pr.steps = std::max(1, static_cast<int>(std::floor(cfg_.horizon_s / cfg_.dt_s + 1e-9)));
  pr.lateral = uses_lateral(in);
  pr.sit.resize(in.targets.size());
  pr.track.resize(in.targets.size());
  const Vec2 v0 = velocity(in.course_rad, in.speed_m_s);
  const ColregsParams& c = cfg_.colregs;
  for (std::size_t i = 0; i < in.targets.size(); ++i) {
    const SbMpcTarget& t = in.targets[i];
    TargetSituation& s = pr.sit[i];
    const double dist = (t.p_m - in.p_m).norm();
    s.d_safe_m = cfg_.d_safe_m + std::max(0.0, t.extra_safety_m);
    s.reach_m = 0.5 * std::hypot(cfg_.own_length_m, cfg_.own_beam_m) + 0.5 * std::hypot(t.length_m, t.beam_m);
    if (dist > cfg_.d_relevant_m) continue;
    pr.relevant.push_back(static_cast<int>(i));
    {
      TargetTrack& tr = pr.track[i];
      tr.p.resize(static_cast<std::size_t>(pr.steps));
      tr.v.resize(tr.p.size());
      tr.heading.resize(tr.p.size());
      const double u = t.v_m_s.norm();
      const double chi0 = u > 0.0 ? std::atan2(t.v_m_s.y(), t.v_m_s.x()) : t.heading_rad;
      const bool turning = t.turn_rate_rad_s != 0.0 && t.turn_left_rad > 0.0 && u > 0.0;
      for (int k = 1; k <= pr.steps; ++k) {
        const std::size_t j = static_cast<std::size_t>(k - 1);
        if (!turning) {
          tr.p[j] = t.p_m + (k * cfg_.dt_s) * t.v_m_s;
          tr.v[j] = t.v_m_s;
          tr.heading[j] = t.heading_rad;
          continue;
        }
        const TargetMotion m =
            predict_target_motion(t.p_m, chi0, u, t.turn_rate_rad_s, t.turn_left_rad, k * cfg_.dt_s);
        tr.p[j] = m.p_m;
        tr.v[j] = velocity(m.course_rad, u);
        // The hull turns with the course (drift angle held).
        tr.heading[j] = wrap_pi(t.heading_rad + angle_diff(m.course_rad, chi0));
      }
    }
    s.encounter = classify_encounter(in.p_m, v0, t.p_m, t.v_m_s, cfg_.d_relevant_m, c);
    if (s.encounter == Encounter::kCrossingStandOn || s.encounter == Encounter::kOvertaken) {
      const Cpa cpa = closest_approach(in.p_m, v0, t.p_m, t.v_m_s);
      s.ignored = cpa.t_s > cfg_.stand_on_critical_tcpa_s;
    }
    s.starboard0 = is_starboard(in.p_m, in.course_rad, t.p_m);
    const double n0 = v0.norm();
    const double ni = t.v_m_s.norm();
    const bool same_dir = v0.dot(t.v_m_s) > std::cos(c.phi_ot_rad) * n0 * ni;
    s.overtaking0 = same_dir && n0 > ni;
    s.overtaken0 = is_overtaken(v0, t.v_m_s, c);
    // Situations at t0 exist only for a target not yet passed (rule 13 sector guard).
    const bool passed0 = is_passed(in.p_m, in.course_rad, t.p_m, c);
    s.head_on0 = !passed0 && is_head_on(in.p_m, v0, t.p_m, t.v_m_s, c);
    s.crossing0 = !passed0 && !s.head_on0 && is_crossed(v0, t.v_m_s, c) && !s.overtaken0;
    s.meeting_port0 = !s.starboard0 && ni > 0.05 && v0.dot(t.v_m_s) < -std::cos(c.phi_ho_rad) * n0 * ni;
  }
  return pr;
}

bool SbMpc::uses_lateral(const SbMpcInput& in) const {
  const bool route =
      in.path.size() >= 2 && in.path_active >= 1 && in.path_active < static_cast<int>(in.path.size());
  switch (cfg_.offset_kind) {
    case SbMpcConfig::OffsetKind::kCourse:
      return false;
    case SbMpcConfig::OffsetKind::kLateral:
      return route;
    case SbMpcConfig::OffsetKind::kAuto:
      break;
  }
  return route && !water_.is_open() && !cfg_.lateral_offsets_m.empty();
}

double SbMpc::lane_course(double path_angle_rad, double cross_track_m, double lateral_offset_m) const {
  const double delta = lateral_offset_m != 0.0 ? cfg_.lateral_lookahead_m : cfg_.route_lookahead_m;
  return wrap_pi(path_angle_rad - std::atan((cross_track_m - lateral_offset_m) / delta));
}

double SbMpc::offset_angle(const Prepared& pr, double offset) const {
  return pr.lateral ? std::atan(offset / cfg_.lateral_lookahead_m) : offset;
}

struct SbMpc::OwnPrediction {
  double n = 0.0, e = 0.0, chi = 0.0, u = 0.0;
  double chi_c = 0.0;  // fixed commanded course (course offsets)
  double u_c = 0.0;
  double y_off = 0.0;   // lateral offset (lateral mode)
  std::size_t leg = 1;  // waypoint steered to (lateral mode)
};

void SbMpc::start_prediction(const Prepared& pr, double speed_factor, double offset, OwnPrediction* s) const {
  const SbMpcInput& in = *pr.in;
  s->n = in.p_m.x();
  s->e = in.p_m.y();
  s->chi = in.course_rad;
  s->u = in.speed_m_s;
  s->u_c = speed_factor * in.desired_speed_m_s;
  if (pr.lateral) {
    s->y_off = offset;
    s->leg = static_cast<std::size_t>(in.path_active);
  } else {
    s->chi_c = wrap_pi(in.desired_course_rad + offset);
  }
}

void SbMpc::step_prediction(const Prepared& pr, OwnPrediction* s) const {
  double chi_c = s->chi_c;
  if (pr.lateral) {
    // Lane-change LOS on the route, legs switched when the perpendicular of their end is passed
    // (guidance's pass-angle test at 90 deg).
    const std::vector<Vec2>& path = pr.in->path;
    const NedPoint p{s->n, s->e};
    TrackError te;
    for (;;) {
      const Vec2& a = path[s->leg - 1];
      const Vec2& b = path[s->leg];
      te = track_error({a.x(), a.y()}, {b.x(), b.y()}, p);
      if (s->leg + 1 >= path.size() || te.along_m < (b - a).norm()) break;
      ++s->leg;
    }
    chi_c = lane_course(te.path_angle_rad, te.cross_m, s->y_off);
  }
  s->n += cfg_.dt_s * s->u * std::cos(s->chi);
  s->e += cfg_.dt_s * s->u * std::sin(s->chi);
  s->chi = wrap_pi(s->chi + cfg_.dt_s * angle_diff(chi_c, s->chi) / cfg_.t_chi_s);
  s->u += cfg_.dt_s * (s->u_c - s->u) / cfg_.t_u_s;
}

double SbMpc::first_grounding_time(const Prepared& pr, double speed_factor, double offset) const {
  const double inf = std::numeric_limits<double>::infinity();
  if (water_.is_open()) return inf;
  const double min_depth = cfg_.own_draught_m + cfg_.ukc_m;
  const int stride = std::max(1, static_cast<int>(std::lround(cfg_.grounding_check_step_s / cfg_.dt_s)));
  const double half_len = 0.5 * cfg_.own_length_m;
  const double half_w = 0.5 * cfg_.own_beam_m + cfg_.grounding_margin_m;
  OwnPrediction st;
  start_prediction(pr, speed_factor, offset, &st);
  for (int k = 1; k <= pr.steps; ++k) {
    step_prediction(pr, &st);
    if (k % stride != 0 && k != pr.steps) continue;
    const double n = st.n, e = st.e;
    const double c = std::cos(st.chi), s = std::sin(st.chi);
    // Midship and the two bow corners widened by the margin (perpendicular = (-s, c) to starboard).
    const NedPoint pts[3] = {{n, e},
                             {n + half_len * c - half_w * s, e + half_len * s + half_w * c},
                             {n + half_len * c + half_w * s, e + half_len * s - half_w * c}};
    for (const NedPoint& p : pts) {
      if (!water_.is_navigable(p, min_depth)) return k * cfg_.dt_s;
    }
  }
  return inf;
}

BehaviourCost SbMpc::cost_of(const Prepared& pr, double speed_factor, double offset, double bound,
                             std::vector<double>* per_target) const {
  const SbMpcInput& in = *pr.in;
  BehaviourCost bc;
  // f and g (sbmpc.md §3): NED, starboard offsets positive; a lateral offset by its angle equivalent.
  const double course_offset_rad = offset_angle(pr, offset);
  const double kchi =
      course_offset_rad > 0.0 ? cfg_.k_chi_sb : (course_offset_rad < 0.0 ? cfg_.k_chi_p : 0.0);
  bc.deviation = cfg_.k_p * (1.0 - speed_factor) + kchi * course_offset_rad * course_offset_rad;
  const double dchi = course_offset_rad - chi_last_;
  const double kdchi = dchi > 0.0 ? cfg_.k_dchi_sb : (dchi < 0.0 ? cfg_.k_dchi_p : 0.0);
  bc.change = cfg_.k_dp * std::abs(speed_factor - p_last_) + kdchi * dchi * dchi;

  // Grounding before the hazard: a grounding behaviour then costs >= K_G and is usually pruned
  // before its target loop. The chart queries are skipped when f + g alone cannot beat the best,
  // and for the zero offset (never charged).
  if (!water_.is_open() && cfg_.grounding_weight > 0.0 && course_offset_rad != 0.0 &&
      (per_target != nullptr || bc.deviation + bc.change < bound)) {
    const double tg = first_grounding_time(pr, speed_factor, offset);
    if (std::isfinite(tg)) {
      double tg_nominal = 0.0;
      const auto it = std::find_if(pr.nominal_grounding.begin(), pr.nominal_grounding.end(),
                                   [&](const auto& entry) { return entry.first == speed_factor; });
      if (it != pr.nominal_grounding.end()) {
        tg_nominal = it->second;
      } else {
        tg_nominal = first_grounding_time(pr, speed_factor, 0.0);
        pr.nominal_grounding.emplace_back(speed_factor, tg_nominal);
      }
      if (tg < tg_nominal) {
        bc.grounding = cfg_.grounding_weight * (1.0 + (cfg_.horizon_s - tg) / cfg_.horizon_s);
      }
    }
  }
  const double fixed = bc.deviation + bc.change + bc.grounding;
  if (per_target) per_target->assign(in.targets.size(), 0.0);
  if (fixed >= bound && per_target == nullptr) {
    bc.total = fixed;
    return bc;
  }

  const ColregsParams& c = cfg_.colregs;
  OwnPrediction st;
  start_prediction(pr, speed_factor, offset, &st);
  double hazard = 0.0;
  for (int k = 1; k <= pr.steps; ++k) {
    step_prediction(pr, &st);
    const double chi = st.chi;
    const double t = k * cfg_.dt_s;
    const Vec2 p0(st.n, st.e);
    const Vec2 v0 = velocity(chi, st.u);
    const double time_factor = 1.0 / std::pow(t, cfg_.p_time);
    for (int idx : pr.relevant) {
      const TargetSituation& s = pr.sit[static_cast<std::size_t>(idx)];
      if (s.ignored) continue;
      const SbMpcTarget& tg = in.targets[static_cast<std::size_t>(idx)];
      const TargetTrack& tr = pr.track[static_cast<std::size_t>(idx)];
      const std::size_t j = static_cast<std::size_t>(k - 1);
      const Vec2& pi = tr.p[j];
      const Vec2& vi = tr.v[j];
      const double psi_i = tr.heading[j];
      const Vec2 dp = pi - p0;
      const double dc = dp.norm();
      const double near_m = std::max(c.d_close_m, s.d_safe_m);
      if (dc - s.reach_m > near_m) continue;  // far at this time: no term can be non-zero
      const double bearing = std::atan2(dp.y(), dp.x());
      // Cheap lower bound of the clearance (projection on the line of sight) for the d_close test;
      // the exact rectangle distance only where collision risk may count.
      const double d_lb = dc - half_extent(cfg_.own_length_m, cfg_.own_beam_m, chi, bearing) -
                          half_extent(tg.length_m, tg.beam_m, psi_i, bearing + kPi);
      double term = 0.0;
      double d = std::max(kMinClearance_m, d_lb);
      if (d_lb <= s.d_safe_m) {
        // The 0.1 m floor is SB-MPC's (keeps (d_safe / d)^q finite), not the geometry's.
        d = std::max(kMinClearance_m,
                     hull_clearance_m({{p0.x(), p0.y()}, chi, cfg_.own_length_m, cfg_.own_beam_m},
                                      {{pi.x(), pi.y()}, psi_i, tg.length_m, tg.beam_m}));
      }
      if (d <= s.d_safe_m) {
        const double rel2 = (v0 - vi).squaredNorm();
        term += cfg_.k_coll * rel2 * time_factor * std::pow(s.d_safe_m / d, cfg_.q_dist);
      }
      if (d <= c.d_close_m) {
        // COLREGS: mu on the clearance (thresholds act on hull clearance, sbmpc.md §3).
        const bool starboard = angle_diff(bearing, chi) > 0.0;
        const bool passed = std::abs(angle_diff(bearing, chi)) > c.passed_rad;
        if (starboard && !passed &&
            (is_head_on(p0, v0, pi, vi, c) || (is_crossed(v0, vi, c) && !is_overtaken(v0, vi, c)))) {
          term += cfg_.kappa;
        }
        // Transitional cost (Hagen et al. 2018) from the situation at t0.
        const bool side_changed = starboard != s.starboard0;
        const bool o_tc = s.overtaking0 && side_changed;
        const bool q_tc = s.overtaken0 && side_changed;
        const bool x_tc = s.crossing0 && s.starboard0 && starboard && course_offset_rad < 0.0;
        const bool h_tc = s.head_on0 && !s.starboard0 && starboard;
        // Lateral offsets: a shift to port of the route toward a barge met on reciprocal courses
        // on our port side (ahead, alongside, or passing until it is beyond d_close) is the lane
        // change rule 14 forbids (and alongside it swings our stern into the other hull).
        // Without it, alongside an oncoming barge (clearance below d_safe at t0, unavoidable in a
        // narrow canal) the largest course change always wins, in either direction, because it
        // lowers |v_0 - v_i|^2 at the early samples where 1/t dominates R.
        const bool l_tc =
            pr.lateral && offset < 0.0 && ((s.head_on0 && !passed) || (s.meeting_port0 && !starboard));
        // Keep to starboard in a channel (rule 9(a)): no port shift while a vessel we are not
        // overtaking is ahead inside d_close, whatever its encounter class. A barge turning into
        // the canal from a side branch on our port side ends on its own starboard half, which is
        // our port half (crossing_junction.yaml).
        const bool c_tc = pr.lateral && offset < 0.0 && !s.overtaking0 && !passed;
        if (o_tc || q_tc || x_tc || h_tc || l_tc || c_tc) term += cfg_.kappa_tc;
      }
      if (per_target) {
        double& pt = (*per_target)[static_cast<std::size_t>(idx)];
        pt = std::max(pt, term);
      }
      hazard = std::max(hazard, term);
    }
    if (per_target == nullptr && fixed + hazard >= bound) break;  // cannot beat the best any more
  }
  bc.hazard = hazard;
  bc.total = fixed + hazard;
  return bc;
}

BehaviourCost SbMpc::evaluate(const SbMpcInput& in, double speed_factor, double offset) const {
  const Prepared pr = prepare(in);
  return cost_of(pr, speed_factor, offset, std::numeric_limits<double>::infinity(), nullptr);
}

SbMpcDecision SbMpc::decide(const SbMpcInput& in) {
  SbMpcDecision out;
  const Prepared pr = prepare(in);
  out.targets.resize(in.targets.size());
  for (std::size_t i = 0; i < in.targets.size(); ++i) {
    out.targets[i].encounter = pr.sit[i].encounter;
    out.targets[i].standing_on = pr.sit[i].ignored;
  }
  out.relevant_targets = static_cast<int>(pr.relevant.size());
  if (pr.relevant.empty()) {
    reset();  // psbmpc: no relevant obstacle -> (1, 0), and the g-term must not punish the return
    return out;
  }
  double best = std::numeric_limits<double>::infinity();
  int index = 0;
  double best_offset = 0.0;
  const std::vector<double>& offsets = pr.lateral ? cfg_.lateral_offsets_m : cfg_.course_offsets_rad;
  for (double pf : cfg_.speed_factors) {
    for (double off : offsets) {
      const BehaviourCost bc = cost_of(pr, pf, off, best, nullptr);
      if (bc.total < best) {
        best = bc.total;
        out.behaviour = index;
        out.speed_factor = pf;
        best_offset = off;
      }
      ++index;
    }
  }
  if (out.speed_factor == 0.0) best_offset = 0.0;  // psbmpc: stopped -> no course offset
  out.lateral = pr.lateral;
  if (pr.lateral) {
    out.lateral_offset_m = best_offset;
  } else {
    out.course_offset_rad = best_offset;
  }
  out.cost = best;
  std::vector<double> per_target;
  cost_of(pr, out.speed_factor, best_offset, best, &per_target);
  for (std::size_t i = 0; i < per_target.size(); ++i) out.targets[i].cost = per_target[i];
  p_last_ = out.speed_factor;
  chi_last_ = offset_angle(pr, best_offset);
  return out;
}

}  // namespace bargepilot::autopilot
