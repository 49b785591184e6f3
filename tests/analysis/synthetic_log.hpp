// Synthetic voyages written as .lcmlog with LCM's eventlog API, shared by the log reader and CLI
// tests. Head-on pass with a 20 m CPA on a 600 m route planned at 3 m/s, autopilot at 10 Hz.
#pragma once

#include <gtest/gtest.h>
#include <lcm/eventlog.h>
#include <unistd.h>

#include <bargepilot/autopilot_status_t.hpp>
#include <bargepilot/route_t.hpp>
#include <bargepilot/sim_clock_t.hpp>
#include <bargepilot/target_list_t.hpp>
#include <bargepilot/vessel_state_t.hpp>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "bargepilot/analysis/run_record.hpp"
#include "bargepilot/core/angles.hpp"

namespace bargepilot::analysis::synthetic {

namespace fs = std::filesystem;

inline fs::path temp_log(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("bp_analysis_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  return dir / name;
}

template <typename Msg>
inline std::vector<unsigned char> encode(const Msg& m) {
  std::vector<unsigned char> buf(static_cast<std::size_t>(m.getEncodedSize()));
  m.encode(buf.data(), 0, static_cast<int>(buf.size()));
  return buf;
}

class LogWriter {
 public:
  explicit LogWriter(const fs::path& p) : log_(lcm_eventlog_create(p.c_str(), "w")) {}
  ~LogWriter() { close(); }
  void close() {
    if (log_) lcm_eventlog_destroy(log_);
    log_ = nullptr;
  }
  // Returns the byte offset at which the event starts.
  long event(const std::string& channel, const std::vector<unsigned char>& data, std::int64_t utime) {
    std::fflush(log_->f);
    const long at = std::ftell(log_->f);
    lcm_eventlog_event_t ev{};
    ev.timestamp = utime;
    ev.channellen = static_cast<std::int32_t>(channel.size());
    ev.datalen = static_cast<std::int32_t>(data.size());
    ev.channel = const_cast<char*>(channel.c_str());
    ev.data = const_cast<unsigned char*>(data.data());
    EXPECT_EQ(lcm_eventlog_write_event(log_, &ev), 0);
    return at;
  }
  template <typename Msg>
  long msg(const std::string& channel, const Msg& m) {
    return event(channel, encode(m), m.utime);
  }
  void raw(const std::vector<unsigned char>& bytes) { std::fwrite(bytes.data(), 1, bytes.size(), log_->f); }

 private:
  lcm_eventlog_t* log_;
};

// Head-on pass, 20 m CPA, route planned at 3 m/s, autopilot at 10 Hz: the same voyage as in
// indices_test, expressed as messages.
struct Voyage {
  std::vector<bargepilot::vessel_state_t> own;
  std::vector<bargepilot::autopilot_status_t> status;
  std::vector<bargepilot::target_list_t> targets;
  bargepilot::route_t route;
};

inline Voyage make_voyage() {
  Voyage v;
  v.route.utime = 0;
  v.route.status = "ok";
  for (double n : {0.0, 600.0}) {
    bargepilot::waypoint_t w{};
    w.north_m = n;
    w.speed_m_s = 3.0;
    w.charted_depth_m = NAN;
    v.route.waypoints.push_back(w);
  }
  v.route.num_waypoints = 2;
  v.route.length_m = 600.0;
  for (int k = 0; k <= 2000; ++k) {  // 200 s at 10 Hz
    const std::int64_t us = k * 100000;
    const double t = static_cast<double>(us) * 1e-6;
    bargepilot::vessel_state_t s{};
    s.utime = us;
    s.seq = k;
    s.vessel_id = "own";
    s.north_m = 3.0 * t;
    s.east_m = 0.5 * std::sin(0.05 * t);  // a little cross-track error
    s.heading_rad = 0.01 * std::sin(0.05 * t);
    s.course_rad = s.heading_rad;
    s.sog_m_s = s.stw_m_s = 3.0;
    s.rudder_rad = deg_to_rad(3.0) * std::sin(0.2 * t);
    s.propeller_rpm = 240.0;
    s.water_depth_m = 5.0;
    v.own.push_back(s);
    bargepilot::autopilot_status_t a{};
    a.utime = us;
    a.seq = k;
    a.mode = "track";
    a.heading_ref_rad = 0.0;
    a.course_ref_rad = 0.0;
    a.cycle_time_ms = 0.8 + 0.1 * (k % 7);
    a.deadline_misses = k / 700;
    a.controller = "pid";
    a.colav_speed_factor = 1.0;
    // A 10 m starboard shift of the route around the 166.7 s CPA with t1, as the SB-MPC holds one.
    a.colav_lateral_offset_m = (t >= 140.0 && t < 190.0) ? 10.0 : 0.0;
    v.status.push_back(a);
    if (k % 10 == 0) {
      bargepilot::target_list_t tl{};
      tl.utime = us;
      bargepilot::target_t tg{};
      tg.id = "t1";
      tg.north_m = 1000.0 - 3.0 * t;
      tg.east_m = 20.0;
      tg.course_rad = tg.heading_rad = kPi;
      tg.sog_m_s = 3.0;
      tg.length_m = 38.5;
      tg.beam_m = 5.05;
      tg.report_utime = us;
      tl.targets.push_back(tg);
      tl.num_targets = 1;
      v.targets.push_back(tl);
    }
  }
  return v;
}

// Writes the voyage interleaved as a recorder would, with traffic the analysis must ignore.
inline std::vector<long> write_voyage(LogWriter& w, const Voyage& v) {
  std::vector<long> offsets;
  offsets.push_back(w.event("LCM_SELF_TEST", std::vector<unsigned char>(13, 0x42), 0));
  offsets.push_back(w.msg("ROUTE", v.route));
  std::size_t ti = 0;
  for (std::size_t k = 0; k < v.own.size(); ++k) {
    bargepilot::sim_clock_t c{};
    c.utime = v.own[k].utime;
    offsets.push_back(w.msg("SIM_CLOCK", c));
    offsets.push_back(w.msg("VESSEL_STATE", v.own[k]));
    offsets.push_back(w.msg("AUTOPILOT_STATUS", v.status[k]));
    if (ti < v.targets.size() && v.targets[ti].utime == v.own[k].utime)
      offsets.push_back(w.msg("TARGETS", v.targets[ti++]));
  }
  return offsets;
}

inline RunRecord record_of(const Voyage& v) {
  RunRecord r;
  for (const auto& s : v.own) {
    r.own.push_back({static_cast<double>(s.utime) * 1e-6, s.north_m, s.east_m, s.lat_deg, s.lon_deg,
                     s.heading_rad, s.course_rad, s.sog_m_s, s.stw_m_s, s.rudder_rad, s.propeller_rpm,
                     s.water_depth_m, false});
  }
  for (const auto& a : v.status) {
    AutopilotSample x;
    x.t_s = static_cast<double>(a.utime) * 1e-6;
    x.mode = AutopilotMode::kTrack;
    x.heading_ref_rad = a.heading_ref_rad;
    x.course_ref_rad = a.course_ref_rad;
    x.colav_lateral_offset_m = a.colav_lateral_offset_m;
    x.cycle_time_ms = a.cycle_time_ms;
    x.deadline_misses = a.deadline_misses;
    r.autopilot.push_back(x);
  }
  for (const auto& tl : v.targets) {
    for (const auto& t : tl.targets) {
      r.target(t.id).samples.push_back({static_cast<double>(t.report_utime) * 1e-6, t.north_m, t.east_m,
                                        t.course_rad, t.sog_m_s, t.heading_rad, t.length_m, t.beam_m});
    }
  }
  Route route{0.0, {}};
  for (const auto& w : v.route.waypoints) route.waypoints.push_back({w.north_m, w.east_m, w.speed_m_s});
  r.routes.push_back(route);
  return r;
}

}  // namespace bargepilot::analysis::synthetic
