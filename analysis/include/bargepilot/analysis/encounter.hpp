// COLREGS encounter classification of one target as seen from the own ship at one instant, used
// for the "situation at first detection" index (classified at the first report inside
// EncounterThresholds::relevant_range_m, see there).
//
// This calls bargepilot::marine::classify_encounter (marine/colregs.hpp, the predicates its
// SB-MPC uses), so the index and the controller cannot disagree. The rules, in this order
// (../shared/reference/sbmpc.md §3-4 and COLREGS rules 13-17):
//
//   beta   = wrap(bearing(own -> target) - chi_own)   relative bearing, > 0 = target to starboard
//   beta_t = wrap(bearing(target -> own) - chi_tgt)   own ship seen from the target
//   CPA    of the two constant-velocity tracks from now
//
//   static            |v_tgt| < static_speed (moored or drifting: an obstacle, not a vessel under way)
//   diverging         TCPA <= 0 (range opening: no encounter)
//   none              CPA > risk_distance_m (no risk of collision, rule 7), or own ship stopped
//   overtaken         |beta| > 112.5 deg and the target is faster                 (rule 13)
//   overtaking        |beta_t| > 112.5 deg and the own ship is faster              (rule 13)
//   head_on           courses within phi_HO of reciprocal, target within phi_AH ahead  (rule 14)
//   crossing_give_way beta > 0, otherwise                                          (rules 15, 16)
//   crossing_stand_on otherwise                                                    (rules 15, 17)
//
// Bearings are relative to the course over ground (as in psbmpc and the autopilot), velocities are
// course and SOG.
#pragma once

#include <string_view>

#include "bargepilot/core/angles.hpp"
#include "bargepilot/core/frames.hpp"

namespace bargepilot::analysis {

enum class EncounterSituation {
  kUnknown,  ///< no own-ship state at that instant, or non-finite input
  kStatic,
  kDiverging,
  kNone,  ///< closing, but passing clear (CPA beyond risk_distance_m)
  kHeadOn,
  kOvertaking,
  kOvertaken,
  kCrossingGiveWay,
  kCrossingStandOn,
};

/// "unknown", "static", "diverging", "none", "head_on", "overtaking", "overtaken", "crossing_give_way",
/// "crossing_stand_on".
std::string_view to_string(EncounterSituation s);

struct EncounterThresholds {
  double phi_ah_rad = deg_to_rad(68.5);  ///< "ahead" sector half-width (../shared/reference/sbmpc.md §4)
  double phi_ho_rad = deg_to_rad(22.5);  ///< max deviation from reciprocal courses for head-on
  double phi_ot_rad = deg_to_rad(68.5);  ///< max course difference for overtaking
  double overtaking_sector_rad = deg_to_rad(112.5);  ///< COLREGS rule 13 "abaft the beam"
  double static_speed_m_s = 0.25;                    ///< psbmpc's speed threshold
  double risk_distance_m = 150.0;  ///< CPA below which there is a situation (autopilot d_close default)
  double min_speed_m_s = 0.05;     ///< own ship slower than this: no situation (autopilot's guard)
  /// Range [m, centre to centre] within which a target's situation is classified for the
  /// "situation at first detection" index: the first report at which the target is this close is
  /// the one classified (a target that never comes this close is classified at its first report).
  /// The autopilot's SB-MPC relevance range (SbMpcConfig::d_relevant_m, 1000 m default and in
  /// configs/autopilot.yaml): the range at which the controller starts classifying a target, so the
  /// index names the situation the controller first acted on, not the one of a report kilometres
  /// away. Must be > 0; +infinity gives the plain first report.
  double relevant_range_m = 1000.0;
};

struct VesselKinematics {
  NedPoint position;
  double heading_rad;  ///< informational; bearings use the course (see above)
  double course_rad;
  double speed_m_s;
};

EncounterSituation classify_encounter(const VesselKinematics& own, const VesselKinematics& target,
                                      const EncounterThresholds& th = {});

}  // namespace bargepilot::analysis
