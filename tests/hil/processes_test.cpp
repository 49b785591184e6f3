// The three processes start on an isolated LCM URL (own multicast port, ttl=0), each is seen
// through its heartbeat within 3 s, and each exits 0 within 2 s of SIGTERM.
#include <gtest/gtest.h>

#include <csignal>
#include <filesystem>
#include <fstream>
#include <memory>
#include <sstream>

#include "support/bus_monitor.hpp"
#include "support/process.hpp"

namespace bargepilot::tools {
namespace {

std::string read_file(const std::string& path) {
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

TEST(HilProcesses, AllThreeStartBeatAndStopCleanly) {
  setenv("BARGEPILOT_BIN_DIR", BARGEPILOT_BIN_DIR, 1);
  const std::string url = isolated_lcm_url();
  const auto dir = std::filesystem::temp_directory_path() / ("bp_hil_" + std::to_string(getpid()));
  std::filesystem::remove_all(dir);  // a pid can repeat across runs; logs are appended to
  std::filesystem::create_directories(dir);

  LcmNode node(url, "hil-test");
  BusMonitor mon(node);

  std::vector<std::unique_ptr<ChildProcess>> procs;
  for (const std::string role : {"plant", "planner", "autopilot"}) {
    const std::string cfg = std::string(BARGEPILOT_SOURCE_DIR) + "/configs/" + role + ".yaml";
    procs.push_back(std::make_unique<ChildProcess>(
        role, std::vector<std::string>{find_program("bargepilot-" + role), "--config", cfg, "--lcm-url", url},
        (dir / (role + ".log")).string()));
  }
  const double t0 = monotonic_s();
  while (monotonic_s() - t0 < 3.0 && !(mon.seen("plant") && mon.seen("planner") && mon.seen("autopilot"))) {
    node.handle_for(20);
  }
  for (const auto& p : procs) {
    EXPECT_TRUE(mon.seen(p->name())) << p->name() << " sent no heartbeat within 3 s; its log:\n"
                                     << read_file((dir / (p->name() + ".log")).string());
    EXPECT_TRUE(p->running()) << p->name() << " exited early with " << p->exit_status().value_or(-1);
  }
  for (const auto& p : procs) p->signal(SIGTERM);
  const double t1 = monotonic_s();
  for (const auto& p : procs) {
    const auto st = p->wait_for(2.0 - (monotonic_s() - t1));
    ASSERT_TRUE(st.has_value()) << p->name() << " did not exit within 2 s of SIGTERM";
    EXPECT_EQ(*st, 0) << p->name() << " exit status; its log:\n"
                      << read_file((dir / (p->name() + ".log")).string());
  }
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace bargepilot::tools
