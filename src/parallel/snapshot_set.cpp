//! Multi-file snapshots for many processes (parallel/snapshot_set.hpp).
#include "parallel/snapshot_set.hpp"

#include <cstdio>
#include <cstring>

#include "core/dims.hpp"
#include "core/errors.hpp"
#include "io/file_util.hpp"
#include "parallel/collective.hpp"
#include "parallel/unique_ids.hpp"

namespace virial::parallel {

namespace {

// "NAME.h5" -> ("NAME", ".h5"); other names keep no extension.
std::pair<std::string, std::string> split_extension(const std::string& path) {
  for (const char* ext : {".h5", ".hdf5"}) {
    const std::size_t n = std::strlen(ext);
    if (path.size() > n && path.compare(path.size() - n, n, ext) == 0)
      return {path.substr(0, path.size() - n), ext};
  }
  return {path, ""};
}

// "NAME.i.h5" -> "NAME.h5" (the set's name), or "" when path is not a piece name.
std::string set_name_of_piece(const std::string& path) {
  const auto [stem, ext] = split_extension(path);
  const std::size_t dot = stem.find_last_of('.');
  if (dot == std::string::npos || dot + 1 == stem.size()) return "";
  for (std::size_t k = dot + 1; k < stem.size(); ++k)
    if (stem[k] < '0' || stem[k] > '9') return "";
  return stem.substr(0, dot) + ext;
}

std::string quoted(const std::string& s) {
  return "'" + s + "'";
}

}  // namespace

std::string piece_path(const std::string& path, int i, int n) {
  if (n == 1) return path;
  const auto [stem, ext] = split_extension(path);
  return stem + "." + std::to_string(i) + ext;
}

template <int Dim>
void write_snapshot_set(const Communicator& comm, const std::string& path,
                        const ParticleStore<Dim>& store, const Box<Dim>& box,
                        const io::SnapshotMeta& meta) {
  const int P = comm.size();
  if (P == 1) {
    io::write_snapshot(path, store, box, meta);
    return;
  }
  io::FilePiece piece;
  piece.num_files = P;
  piece.total[0] = store.count(ParticleType::Gas);
  piece.total[1] = store.count(ParticleType::Collisionless);
  comm.allreduce(std::span<std::uint64_t>(piece.total), Op::Sum);
  const std::string mine = piece_path(path, comm.rank(), P);
  try {
    run_collectively(comm, [&] { io::write_snapshot_piece(mine, store, box, meta, piece); });
  } catch (...) {
    std::remove(mine.c_str());  // a set with a missing piece is no snapshot
    throw;
  }
  // A single file of the same name (from a run on one process) would shadow
  // the set when it is read back by that name.
  if (comm.is_root()) std::remove(path.c_str());
}

SnapshotFiles find_snapshot_files(const std::string& path) {
  SnapshotFiles out;
  std::string set = path;
  int n = 0;
  if (io::file_exists(path)) {
    const io::FileSummary f = io::inspect_piece(path);
    if (f.num_files == 1) {
      out.paths = {path};
      out.counts = {f.count};
      out.total = f.count;
      return out;
    }
    set = set_name_of_piece(path);
    if (set.empty())
      throw InputError("file " + quoted(path) + " is one of " + std::to_string(f.num_files) +
                       " files of a snapshot (NumFilesPerSnapshot) but its name is not "
                       "NAME.<i>.h5; rename the files NAME.0.h5 ... NAME." +
                       std::to_string(f.num_files - 1) + ".h5");
    n = f.num_files;
  } else {
    const std::string first = piece_path(path, 0, 2);
    if (!io::file_exists(first))
      throw InputError("cannot open " + quoted(path) + ": no such file, nor the first file " +
                       quoted(first) + " of a multi-file snapshot (check the path)");
    n = io::inspect_piece(first).num_files;
  }
  for (int i = 0; i < n; ++i) {
    const std::string p = piece_path(set, i, n);
    if (!io::file_exists(p))
      throw InputError("snapshot " + quoted(set) + " has " + std::to_string(n) +
                       " files (NumFilesPerSnapshot) but " + quoted(p) +
                       " is missing (copy every file of the snapshot)");
    const io::FileSummary f = io::inspect_piece(p);
    if (f.num_files != n)
      throw InputError("file " + quoted(p) + " says NumFilesPerSnapshot = " +
                       std::to_string(f.num_files) + " but " + quoted(piece_path(set, 0, n)) +
                       " says " + std::to_string(n) + " (files of different snapshots?)");
    if (i == 0) out.total = f.count_total;
    out.paths.push_back(p);
    out.counts.push_back(f.count);
  }
  for (int t = 0; t < 6; ++t) {
    std::uint64_t sum = 0;
    for (const auto& c : out.counts) sum += c[t];
    if (sum != out.total[t])
      throw InputError("snapshot " + quoted(set) + ": the files hold " + std::to_string(sum) +
                       " particles of type " + std::to_string(t) + " but NumPart_Total says " +
                       std::to_string(out.total[t]) + " (a file is missing or from another run)");
  }
  return out;
}

template <int Dim>
io::Loaded<Dim> read_snapshot_set(const Communicator& comm, const std::string& path) {
  // Process 0 finds the files; the list travels as counts, then the names.
  SnapshotFiles files;
  run_collectively(comm, [&] {
    if (comm.is_root()) files = find_snapshot_files(path);
  });
  std::uint64_t n = files.paths.size();
  comm.broadcast_bytes(&n, sizeof n, 0);
  files.counts.resize(n);
  comm.broadcast_bytes(files.counts.data(), n * sizeof(files.counts[0]), 0);
  std::string names;
  for (const auto& p : files.paths) names += p + '\0';
  std::uint64_t len = names.size();
  comm.broadcast_bytes(&len, sizeof len, 0);
  names.resize(len);
  comm.broadcast_bytes(names.data(), len, 0);
  files.paths.clear();
  for (std::size_t a = 0; a < names.size();) {
    const std::size_t b = names.find('\0', a);
    files.paths.push_back(names.substr(a, b - a));
    a = b + 1;
  }
  if (comm.size() == 1 && n == 1) return io::read_particles<Dim>(files.paths.front());  // as ever
  // This process's rows of each type's sequence, cut into the files' parts.
  const auto P = static_cast<std::uint64_t>(comm.size()),
             r = static_cast<std::uint64_t>(comm.rank());
  std::array<std::uint64_t, 6> total{}, lo{}, hi{};
  for (const auto& c : files.counts)
    for (int t = 0; t < 6; ++t) total[t] += c[t];
  for (int t = 0; t < 6; ++t) {
    lo[t] = total[t] / P * r + total[t] % P * r / P;
    hi[t] = total[t] / P * (r + 1) + total[t] % P * (r + 1) / P;
  }
  std::vector<io::FilePart> parts;
  std::array<std::uint64_t, 6> start{};  // first global row of each type in file f
  for (std::size_t f = 0; f < n; ++f) {
    io::FilePart part{files.paths[f], {}};
    bool any = false;
    for (int t = 0; t < 6; ++t) {
      const std::uint64_t a = std::max(lo[t], start[t]),
                          b = std::min(hi[t], start[t] + files.counts[f][t]);
      if (b > a) {
        part.rows.first[t] = a - start[t];
        part.rows.count[t] = b - a;
        any = true;
      }
      start[t] += files.counts[f][t];
    }
    if (any) parts.push_back(std::move(part));
  }
  io::Loaded<Dim> out;
  run_collectively(comm, [&] {
    // Processes with no rows still need the header: read no rows of file 0.
    if (parts.empty()) parts.push_back({files.paths.front(), {}});
    out = io::read_particle_parts<Dim>(parts);
  });
  check_unique_ids(comm, out.store.id, "snapshot '" + path + "'");
  return out;
}

#define VIRIAL_INSTANTIATE(D)                                                  \
  template void write_snapshot_set<D>(const Communicator&, const std::string&, \
                                      const ParticleStore<D>&, const Box<D>&,  \
                                      const io::SnapshotMeta&);                \
  template io::Loaded<D> read_snapshot_set<D>(const Communicator&, const std::string&);
VIRIAL_FOR_EACH_DIM(VIRIAL_INSTANTIATE)
#undef VIRIAL_INSTANTIATE

}  // namespace virial::parallel
