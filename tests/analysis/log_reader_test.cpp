// The log reader on logs written in the test itself: with LCM's eventlog API (and once with the
// file provider), then damaged on purpose. Indices computed from the read-back record must equal
// those of the record that was written, since every time is a whole number of microseconds.
#include "bargepilot/analysis/log_reader.hpp"

#include <gtest/gtest.h>
#include <lcm/eventlog.h>

#include <algorithm>
#include <bargepilot/actuator_cmd_t.hpp>
#include <bargepilot/autopilot_status_t.hpp>
#include <bargepilot/heartbeat_t.hpp>
#include <bargepilot/route_t.hpp>
#include <bargepilot/sim_clock_t.hpp>
#include <bargepilot/target_list_t.hpp>
#include <bargepilot/vessel_state_t.hpp>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <lcm/lcm-cpp.hpp>
#include <string>
#include <vector>

#include "bargepilot/analysis/csv_export.hpp"
#include "bargepilot/analysis/performance_indices.hpp"
#include "bargepilot/analysis/summary_json.hpp"
#include "bargepilot/core/angles.hpp"
#include "synthetic_log.hpp"

namespace bargepilot::analysis {
namespace {

namespace fs = std::filesystem;
using namespace synthetic;

IndexOptions options() {
  IndexOptions o;
  o.own_draught_m = 2.5;
  o.own_length_m = 38.5;
  o.own_beam_m = 5.05;
  return o;
}

TEST(LogReader, RoundTripGivesTheSameIndices) {
  const Voyage v = make_voyage();
  const auto path = temp_log("roundtrip.lcmlog");
  {
    LogWriter w(path);
    write_voyage(w, v);
  }
  const auto res = read_log(path);
  EXPECT_TRUE(res.report.complete()) << res.report.summary();
  EXPECT_EQ(res.report.undecodable, 0);
  EXPECT_EQ(res.record.own.size(), v.own.size());
  EXPECT_EQ(res.record.autopilot.size(), v.status.size());
  ASSERT_EQ(res.record.targets.size(), 1u);
  EXPECT_EQ(res.record.targets[0].samples.size(), v.targets.size());
  ASSERT_EQ(res.record.routes.size(), 1u);
  // LCM_SELF_TEST (13 bytes, not a bargepilot message) and SIM_CLOCK are counted, never decoded.
  EXPECT_EQ(res.report.channels.at("LCM_SELF_TEST").ignored, 1);
  EXPECT_EQ(res.report.channels.at("SIM_CLOCK").ignored, static_cast<std::int64_t>(v.own.size()));

  const auto expected = compute_indices(record_of(v), options());
  const auto got = compute_indices(res.record, options());
  EXPECT_EQ(to_json(got).dump(), to_json(expected).dump());
  // And the numbers are the voyage's: 20 m CPA at 166.67 s, 600 m route at 3 m/s.
  // The own ship is 0.5 sin(0.05 t) m to starboard at the CPA time 1000/6 s; its lateral drift
  // there is 0.01 m/s, so the minimum moves by well under 1 cm.
  EXPECT_NEAR(got.targets.at(0).min_distance_m, 20.0 - 0.5 * std::sin(0.05 * 1000.0 / 6.0), 0.01);
  EXPECT_NEAR(got.nominal_time_s, 200.0, 1e-9);
  EXPECT_EQ(got.autopilot.deadline_misses, 2);
}

TEST(LogReader, ColavLateralOffsetReachesTheRecordAndTheCsv) {
  // The synthetic voyage holds a 10 m starboard shift for t in [140, 190) s (500 cycles at 10 Hz).
  const Voyage v = make_voyage();
  const auto path = temp_log("lateral.lcmlog");
  {
    LogWriter w(path);
    write_voyage(w, v);
  }
  const auto res = read_log(path);
  ASSERT_EQ(res.record.autopilot.size(), v.status.size());
  int shifted = 0;
  for (std::size_t k = 0; k < v.status.size(); ++k) {
    EXPECT_EQ(res.record.autopilot[k].colav_lateral_offset_m, v.status[k].colav_lateral_offset_m) << k;
    if (res.record.autopilot[k].colav_lateral_offset_m == 10.0) ++shifted;
  }
  EXPECT_EQ(shifted, 500);

  const auto dir = temp_log("lateral_csv");
  fs::remove_all(dir);
  write_csv(res.record, options(), dir);
  std::ifstream f(dir / "autopilot_status.csv");
  std::string line;
  ASSERT_TRUE(std::getline(f, line));
  std::vector<std::string> header;
  for (std::size_t a = 0, b; a <= line.size(); a = b + 1) {
    b = std::min(line.find(',', a), line.size());
    header.push_back(line.substr(a, b - a));
  }
  const auto col = std::find(header.begin(), header.end(), "colav_lateral_offset_m") - header.begin();
  ASSERT_LT(static_cast<std::size_t>(col), header.size()) << line;
  int rows = 0, csv_shifted = 0;
  while (std::getline(f, line)) {
    std::size_t a = 0;
    for (long c = 0; c < col; ++c) a = line.find(',', a) + 1;
    const double y = std::stod(line.substr(a, line.find(',', a) - a));
    EXPECT_TRUE(y == 0.0 || y == 10.0) << line;
    if (y == 10.0) ++csv_shifted;
    ++rows;
  }
  EXPECT_EQ(rows, static_cast<int>(v.status.size()));
  EXPECT_EQ(csv_shifted, 500);
}

TEST(LogReader, ReadsWhatTheLcmFileProviderWrote) {
  const auto path = temp_log("provider.lcmlog");
  {
    lcm::LCM lcm("file://" + path.string() + "?mode=w");
    ASSERT_TRUE(lcm.good());
    for (int k = 0; k < 50; ++k) {
      bargepilot::vessel_state_t s{};
      s.utime = k * 50000;
      s.vessel_id = k % 2 ? "own" : "t9";
      s.north_m = k;
      lcm.publish("VESSEL_STATE", &s);
    }
  }
  const auto res = read_log(path);
  EXPECT_TRUE(res.report.complete()) << res.report.summary();
  EXPECT_EQ(res.record.own.size(), 25u);
  ASSERT_EQ(res.record.other_vessels.size(), 1u);
  EXPECT_EQ(res.record.other_vessels[0].id, "t9");
}

TEST(LogReader, TruncatedLogIsAClearlyReportedPartialRead) {
  const Voyage v = make_voyage();
  const auto path = temp_log("truncated.lcmlog");
  std::vector<long> offsets;
  {
    LogWriter w(path);
    offsets = write_voyage(w, v);
  }
  const auto full = fs::file_size(path);
  fs::resize_file(path, full - 10);  // cut into the last event
  const auto res = read_log(path);
  EXPECT_TRUE(res.report.truncated);
  EXPECT_EQ(res.report.truncated_at_bytes, offsets.back());
  EXPECT_EQ(res.report.events, static_cast<std::int64_t>(offsets.size()) - 1);
  const std::string s = res.report.summary();
  EXPECT_NE(s.find(path.string()), std::string::npos) << s;
  EXPECT_NE(s.find(std::to_string(offsets.back())), std::string::npos) << s;
  EXPECT_NE(s.find("truncated"), std::string::npos) << s;
  // Everything before the cut is still there.
  EXPECT_EQ(res.record.own.size(), v.own.size());

  fs::resize_file(path, static_cast<std::uintmax_t>(offsets.back()) + 7);  // cut inside a header
  EXPECT_EQ(read_log(path).report.truncated_at_bytes, offsets.back());
}

TEST(LogReader, GarbageAndUndecodablePayloadsAreCountedAndSkipped) {
  const auto path = temp_log("garbage.lcmlog");
  bargepilot::vessel_state_t s{};
  s.vessel_id = "own";
  long corrupt_header_at = 0;
  {
    LogWriter w(path);
    s.utime = 0;
    w.msg("VESSEL_STATE", s);
    w.raw(std::vector<unsigned char>(37, 0x5A));  // 37 bytes of line noise between events
    s.utime = 100000;
    w.msg("VESSEL_STATE", s);
    w.event("VESSEL_STATE", std::vector<unsigned char>(60, 0x13), 200000);  // wrong hash
    // TARGETS with a valid hash but an absurd target count (2^31 - 1).
    bargepilot::target_list_t tl{};
    auto bytes = encode(tl);
    bytes[24] = 0x7F;
    bytes[25] = bytes[26] = bytes[27] = 0xFF;
    w.event("TARGETS", bytes, 300000);
    // A VESSEL_STATE whose id string claims length 0 (would be a negative length to the decoder).
    auto bad_string = encode(s);
    bad_string[8 + 8 + 8 + 3] = 0;
    w.event("VESSEL_STATE", bad_string, 350000);
    // An event header with an impossible channel length, then good events again.
    corrupt_header_at = w.event("VESSEL_STATE", encode(s), 400000);
    s.utime = 500000;
    w.msg("VESSEL_STATE", s);
    s.north_m = NAN;  // decodes, but no position
    s.utime = 600000;
    w.msg("VESSEL_STATE", s);
  }
  {  // corrupt the channel length of the event at corrupt_header_at (bytes 20..23 of the event)
    std::fstream f(path, std::ios::in | std::ios::out | std::ios::binary);
    f.seekp(corrupt_header_at + 20);
    const char big[4] = {0x00, 0x00, 0x13, static_cast<char>(0x88)};  // 5000
    f.write(big, 4);
  }
  const auto res = read_log(path);
  const auto& st = res.report.channels.at("VESSEL_STATE");
  EXPECT_EQ(res.record.own.size(), 3u);  // utime 0, 0.1 and 0.5 s
  EXPECT_EQ(st.undecodable, 2);
  EXPECT_EQ(st.invalid, 1);
  EXPECT_EQ(res.report.channels.at("TARGETS").undecodable, 1);
  EXPECT_TRUE(res.record.targets.empty());
  EXPECT_FALSE(res.report.truncated);
  EXPECT_GE(res.report.skipped_bytes, 37);
  ASSERT_GE(res.report.problems.size(), 2u);
  bool header_reported = false;
  for (const auto& p : res.report.problems)
    header_reported = header_reported || p.offset_bytes == corrupt_header_at;
  EXPECT_TRUE(header_reported) << res.report.summary();
}

TEST(LogReader, RouteThatIsNotOkIsIgnored) {
  const auto path = temp_log("route.lcmlog");
  {
    LogWriter w(path);
    bargepilot::route_t r{};
    r.status = "no_route";
    r.error = "goal on land";
    w.msg("ROUTE", r);
  }
  const auto res = read_log(path);
  EXPECT_TRUE(res.record.routes.empty());
  EXPECT_EQ(res.report.channels.at("ROUTE").ignored, 1);
}

TEST(LogReader, NotALogOrMissingFileThrows) {
  const auto path = temp_log("not_a_log.lcmlog");
  {
    std::ofstream f(path, std::ios::binary);
    for (int k = 0; k < 1000; ++k) f.put(static_cast<char>(k * 7));
  }
  EXPECT_THROW(read_log(path), LogReadError);
  EXPECT_THROW(read_log(temp_log("does_not_exist.lcmlog")), LogReadError);
  { std::ofstream f(temp_log("empty.lcmlog")); }
  EXPECT_THROW(read_log(temp_log("empty.lcmlog")), LogReadError);
}

}  // namespace
}  // namespace bargepilot::analysis
