#include "two_vessel_fixture.hpp"

#include <cmath>
#include <memory>
#include <utility>

#include "bargepilot/charts/chart_config.hpp"
#include "bargepilot/charts/demo_chart.hpp"
#include "bargepilot/core/angles.hpp"
#include "bargepilot/core/config.hpp"
#include "bargepilot/identification/plant_vessel_model.hpp"
#include "plant_measurement.hpp"

namespace bargepilot::autopilot::two_vessel {

using identification::identify_vessel_file;

std::string autobarge_file() {
  return std::string(BARGEPILOT_SOURCE_DIR) + "/configs/vessels/autobarge.yaml";
}

const charts::Chart& demo_chart() {
  // The charts library's demo cell at the demo origin, loaded once.
  return *charts::shared_demo_chart();
}

AutopilotConfig shipped_config(const std::string& echo_id) {
  const ConfigDocument doc =
      ConfigDocument::load_file(std::string(BARGEPILOT_SOURCE_DIR) + "/configs/autopilot.yaml");
  AutopilotConfig c = load_autopilot_config(doc.root("autopilot"));
  doc.finish();
  c.ignore_target_id = echo_id;
  return c;
}

OwnState measure(const plant::MmgVessel& v, Micros t) { return testing::measure_own_state(v, t); }

Target as_target(const std::string& id, const OwnState& o, const plant::VesselParams& p) {
  Target t;
  t.id = id;
  t.report_utime = o.utime;
  t.north_m = o.north_m;
  t.east_m = o.east_m;
  t.course_rad = o.course_rad;
  t.sog_m_s = o.sog_m_s;
  t.heading_rad = o.heading_rad;
  t.length_m = p.length_m;
  t.beam_m = p.beam_m;
  return t;
}

SimBarge::SimBarge(std::string id_, const AutopilotConfig& cfg, const VesselModelInfo& info,
                   const plant::VesselParams& p)
    : id(std::move(id_)), ap(cfg, info, demo_chart()), v(p) {}

void SimBarge::start(const Route& route, double heading_rad, double speed_m_s, const VesselModelInfo& info) {
  ap.on_route(route);
  const Waypoint& w = route.waypoints.front();
  v.reset({w.north_m, w.east_m}, heading_rad, speed_m_s, speed_to_rpm(info, speed_m_s));
}

TwoVesselFixture::TwoVesselFixture(const std::string& id_a, const std::string& id_b)
    : params_(plant::load_vessel_file(autobarge_file())),
      info_(identify_vessel_file(autobarge_file(), charts::demo::kMainDepth_m)),
      a_(id_a, shipped_config(id_a), info_, params_),
      b_(id_b, shipped_config(id_b), info_, params_) {}

TwoVesselTick TwoVesselFixture::cycle(Micros t, bool report_targets) {
  TwoVesselTick k;
  k.sa = measure(a_.v, t);
  k.sb = measure(b_.v, t);
  a_.ap.on_own_state(k.sa, t);
  b_.ap.on_own_state(k.sb, t);
  if (report_targets) {
    a_.ap.on_targets({as_target(b_.id, k.sb, params_)}, t);
    b_.ap.on_targets({as_target(a_.id, k.sa, params_)}, t);
  }
  k.oa = a_.ap.cycle(t);
  k.ob = b_.ap.cycle(t);
  a_.v.set_command(k.oa.rudder_rad, k.oa.propeller_rpm);
  b_.v.set_command(k.ob.rudder_rad, k.ob.propeller_rpm);
  return k;
}

void TwoVesselFixture::step(double dt_s) {
  a_.v.step(dt_s, demo_chart(), nullptr);
  b_.v.step(dt_s, demo_chart(), nullptr);
}

}  // namespace bargepilot::autopilot::two_vessel
