//! Placeholder for `virial ic` until its owner lands it.
#include "app/commands.hpp"
#include "core/errors.hpp"

namespace virial::app {

void add_ic_command(CLI::App& root) {
  auto* cmd = root.add_subcommand("ic", "(not implemented yet)");
  cmd->callback([] { throw RuntimeFailure("'virial ic' is not implemented yet"); });
}

}  // namespace virial::app
