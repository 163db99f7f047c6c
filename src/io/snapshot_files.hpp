#pragma once
//! The files of one snapshot: a single file, or a set of pieces following
//! GADGET's NumFilesPerSnapshot convention (NAME.0.hdf5 ... NAME.(n-1).hdf5;
//! N-GenIC's GADGET binaries NAME.0 ... NAME.(n-1); pieces ending in .h5 are
//! read too). Every reader (io::read_particles, io::inspect, the parallel
//! reader) finds a snapshot's files here, so a set is a property of reading.
#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace virial::io {

//! File i of an n-file snapshot called `path`, keeping its extension:
//! "NAME.h5" -> "NAME.i.h5", "NAME.hdf5" -> "NAME.i.hdf5", other names get
//! ".i" appended; `path` itself when n == 1.
std::string piece_path(const std::string& path, int i, int n);

//! The name a writer gives file i of an n-file set called `path`: GADGET-4's
//! and SWIFT's "NAME.i.hdf5" (what yt and GADGET tools look for) whether
//! `path` ends in .h5 or .hdf5; `path` itself when n == 1.
std::string written_piece_path(const std::string& path, int i, int n);

//! The files of one snapshot and their particles per type.
struct SnapshotFiles {
  std::vector<std::string> paths;                    //!< in file order
  std::vector<std::array<std::uint64_t, 6>> counts;  //!< NumPart_ThisFile of each
  std::array<std::uint64_t, 6> total{};              //!< over all files
  bool hdf5 = true;                                  //!< false: GADGET binaries
};

//! Finds a snapshot's files from `path`: the file itself when it is a single
//! file (NumFilesPerSnapshot = 1); all pieces when `path` is one piece
//! (NAME.i.hdf5, NAME.i.h5 or NAME.i with NumFilesPerSnapshot = n > 1), or
//! when `path` does not exist and is a set's stem (NAME, NAME.hdf5 or
//! NAME.h5 with a first piece NAME.0.hdf5, NAME.0.h5 or NAME.0). Checks that
//! every piece exists, is of the same format, says the same
//! NumFilesPerSnapshot, Time, BoxSize and Dimension, and that the counts add
//! up to NumPart_Total; throws InputError naming the piece otherwise. Reads
//! headers only.
SnapshotFiles find_snapshot_files(const std::string& path);

}  // namespace virial::io
