#pragma once
//! Snapshots written and read by many processes: one file per process with
//! GADGET's NumFilesPerSnapshot convention (NAME.0.h5 ... NAME.(P-1).h5), read
//! back by any number of processes, each reading its share of the rows.
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "io/snapshot.hpp"
#include "parallel/communicator.hpp"

namespace virial::parallel {

//! File i of an n-file snapshot called `path`: "NAME.h5" -> "NAME.i.h5" (also
//! for .hdf5; other names get ".i" appended); `path` itself when n == 1.
std::string piece_path(const std::string& path, int i, int n);

//! Writes all processes' particles as one snapshot. One process: `path`,
//! exactly as io::write_snapshot. P > 1: process r writes piece_path(path, r, P),
//! NumFilesPerSnapshot = P, NumPart_ThisFile its own counts, NumPart_Total
//! the sums; every file atomically (temp + rename). A failure on any process
//! is thrown on every process (run_collectively); pieces already
//! renamed into place by the others are then removed. A file `path` itself
//! (from a run on one process) is removed, so it cannot shadow the set. Collective.
template <int Dim>
void write_snapshot_set(const Communicator& comm, const std::string& path,
                        const ParticleStore<Dim>& store, const Box<Dim>& box,
                        const io::SnapshotMeta& meta);

//! The files of one snapshot and their particles per type.
struct SnapshotFiles {
  std::vector<std::string> paths;                    //!< in file order
  std::vector<std::array<std::uint64_t, 6>> counts;  //!< NumPart_ThisFile of each
  std::array<std::uint64_t, 6> total{};              //!< over all files
};

//! Finds a snapshot's files: `path` when it is a single file; all pieces when
//! `path` is one piece (NAME.i.h5, NumFilesPerSnapshot > 1) or NAME.h5 does not
//! exist but NAME.0.h5 does. Checks that every piece exists, has the same
//! NumFilesPerSnapshot and that the counts add up to NumPart_Total; throws
//! InputError naming the file otherwise. Not collective.
SnapshotFiles find_snapshot_files(const std::string& path);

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
