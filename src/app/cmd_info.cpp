//! Placeholder for `virial info` until its owner lands it.
#include "app/commands.hpp"
#include "core/errors.hpp"

namespace virial::app {

void add_info_command(CLI::App& root) {
  auto* cmd = root.add_subcommand("info", "(not implemented yet)");
  cmd->callback([] { throw RuntimeFailure("'virial info' is not implemented yet"); });
}

}  // namespace virial::app
