// stationkeep conjunction: registered here; filled in by its issue.
#include "apps/commands.hpp"
#include "sk/core/error.hpp"

namespace sk::app {

void register_conjunction(CLI::App& app) {
  auto* sub = app.add_subcommand("conjunction", "(conjunction: not implemented yet)");
  sub->allow_extras();
  sub->callback([] { throw sk::Error("the 'conjunction' command is not implemented yet"); });
}

}  // namespace sk::app
