// stationkeep run: registered here; filled in by its issue.
#include "apps/commands.hpp"
#include "sk/core/error.hpp"

namespace sk::app {

void register_run(CLI::App& app) {
  auto* sub = app.add_subcommand("run", "(run: not implemented yet)");
  sub->allow_extras();
  sub->callback([] { throw sk::Error("the 'run' command is not implemented yet"); });
}

}  // namespace sk::app
