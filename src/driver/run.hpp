#pragma once
//! A whole run: initial conditions to t_end, with snapshots, statistics,
//! progress, checkpoints and clean stops on SIGTERM/SIGINT. The driver layer:
//! the files and the loop around integrate::Simulation, which knows none of them.
#include <string>

#include "driver/run_params.hpp"
#include "parallel/communicator.hpp"

namespace virial::driver {

//! The exit status of a run stopped by SIGTERM or SIGINT after writing its
//! checkpoint (docs/interface.md "Exit status"): `virial restart` continues it.
inline constexpr int kStoppedBySignal = 3;

//! Starts a new run from params.ic.file into out_dir, on the processes of
//! `comm` (each reads its share of the ICs; snapshots are then sets of
//! comm.size() files). An out_dir holding another run's outputs is refused
//! unless `overwrite`, which deletes them first (driver/output_dir.hpp).
//! Returns 0 at the end of the run, kStoppedBySignal after a stop.
int run_new(const RunParams& params, const std::string& out_dir, const parallel::Communicator& comm,
            bool overwrite = false);
//! Continues the run whose output directory is `dir` from dir/restart/ (a
//! run on P processes: with P processes, each from its own piece). Returns
//! as run_new does.
int run_restart(const std::string& dir, const parallel::Communicator& comm);

}  // namespace virial::driver
