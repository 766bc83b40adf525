// stationkeep propagate: registered here; filled in by its issue.
#include "apps/commands.hpp"
#include "sk/core/error.hpp"

namespace sk::app {

void register_propagate(CLI::App& app) {
  auto* sub = app.add_subcommand("propagate", "(propagate: not implemented yet)");
  sub->allow_extras();
  sub->callback([] { throw sk::Error("the 'propagate' command is not implemented yet"); });
}

}  // namespace sk::app
