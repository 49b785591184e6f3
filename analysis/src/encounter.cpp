#include "bargepilot/analysis/encounter.hpp"

#include <cmath>
#include <limits>

#include "bargepilot/marine/colregs.hpp"

namespace bargepilot::analysis {

std::string_view to_string(EncounterSituation s) {
  switch (s) {
    case EncounterSituation::kStatic:
      return "static";
    case EncounterSituation::kDiverging:
      return "diverging";
    case EncounterSituation::kNone:
      return "none";
    case EncounterSituation::kHeadOn:
      return "head_on";
    case EncounterSituation::kOvertaking:
      return "overtaking";
    case EncounterSituation::kOvertaken:
      return "overtaken";
    case EncounterSituation::kCrossingGiveWay:
      return "crossing_give_way";
    case EncounterSituation::kCrossingStandOn:
      return "crossing_stand_on";
    case EncounterSituation::kUnknown:
      break;
  }
  return "unknown";
}

EncounterSituation classify_encounter(const VesselKinematics& own, const VesselKinematics& tgt,
                                      const EncounterThresholds& th) {
  const bool finite = std::isfinite(own.position.north_m) && std::isfinite(own.position.east_m) &&
                      std::isfinite(own.course_rad) && std::isfinite(own.speed_m_s) &&
                      std::isfinite(tgt.position.north_m) && std::isfinite(tgt.position.east_m) &&
                      std::isfinite(tgt.course_rad) && std::isfinite(tgt.speed_m_s);
  if (!finite) return EncounterSituation::kUnknown;
  if (std::abs(tgt.speed_m_s) < th.static_speed_m_s) return EncounterSituation::kStatic;

  const double dn = tgt.position.north_m - own.position.north_m;
  const double de = tgt.position.east_m - own.position.east_m;
  const double von = own.speed_m_s * std::cos(own.course_rad), voe = own.speed_m_s * std::sin(own.course_rad);
  const double vtn = tgt.speed_m_s * std::cos(tgt.course_rad), vte = tgt.speed_m_s * std::sin(tgt.course_rad);
  const double vrn = vtn - von, vre = vte - voe;
  const double vr2 = vrn * vrn + vre * vre;
  if (vr2 <= 0.0 || dn * vrn + de * vre >= 0.0) return EncounterSituation::kDiverging;

  marine::ColregsParams c;
  c.d_close_m = th.risk_distance_m;
  c.phi_ah_rad = th.phi_ah_rad;
  c.phi_ot_rad = th.phi_ot_rad;
  c.phi_ho_rad = th.phi_ho_rad;
  c.passed_rad = th.overtaking_sector_rad;
  c.min_target_speed_m_s = th.min_speed_m_s;
  const marine::Vec2 p0(own.position.north_m, own.position.east_m),
      pi(tgt.position.north_m, tgt.position.east_m);
  switch (marine::classify_encounter(p0, marine::Vec2(von, voe), pi, marine::Vec2(vtn, vte),
                                     std::numeric_limits<double>::infinity(), c)) {
    case marine::Encounter::kNone:
      return EncounterSituation::kNone;
    case marine::Encounter::kOvertaking:
      return EncounterSituation::kOvertaking;
    case marine::Encounter::kOvertaken:
      return EncounterSituation::kOvertaken;
    case marine::Encounter::kHeadOn:
      return EncounterSituation::kHeadOn;
    case marine::Encounter::kCrossingGiveWay:
      return EncounterSituation::kCrossingGiveWay;
    case marine::Encounter::kCrossingStandOn:
      return EncounterSituation::kCrossingStandOn;
  }
  return EncounterSituation::kUnknown;
}

}  // namespace bargepilot::analysis
