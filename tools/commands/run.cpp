// `bargepilot run SCENARIO.yaml`: the whole stack on one voyage, then its summary.
#include <iostream>

#include "command.hpp"
#include "support/orchestrator.hpp"

namespace bargepilot::tools {
namespace {

void register_run(CLI::App& app, int& exit_code) {
  auto* cmd = app.add_subcommand("run", "run a scenario with the real processes and print its summary");
  auto o = std::make_shared<RunOptions>();
  auto json_out = std::make_shared<bool>(false);
  cmd->add_option("scenario", o->scenario_file, "scenario file (configs/scenarios/*.yaml)")
      ->required()
      ->check(CLI::ExistingFile);
  cmd->add_flag("--realtime", o->realtime, "run in real time instead of lockstep");
  cmd->add_option("--log", o->log_file, "where to record the .lcmlog (default: <run folder>/run.lcmlog)");
  cmd->add_option("--run-dir", o->run_dir, "run folder (default: runs/<scenario>-<time>)");
  cmd->add_option("--set", o->overrides, "override a scenario key: KEY=VALUE (repeatable)");
  cmd->add_flag("--json", *json_out, "print the summary as one JSON object");
  cmd->add_flag("--quiet", o->quiet, "no progress lines on stderr");
  cmd->add_flag("--in-process", o->in_process,
                "host planner, autopilot and plant in this process on memq:// (same lockstep, same summary)");
  cmd->add_option("--lcm-url", o->lcm_url,
                  "the run's LCM URL, to attach lcm-spy or a logger before it starts (default: an isolated "
                  "udpm URL; with --in-process only memq:// is accepted)");
  cmd->add_flag("--spy", o->spy, "start lcm-spy (scripts/spy.sh) on the run's URL (multi-process runs)");
  cmd->callback([o, json_out, &exit_code] {
    const auto summary = run_scenario(*o);
    if (*json_out) {
      std::cout << summary.dump() << "\n";
    } else {
      std::cout << format_summary(summary);
    }
    const std::string outcome = summary.value("outcome", "error");
    exit_code = outcome == "arrived" ? 0 : (outcome == "error" ? 1 : 3);
  });
}

BARGEPILOT_REGISTER_COMMAND(register_run);

}  // namespace
}  // namespace bargepilot::tools
