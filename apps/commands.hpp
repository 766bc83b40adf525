// The subcommands of the stationkeep tool; each lives in its own apps/cmd_<name>.cpp and registers
// itself on the CLI11 application. A handler returns the process exit code.
#pragma once

#include <CLI/CLI.hpp>

namespace sk::app {

// Exit codes shared by all subcommands.
inline constexpr int exit_ok = 0;
inline constexpr int exit_input_error = 2;   // bad file, bad option value
inline constexpr int exit_failure = 1;       // a computation failed

void register_run(CLI::App& app);
void register_propagate(CLI::App& app);
void register_conjunction(CLI::App& app);

}  // namespace sk::app
