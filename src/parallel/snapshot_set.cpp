//! Multi-file snapshots for many processes (parallel/snapshot_set.hpp).
#include "parallel/snapshot_set.hpp"

#include <cstdio>

#include "core/dims.hpp"
#include "core/errors.hpp"
#include "io/file_util.hpp"
#include "parallel/collective.hpp"
#include "parallel/exchange.hpp"
#include "parallel/unique_ids.hpp"

namespace virial::parallel {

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
  piece.total[3] = store.count(ParticleType::Sink);
  piece.total[4] = store.count(ParticleType::Star);
  comm.allreduce(std::span<std::uint64_t>(piece.total), Op::Sum);
  const std::string mine = io::written_piece_path(path, comm.rank(), P);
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

template <int Dim>
void write_snapshot_gathered(const Communicator& comm, const std::string& path,
                             const ParticleStore<Dim>& store, const Box<Dim>& box,
                             const io::SnapshotMeta& meta) {
  std::vector<std::uint32_t> idx(store.size());
  for (std::size_t i = 0; i < idx.size(); ++i) idx[i] = static_cast<std::uint32_t>(i);
  const std::vector<int> to_root(idx.size(), 0);
  const ParticleStore<Dim> all = send_copies(comm, store, idx, to_root);
  run_collectively(comm, [&] {
    if (comm.is_root()) io::write_snapshot(path, all, box, meta);
  });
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

#define VIRIAL_INSTANTIATE(D)                                                       \
  template void write_snapshot_set<D>(const Communicator&, const std::string&,      \
                                      const ParticleStore<D>&, const Box<D>&,       \
                                      const io::SnapshotMeta&);                     \
  template void write_snapshot_gathered<D>(const Communicator&, const std::string&, \
                                           const ParticleStore<D>&, const Box<D>&,  \
                                           const io::SnapshotMeta&);                \
  template io::Loaded<D> read_snapshot_set<D>(const Communicator&, const std::string&);
VIRIAL_FOR_EACH_DIM(VIRIAL_INSTANTIATE)
#undef VIRIAL_INSTANTIATE

}  // namespace virial::parallel
