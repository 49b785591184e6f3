#include "translate.hpp"

#include <algorithm>

#include "bargepilot/core/angles.hpp"
#include "bargepilot/core/clock.hpp"
#include "bargepilot/messages/conversions.hpp"

namespace bargepilot::plant_app {

// The plant's states become marine values here (WGS84 from the frame, headings wrapped to the
// contract's (-pi, pi]); the messages are written by the one conversion (messages/conversions.hpp).

vessel_state_t to_message(const plant::VesselState& s, const std::string& id, const GeoFrame& frame,
                          std::int64_t utime, std::int64_t seq) {
  marine::OwnState o;
  o.utime = utime;
  o.north_m = s.north_m;
  o.east_m = s.east_m;
  const GeoPoint g = frame.to_geo({s.north_m, s.east_m});
  o.lat_deg = g.lat_deg;
  o.lon_deg = g.lon_deg;
  o.heading_rad = wrap_pi(s.heading_rad);
  o.course_rad = wrap_pi(s.course_rad);
  o.sog_m_s = s.sog_m_s;
  o.stw_m_s = s.stw_m_s;
  o.u_m_s = s.u_m_s;
  o.v_m_s = s.v_m_s;
  o.r_rad_s = s.r_rad_s;
  o.rudder_rad = s.rudder_rad;
  o.propeller_rpm = s.rpm;
  o.water_depth_m = s.water_depth_m;
  o.grounded = s.grounded;
  return messages::to_message(o, id, seq);
}

target_list_t to_message(const std::vector<plant::TargetReport>& reports, const GeoFrame& frame,
                         std::int64_t utime, std::int64_t seq) {
  std::vector<marine::Target> targets;
  targets.reserve(reports.size());
  for (const auto& r : reports) {
    marine::Target t;
    t.id = r.id;
    t.report_utime = s_to_micros(r.report_time_s);
    t.north_m = r.north_m;
    t.east_m = r.east_m;
    const GeoPoint g = frame.to_geo({r.north_m, r.east_m});
    t.lat_deg = g.lat_deg;
    t.lon_deg = g.lon_deg;
    t.course_rad = wrap_pi(r.course_rad);
    t.sog_m_s = std::max(0.0, r.sog_m_s);
    t.heading_rad = wrap_pi(r.heading_rad);
    t.length_m = r.length_m;
    t.beam_m = r.beam_m;
    targets.push_back(std::move(t));
  }
  return messages::to_message(targets, utime, seq);
}

}  // namespace bargepilot::plant_app
