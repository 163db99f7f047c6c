//! `virial info`'s summary of a snapshot or IC file (io/snapshot.hpp:
//! inspect, inspect_piece): header, counts and the datasets with their
//! types and units, without reading the particles.
#include <algorithm>
#include <stdexcept>

#include "core/errors.hpp"
#include "io/gadget_binary.hpp"
#include "io/snapshot.hpp"
#include "io/snapshot_detail.hpp"
#include "io/snapshot_files.hpp"
#include "io/snapshot_read_detail.hpp"

namespace virial::io {

namespace {

using h5::Handle;
using namespace read_detail;

FileSummary inspect_hdf5(const std::string& path, bool allow_pieces) {
  h5::QuietErrors quiet;
  Handle file = open_hdf5(path);
  const Header h = read_header(file.get(), path, allow_pieces);
  FileSummary f;
  const auto code = [&]() -> std::string {
    Handle hdr(H5Gopen2(file.get(), "/Header", H5P_DEFAULT));
    try {
      return h5::read_attr_string(hdr.get(), "Code").value_or("");
    } catch (const std::runtime_error&) {
      return "";
    }
  }();
  f.format = code.empty() ? "HDF5 (GADGET/SWIFT layout)" : "HDF5 (" + code + " snapshot)";
  f.dimension = h.dimension;
  f.count = h.count;
  f.count_total = h.total;
  f.mass_table = h.mass_table;
  f.time = h.time;
  f.redshift = h.redshift;
  f.box_sides = h.box;
  for (int d = 0; d < h.dimension; ++d) f.box_size = std::max(f.box_size, h.box[d]);
  f.num_files = h.num_files;
  f.softening = h.softening;
  f.omega0 = h.omega0;
  f.omega_lambda = h.omega_lambda;
  f.hubble_param = h.hubble_param;
  f.units = h.units;
  for (int t = 0; t < 6; ++t) {
    const std::string gname = detail::type_group(t);
    if (!h5::exists(file.get(), "/" + gname)) continue;
    Handle grp(H5Gopen2(file.get(), gname.c_str(), H5P_DEFAULT));
    if (!grp.valid()) fail(path, "/" + gname + " cannot be opened (damaged file?)");
    H5G_info_t gi{};
    if (H5Gget_info(grp.get(), &gi) < 0) fail(path, "/" + gname + " cannot be listed");
    for (hsize_t k = 0; k < gi.nlinks && k < 10000; ++k) {
      char name[512] = {};
      if (H5Lget_name_by_idx(grp.get(), ".", H5_INDEX_NAME, H5_ITER_INC, k, name, sizeof name,
                             H5P_DEFAULT) < 0)
        continue;
      H5O_info_t oi{};
      if (H5Oget_info_by_name(grp.get(), name, &oi, H5P_DEFAULT) < 0 || oi.type != H5O_TYPE_DATASET)
        continue;
      DatasetSummary d;
      d.group = gname;
      d.name = name;
      try {
        auto di = h5::dataset_info(grp.get(), name);
        d.dims.assign(di.dims.begin(), di.dims.end());
        d.type = type_name(di);
        Handle ds(H5Dopen2(grp.get(), name, H5P_DEFAULT));
        auto L = h5::read_attr_doubles(ds.get(), "U_L exponent");
        auto M = h5::read_attr_doubles(ds.get(), "U_M exponent");
        auto T = h5::read_attr_doubles(ds.get(), "U_t exponent");
        if (L && M && T && L->size() == 1 && M->size() == 1 && T->size() == 1)
          d.units = detail::units_text({(*L)[0], (*M)[0], (*T)[0]});
      } catch (const std::runtime_error&) {
        d.type = "unreadable";
      }
      f.datasets.push_back(std::move(d));
    }
  }
  return f;
}

FileSummary inspect_one(const std::string& path) {
  switch (detect(path)) {
    case Format::Hdf5:
      return inspect_hdf5(path, false);
    case Format::Gadget:
      return inspect_gadget_binary(path);
    case Format::Unknown:
      break;
  }
  throw InputError("file " + quoted(path) +
                   " is neither HDF5 nor a GADGET format-1/-2 binary (first bytes not recognised;"
                   " check the path, or whether the file is complete)");
}

}  // namespace

FileSummary inspect(const std::string& path) {
  const SnapshotFiles files = find_snapshot_files(path);
  if (files.paths.size() == 1) return inspect_one(files.paths.front());
  // A set: the first piece's header and fields, with the counts and the
  // first dimension of each dataset summed over the pieces.
  FileSummary f = files.hdf5 ? inspect_hdf5(files.paths.front(), true)
                             : inspect_gadget_binary(files.paths.front());
  f.count = f.count_total = files.total;
  for (std::size_t k = 1; k < files.paths.size(); ++k) {
    const FileSummary g =
        files.hdf5 ? inspect_hdf5(files.paths[k], true) : inspect_gadget_binary(files.paths[k]);
    for (auto& d : f.datasets) {
      if (d.dims.empty() || d.name == "HEAD") continue;
      for (const auto& e : g.datasets)
        if (e.group == d.group && e.name == d.name && !e.dims.empty()) d.dims[0] += e.dims[0];
    }
    // A type absent from the first piece lists its fields from a later one.
    for (const auto& e : g.datasets) {
      bool known = false;
      for (const auto& d : f.datasets) known = known || (d.group == e.group && d.name == e.name);
      if (!known) f.datasets.push_back(e);
    }
  }
  return f;
}

FileSummary inspect_piece(const std::string& path) {
  switch (detect(path)) {
    case Format::Hdf5:
      return inspect_hdf5(path, true);
    case Format::Gadget:
      return inspect_gadget_header(path);
    case Format::Unknown:
      break;
  }
  return inspect_one(path);  // its error
}

}  // namespace virial::io
