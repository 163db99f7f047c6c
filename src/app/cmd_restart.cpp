//! `virial restart DIR`: continue a run from DIR/restart/.
#include <omp.h>

#include <string>

#include "app/commands.hpp"
#include "core/errors.hpp"
#include "driver/run.hpp"

namespace virial::app {

void add_restart_command(CLI::App& root, const parallel::Communicator& world, int& status) {
  auto* cmd = root.add_subcommand(
      "restart",
      "Continue a run from the checkpoint in DIR/restart/ (DIR: the run's output folder)");
  auto dir = std::make_shared<std::string>();
  auto threads = std::make_shared<int>(0);
  cmd->add_option("dir", *dir, "Output directory of the run")->required();
  cmd->add_option("--threads", *threads, "OpenMP threads (default: all cores)")
      ->check(CLI::PositiveNumber);
  cmd->callback([dir, threads, world, &status] {
    if (*threads > 0) omp_set_num_threads(*threads);
    status = driver::run_restart(*dir, world);
  });
}

}  // namespace virial::app
