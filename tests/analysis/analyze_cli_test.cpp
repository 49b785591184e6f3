// `bargepilot analyze` end to end on logs written here: the JSON equals the library's indices,
// CSV and PNG files appear, and damaged input gives a clear result instead of a crash.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "bargepilot/analysis/log_reader.hpp"
#include "bargepilot/analysis/performance_indices.hpp"
#include "bargepilot/analysis/summary_json.hpp"
#include "synthetic_log.hpp"

namespace bargepilot::analysis {
namespace {

using namespace synthetic;

struct CliResult {
  int exit_code;
  std::string out;
};

CliResult run(const std::string& args) {
  // stderr joins stdout unless the caller discards it (for parsing --json output).
  const bool quiet = args.find("2>/dev/null") != std::string::npos;
  const std::string cmd =
      std::string(BARGEPILOT_BIN_DIR) + "/bargepilot analyze " + args + (quiet ? "" : " 2>&1");
  FILE* p = popen(cmd.c_str(), "r");
  if (!p) return {-1, ""};
  std::string out;
  std::array<char, 4096> buf;
  for (std::size_t n; (n = std::fread(buf.data(), 1, buf.size(), p)) > 0;) out.append(buf.data(), n);
  const int status = pclose(p);
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, out};
}

fs::path write_default_voyage(const std::string& name) {
  const auto path = temp_log(name);
  LogWriter w(path);
  write_voyage(w, make_voyage());
  return path;
}

TEST(AnalyzeCli, JsonEqualsTheLibraryIndices) {
  const auto log = write_default_voyage("cli.lcmlog");
  const CliResult r = run(log.string() + " --json --draught-m 2.5 --length-m 38.5 --beam-m 5.05 2>/dev/null");
  ASSERT_EQ(r.exit_code, 0) << r.out;
  const auto j = nlohmann::json::parse(r.out);
  IndexOptions o;
  o.own_draught_m = 2.5;
  o.own_length_m = 38.5;
  o.own_beam_m = 5.05;
  const auto expected = to_json(compute_indices(read_log(log).record, o));
  for (const char* k :
       {"kpi", "targets", "autopilot", "collisions", "groundings", "min_under_keel_clearance_m"}) {
    EXPECT_EQ(j[k], expected[k]) << k;
  }
  EXPECT_EQ(j["log"], log.string());
  EXPECT_TRUE(j["log_read"]["complete"].get<bool>());
}

TEST(AnalyzeCli, WritesCsvAndPlots) {
  const auto log = write_default_voyage("cli_plot.lcmlog");
  const auto dir = temp_log("cli_plots");
  fs::remove_all(dir);
  const fs::path python = fs::path(BARGEPILOT_SOURCE_DIR) / ".venv" / "bin" / "python";
  const bool plots = fs::exists(python);
  const CliResult r = run(log.string() + (plots ? " --plot " : " --csv ") + dir.string());
  ASSERT_EQ(r.exit_code, 0) << r.out;
  const fs::path csv = plots ? dir / "csv" : dir;
  std::ifstream own(csv / "own_state.csv");
  std::string line;
  int lines = 0;
  while (std::getline(own, line)) ++lines;
  EXPECT_EQ(lines, static_cast<int>(make_voyage().own.size()) + 1);  // header + one row per state
  EXPECT_TRUE(fs::exists(csv / "indices.json"));
  EXPECT_GT(fs::file_size(csv / "target_distance.csv"), 100u);
  if (!plots) GTEST_SKIP() << python << " not found: plots not checked";
  for (const char* png : {"trajectory.png", "heading.png", "actuators.png", "cross_track.png", "speed.png",
                          "target_distance.png"}) {
    std::ifstream f(dir / png, std::ios::binary);
    char sig[8] = {};
    f.read(sig, 8);
    EXPECT_EQ(std::string(sig + 1, 3), "PNG") << png;
  }
}

TEST(AnalyzeCli, TruncatedLogIsReportedAndStillAnalysed) {
  const auto log = write_default_voyage("cli_trunc.lcmlog");
  fs::resize_file(log, fs::file_size(log) - 5);
  const CliResult r = run(log.string() + " --json 2>/dev/null");
  ASSERT_EQ(r.exit_code, 0) << r.out;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_TRUE(j["log_read"]["truncated"].get<bool>());
  EXPECT_TRUE(j["kpi"]["actual_distance_m"].is_number());
  // Without --json the warning names the file.
  EXPECT_NE(run(log.string()).out.find(log.string()), std::string::npos);
}

TEST(AnalyzeCli, NotALogFailsWithTheFileName) {
  const auto path = temp_log("cli_not_a_log.txt");
  std::ofstream(path) << "hello, this is not an lcm log\n";
  const CliResult r = run(path.string());
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.out.find(path.string()), std::string::npos) << r.out;
}

}  // namespace
}  // namespace bargepilot::analysis
