// stationkeep: the command-line tool. Subcommands: run (station keeping), propagate, conjunction.
// Every failure ends here and is mapped to the exit codes of apps/commands.hpp; messages go
// through sk::printable so that bytes from a hostile file never reach the terminal raw.
#include <fmt/core.h>

#include <exception>
#include <new>

#include "apps/commands.hpp"
#include "sk/core/error.hpp"
#include "sk/core/input_file.hpp"

namespace {

void report(const char* kind, const char* what) {
  fmt::print(stderr, "stationkeep: {}: {}\n", kind, sk::printable(what, 2000));
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"stationkeep — satellite station keeping and collision avoidance"};
  app.set_version_flag("--version", std::string("stationkeep ") + SK_VERSION);
  app.require_subcommand(0, 1);
  app.footer(sk::app::exit_codes_help);
  sk::app::register_run(app);
  sk::app::register_propagate(app);
  sk::app::register_conjunction(app);
  sk::app::register_report(app);  // issue #18
  sk::app::register_collocation(app);  // issue #14
  sk::app::register_campaign(app);  // [campaign] issue #19
  sk::app::register_cam(app);     // issue #15 (added by cam)
  sk::app::register_da(app);      // issue #13 (added by dalaw)
  try {
    app.parse(argc, argv);
  } catch (const CLI::RuntimeError& e) {  // a handler's exit code (e.g. exit_partial)
    return e.get_exit_code();
  } catch (const CLI::ParseError& e) {
    // --help and --version come here with code 0; every command-line error gets exit_input_error
    // instead of CLI11's own codes (104–114).
    const int code = app.exit(e);
    return code == 0 ? sk::app::exit_ok : sk::app::exit_input_error;
  } catch (const sk::InputError& e) {
    report("input error", e.what());
    return sk::app::exit_input_error;
  } catch (const sk::InternalError& e) {
    report("internal error (please report)", e.what());
    return sk::app::exit_internal_error;
  } catch (const std::bad_alloc&) {
    report("error", "out of memory");
    return sk::app::exit_internal_error;
  } catch (const std::exception& e) {
    report("error", e.what());
    return sk::app::exit_internal_error;
  }
  if (app.get_subcommands().empty()) {
    fmt::print("{}", app.help());
    return sk::app::exit_ok;
  }
  return sk::app::exit_ok;
}
