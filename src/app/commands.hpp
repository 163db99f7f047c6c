#pragma once
//! Subcommand registration. Each src/app/cmd_<name>.cpp defines one
//! add_<name>_command that registers a CLI11 subcommand whose callback does
//! the work and throws virial::InputError (exit 2) or virial::RuntimeFailure
//! (exit 1) on failure; main() maps those to exit codes and messages.
#include <CLI/CLI.hpp>

#include "parallel/communicator.hpp"

namespace virial::app {

//! `virial ic PROBLEM [options] -o FILE.h5`
void add_ic_command(CLI::App& root);
//! `virial run PARAMS.toml [--set KEY=VALUE]... [--out DIR] [--threads N] [--overwrite]`,
//! on the processes of `world` (one without mpirun). The run's exit status (0,
//! or driver::kStoppedBySignal after a stop by signal) goes to `status`.
void add_run_command(CLI::App& root, const parallel::Communicator& world, int& status);
//! `virial restart DIR` (with as many processes as the run had); `status` as for run.
void add_restart_command(CLI::App& root, const parallel::Communicator& world, int& status);
//! `virial forces IN.h5 -o OUT.h5 [--direct] [--theta X] [--softening EPS] [--G G]`
void add_forces_command(CLI::App& root);
//! `virial info FILE.h5`
void add_info_command(CLI::App& root);
//! `virial render SNAPSHOT... -o IMAGE.png [--quantity Q] [--slice] [--axis x|y|z] ...`
void add_render_command(CLI::App& root);
//! `virial fof SNAPSHOT -o GROUPS.h5 [--linking-length 0.2] [--min-members 20] [--types 1]`
void add_fof_command(CLI::App& root);

}  // namespace virial::app
