#pragma once
//! Snapshots written and read by many processes: one file per process with
//! GADGET's NumFilesPerSnapshot convention (NAME.0.hdf5 ... NAME.(P-1).hdf5),
//! read back by any number of processes, each reading its share of the rows
//! (HDF5 sets and N-GenIC's multi-file GADGET binaries alike).
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "io/snapshot.hpp"
#include "io/snapshot_files.hpp"
#include "parallel/communicator.hpp"

namespace virial::parallel {

// Finding a snapshot's files is part of reading (io/snapshot_files.hpp).
using io::find_snapshot_files;
using io::piece_path;
using io::SnapshotFiles;

//! Writes all processes' particles as one snapshot. One process: `path`,
//! exactly as io::write_snapshot. P > 1: process r writes
//! io::written_piece_path(path, r, P) ("NAME.h5" -> "NAME.r.hdf5"),
//! NumFilesPerSnapshot = P, NumPart_ThisFile its own counts, NumPart_Total
//! the sums; every file atomically (temp + rename). A failure on any process
//! is thrown on every process (run_collectively); pieces already
//! renamed into place by the others are then removed. A file `path` itself
//! (from a run on one process) is removed, so it cannot shadow the set. Collective.
template <int Dim>
void write_snapshot_set(const Communicator& comm, const std::string& path,
                        const ParticleStore<Dim>& store, const Box<Dim>& box,
                        const io::SnapshotMeta& meta);

//! Writes all processes' particles as one file `path`: every process sends
//! its particles to process 0 (parallel/exchange.hpp send_copies), which
//! writes them with io::write_snapshot, in rank order. Process 0's memory
//! holds every particle once more while it writes. A failure is thrown on
//! every process. Collective.
template <int Dim>
void write_snapshot_gathered(const Communicator& comm, const std::string& path,
                             const ParticleStore<Dim>& store, const Box<Dim>& box,
                             const io::SnapshotMeta& meta);

//! Reads a snapshot of one or many files (written by any number of
//! processes) on comm.size() processes: of each particle type's rows in file
//! order, process r reads rows [N_t r / P, N_t (r + 1) / P). Process 0 finds
//! the files and tells the others. Gas first in the store. Validated as
//! read_particles validates, IDs unique over all processes. Errors are thrown
//! on every process alike. The particles are not in their domains yet
//! (redistribute). Collective.
template <int Dim>
io::Loaded<Dim> read_snapshot_set(const Communicator& comm, const std::string& path);

}  // namespace virial::parallel
