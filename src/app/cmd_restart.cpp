//! Placeholder for `virial restart` until its owner lands it.
#include "app/commands.hpp"
#include "core/errors.hpp"

namespace virial::app {

void add_restart_command(CLI::App& root) {
  auto* cmd = root.add_subcommand("restart", "(not implemented yet)");
  cmd->callback([] { throw RuntimeFailure("'virial restart' is not implemented yet"); });
}

}  // namespace virial::app
