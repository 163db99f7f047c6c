//! Placeholder for `virial forces` until its owner lands it.
#include "app/commands.hpp"
#include "core/errors.hpp"

namespace virial::app {

void add_forces_command(CLI::App& root) {
  auto* cmd = root.add_subcommand("forces", "(not implemented yet)");
  cmd->callback([] { throw RuntimeFailure("'virial forces' is not implemented yet"); });
}

}  // namespace virial::app
