//! Placeholder for `virial run` until its owner lands it.
#include "app/commands.hpp"
#include "core/errors.hpp"

namespace virial::app {

void add_run_command(CLI::App& root) {
  auto* cmd = root.add_subcommand("run", "(not implemented yet)");
  cmd->callback([] { throw RuntimeFailure("'virial run' is not implemented yet"); });
}

}  // namespace virial::app
