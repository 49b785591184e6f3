// The HIL tests' way of running the `bargepilot` CLI (run, analyze) and reading its JSON summary.
#pragma once

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "support/process.hpp"

namespace bargepilot::tools::hil {

namespace fs = std::filesystem;
using nlohmann::json;

inline std::string slurp(const std::string& path) {
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// Runs the `bargepilot` CLI; returns the last JSON object it printed (stdout and stderr share a file).
inline json run_cli(const std::vector<std::string>& args, const std::string& tag, double timeout_s = 600) {
  setenv("BARGEPILOT_BIN_DIR", BARGEPILOT_BIN_DIR, 1);
  const fs::path dir = fs::temp_directory_path() / ("bp_hil_" + tag + "_" + std::to_string(getpid()));
  fs::remove_all(dir);  // a pid can repeat across runs; the output file is appended to
  fs::create_directories(dir);
  const std::string out = (dir / "cli.out").string();
  std::vector<std::string> argv{find_program("bargepilot")};
  argv.insert(argv.end(), args.begin(), args.end());
  ChildProcess p("bargepilot", argv, out);
  const auto st = p.wait_for(timeout_s);
  if (!st) p.terminate(2.0);
  const std::string text = slurp(out);
  // The JSON object starts at the first line that begins with '{' (one line or pretty-printed).
  json j;
  const auto pos = text.front() == '{' ? 0 : text.find("\n{");
  if (pos != std::string::npos) {
    std::string tail = text.substr(pos == 0 ? 0 : pos + 1);
    j = json::parse(tail.substr(0, tail.rfind('}') + 1), nullptr, false);
  }
  EXPECT_TRUE(st.has_value()) << "bargepilot " << args.front() << " did not finish within " << timeout_s
                              << " s";
  EXPECT_TRUE(j.is_object()) << "no JSON summary; output:\n" << text;
  return j.is_object() ? j : json::object();
}

inline json run_scenario_file(const std::string& scenario, const std::string& tag,
                              std::vector<std::string> extra = {}) {
  const fs::path dir = fs::temp_directory_path() / ("bp_hil_run_" + tag + "_" + std::to_string(getpid()));
  fs::remove_all(dir);
  std::vector<std::string> args{"run", scenario, "--json", "--quiet", "--run-dir", dir.string()};
  args.insert(args.end(), extra.begin(), extra.end());
  return run_cli(args, tag);
}

inline std::string why(const json& s) { return s.dump(2).substr(0, 4000); }

}  // namespace bargepilot::tools::hil
