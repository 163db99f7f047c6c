//! `virial run PARAMS.toml [--set KEY=VALUE]... [--out DIR] [--threads N] [--overwrite]`
#include <omp.h>

#include <string>
#include <vector>

#include "app/commands.hpp"
#include "core/errors.hpp"
#include "driver/params_file.hpp"
#include "driver/run.hpp"

namespace virial::app {

void add_run_command(CLI::App& root, const parallel::Communicator& world, int& status) {
  auto* cmd = root.add_subcommand(
      "run", "Run a simulation described by a TOML parameter file (docs/parameters.md)");
  struct Options {
    std::string params;
    std::vector<std::string> overrides;
    std::string out;
    int threads = 0;
    bool overwrite = false;
  };
  auto opt = std::make_shared<Options>();
  cmd->add_option("params", opt->params, "Parameter file (TOML)")->required();
  cmd->add_option("--set", opt->overrides,
                  "Override a parameter: section.key=value (repeatable), e.g. --set time.t_end=1");
  cmd->add_option("--out", opt->out, "Output directory (overrides [output] dir)");
  cmd->add_option("--threads", opt->threads, "OpenMP threads (default: all cores)")
      ->check(CLI::PositiveNumber);
  cmd->add_flag("--overwrite", opt->overwrite,
                "Start even if the output directory holds another run's outputs, deleting those "
                "first (snapshots, statistics.txt, sinks.txt, params-used.toml, restart/; other "
                "files are kept)");
  cmd->callback([opt, world, &status] {
    if (opt->threads > 0) omp_set_num_threads(opt->threads);
    driver::RunParams params = driver::parse_params(opt->params, opt->overrides);
    const std::string out = opt->out.empty() ? params.output.dir : opt->out;
    params.output.dir = out;
    status = driver::run_new(params, out, world, opt->overwrite);
  });
}

}  // namespace virial::app
