// The subcommands of the stationkeep tool; each lives in its own apps/cmd_<name>.cpp and registers
// itself on the CLI11 application. A handler reports its exit code by throwing CLI::RuntimeError
// with it (or returns normally for exit_ok); errors are thrown and mapped to codes in main.cpp.
#pragma once

#include <CLI/CLI.hpp>

#include <cstdint>
#include <string>

namespace sk::app {

// Exit codes shared by all subcommands (listed by `stationkeep --help`, exit_codes_help below).
inline constexpr int exit_ok = 0;
inline constexpr int exit_internal_error = 1;  // a fault of stationkeep itself, or a failed computation
inline constexpr int exit_input_error = 2;     // bad file, bad option or argument, unwritable output
inline constexpr int exit_partial = 3;         // a batch where some inputs failed (each one reported)
inline constexpr int exit_design_not_met = 4;  // `collocation design`: a constraint of the design is not met
// A run stopped by SIGINT or SIGTERM ends by that signal (the shell reports 128 + signal number:
// 130, 143) after removing its temporary output.

inline constexpr const char* exit_codes_help =
    "Exit codes:\n"
    "  0  success\n"
    "  1  internal error (a fault of stationkeep: please report it) or a computation that failed\n"
    "  2  input error: a bad file, option or argument, or an output directory that cannot be written;\n"
    "     the message names the file, line and key\n"
    "  3  partial: some inputs of a batch (e.g. some CDMs) failed; the others were processed\n"
    "  4  collocation design: a constraint is not met (each margin printed)\n"
    "  130/143  interrupted by SIGINT/SIGTERM; no partial results are left\n";

// A whole decimal number in [lo, hi] given to `option`: no sign, no exponent, no wrap-around (so
// "-1" is not 2^64−1, "" and "1e20" are refused); InputError naming the option otherwise.
std::uint64_t parse_count(const std::string& text, const char* option, std::uint64_t lo, std::uint64_t hi);

void register_run(CLI::App& app);
void register_propagate(CLI::App& app);
void register_conjunction(CLI::App& app);
void register_report(CLI::App& app);  // apps/cmd_report.cpp (issue #18)
void register_collocation(CLI::App& app);  // apps/cmd_collocation.cpp (issue #14)
void register_campaign(CLI::App& app);  // apps/cmd_campaign.cpp (issue #19)
void register_cam(CLI::App& app);     // apps/cmd_cam.cpp (issue #15; added by cam)
void register_da(CLI::App& app);      // apps/cmd_da.cpp (issue #13; added by dalaw)

}  // namespace sk::app
