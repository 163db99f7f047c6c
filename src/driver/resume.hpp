#pragma once
//! What `virial restart` reads back: the checkpoint of the run (one file, or
//! one piece per process) and statistics.txt up to the checkpoint's step.
#include <string>

#include "core/box.hpp"
#include "core/particle_store.hpp"
#include "io/checkpoint.hpp"
#include "parallel/communicator.hpp"

namespace virial::driver {

//! Where process r of P keeps its checkpoint: DIR/restart/process-R-of-P
//! (io::write_checkpoint adds its own restart/checkpoint.h5 below).
std::string checkpoint_piece(const std::string& dir, int r, int P);

//! Reads the checkpoint of the run in `dir` into store and box: on one
//! process DIR/restart/checkpoint.h5, on several each process's piece, all of
//! one step. When a main file is unreadable the previous checkpoint is used,
//! on every process together (each piece's checkpoint.prev.h5 is of the same
//! step), and process 0 prints a warning naming both files and their steps.
//! Collective; throws InputError on every process when no checkpoint can be used.
template <int Dim>
io::CheckpointState read_run_checkpoint(const std::string& dir, const parallel::Communicator& comm,
                                        ParticleStore<Dim>& store, Box<Dim>& box);

//! Keeps the rows of the statistics file at `path` up to `step` and drops
//! the later ones (a run killed without warning may have logged steps past
//! its last checkpoint; the restarted run logs them again). A last line that
//! is not a whole row (the run was killed while writing it) is dropped with a
//! warning on stderr; a garbled line before the last is an InputError naming
//! the file and the line. A missing file is left missing.
void truncate_statistics(const std::string& path, std::uint64_t step);

}  // namespace virial::driver
