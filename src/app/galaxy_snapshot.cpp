//! Galaxy IC files with GADGET's types 2 and 3 (app/galaxy_snapshot.hpp).
#include "app/galaxy_snapshot.hpp"

#include <cstdio>
#include <stdexcept>
#include <vector>

#include "core/errors.hpp"
#include "io/file_util.hpp"
#include "io/hdf5_util.hpp"
#include "io/snapshot_detail.hpp"

namespace virial::app {
namespace {

//! The particles [first, first + n) of `s` as a store of their own.
ParticleStore<3> slice(const ParticleStore<3>& s, std::size_t first, std::size_t n) {
  ParticleStore<3> out = s;
  out.for_each_field([&](const FieldInfo&, auto& v) {
    if (v.empty()) return;
    v.erase(v.begin() + static_cast<std::ptrdiff_t>(first + n), v.end());
    v.erase(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(first));
  });
  return out;
}

//! /PartType<t> with the snapshot datasets every particle type has.
void write_collisionless_group(hid_t file, int t, const ParticleStore<3>& s,
                               const io::SnapshotMeta& meta) {
  io::h5::Handle grp = io::h5::create_group(file, io::detail::type_group(t));
  const hsize_t n = s.size();
  s.for_each_field([&](const FieldInfo& info, const auto& v) {
    using T = io::detail::elem_t<decltype(v)>;
    if (info.dataset.empty() || info.scope != FieldScope::All) return;
    const std::string name(info.dataset);
    io::h5::Handle dset;
    if constexpr (io::detail::is_vec_v<T>) {
      std::vector<double> buf(3 * n);
      for (hsize_t k = 0; k < n; ++k)
        for (int d = 0; d < 3; ++d) buf[3 * k + d] = v[k][d];
      dset = io::h5::write_dataset(grp.get(), name, H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, {n, 3},
                                   buf.data(), meta.gzip_level);
    } else if constexpr (std::is_same_v<T, double>) {
      dset = io::h5::write_dataset(grp.get(), name, H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, {n},
                                   v.data(), meta.gzip_level);
    } else if constexpr (std::is_same_v<T, std::uint64_t>) {
      dset = io::h5::write_dataset(grp.get(), name, H5T_STD_U64LE, H5T_NATIVE_UINT64, {n}, v.data(),
                                   meta.gzip_level);
    } else {
      throw std::runtime_error("field " + name + " has a type snapshots cannot store");
    }
    io::detail::write_unit_attrs(dset.get(), info, meta);
  });
}

void rewrite_counts(hid_t file, const std::array<std::size_t, 4>& count) {
  io::h5::Handle hdr(H5Gopen2(file, "Header", H5P_DEFAULT));
  if (!hdr.valid()) throw std::runtime_error("cannot open /Header");
  std::vector<std::uint64_t> n(6, 0);
  for (int t = 0; t < 4; ++t) n[t] = count[t];
  for (const char* name : {"NumPart_ThisFile", "NumPart_Total"}) {
    if (H5Adelete(hdr.get(), name) < 0)
      throw std::runtime_error(std::string("cannot replace ") + name);
    io::h5::write_attr(hdr.get(), name, n);
  }
}

}  // namespace

void write_galaxy_snapshot(const std::string& path, const ParticleStore<3>& store,
                           const std::array<std::size_t, 4>& count, const io::SnapshotMeta& meta) {
  const std::size_t halo_end = count[0] + count[1];
  const std::string parts = path + ".parts";
  io::write_snapshot<3>(parts, slice(store, 0, halo_end), Box<3>::open(), meta);
  try {
    io::h5::QuietErrors quiet;
    {
      io::h5::Handle file(H5Fopen(parts.c_str(), H5F_ACC_RDWR, H5P_DEFAULT));
      if (!file.valid()) throw std::runtime_error("cannot reopen '" + parts + "'");
      std::size_t first = halo_end;
      for (int t = 2; t < 4; ++t) {
        if (count[t] > 0)
          write_collisionless_group(file.get(), t, slice(store, first, count[t]), meta);
        first += count[t];
      }
      rewrite_counts(file.get(), count);
      if (H5Fflush(file.get(), H5F_SCOPE_GLOBAL) < 0 || !file.reset())
        throw std::runtime_error("cannot flush the file (disk full?)");
    }
    io::fsync_path(parts);
    io::commit_file(parts, path);
  } catch (const std::exception& e) {
    std::remove(parts.c_str());
    if (dynamic_cast<const RuntimeFailure*>(&e)) throw;
    throw RuntimeFailure("cannot write initial conditions '" + path + "': " + e.what() +
                         "; nothing was written");
  }
}

}  // namespace virial::app
