// stationkeep: the command-line tool. Subcommands: run (station keeping), propagate, conjunction.
#include <fmt/core.h>

#include <exception>

#include "apps/commands.hpp"
#include "sk/core/error.hpp"

int main(int argc, char** argv) {
  CLI::App app{"stationkeep — satellite station keeping and collision avoidance"};
  app.set_version_flag("--version", std::string("stationkeep ") + SK_VERSION);
  app.require_subcommand(0, 1);
  sk::app::register_run(app);
  sk::app::register_propagate(app);
  sk::app::register_conjunction(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {  // also CLI::RuntimeError thrown by a handler for its exit code
    return app.exit(e);
  } catch (const sk::InputError& e) {
    fmt::print(stderr, "stationkeep: input error: {}\n", e.what());
    return sk::app::exit_input_error;
  } catch (const std::exception& e) {
    fmt::print(stderr, "stationkeep: error: {}\n", e.what());
    return sk::app::exit_failure;
  }
  if (app.get_subcommands().empty()) {
    fmt::print("{}", app.help());
    return sk::app::exit_ok;
  }
  return sk::app::exit_ok;
}
