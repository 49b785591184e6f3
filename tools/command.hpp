// Subcommands of the `bargepilot` command line register themselves here, one file each under
// tools/commands/. A command's callback throws on failure; main prints the message and exits 1.
#pragma once

#include <CLI/CLI.hpp>
#include <functional>
#include <vector>

namespace bargepilot::tools {

/// Adds one subcommand to the app. `exit_code` may be set by the command (e.g. 2 for "IMO fail").
using CommandRegistration = std::function<void(CLI::App& app, int& exit_code)>;

std::vector<CommandRegistration>& command_registry();

struct RegisterCommand {
  explicit RegisterCommand(CommandRegistration r) { command_registry().push_back(std::move(r)); }
};

}  // namespace bargepilot::tools

#define BARGEPILOT_CONCAT_INNER(a, b) a##b
#define BARGEPILOT_CONCAT(a, b) BARGEPILOT_CONCAT_INNER(a, b)
/// Use once per command file at namespace scope: BARGEPILOT_REGISTER_COMMAND(register_fn);
#define BARGEPILOT_REGISTER_COMMAND(fn) \
  static const ::bargepilot::tools::RegisterCommand BARGEPILOT_CONCAT(bargepilot_cmd_, __LINE__) { fn }
