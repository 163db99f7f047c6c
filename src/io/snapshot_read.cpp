//! Reading GADGET/SWIFT-layout HDF5 snapshots and IC files (ours and other
//! codes'), generated from ParticleStore::for_each_field, plus format detection.
#include <cmath>
#include <fstream>
#include <optional>
#include <stdexcept>

#include "core/dims.hpp"
#include "core/errors.hpp"
#include "io/file_util.hpp"
#include "io/gadget_binary.hpp"
#include "io/snapshot.hpp"
#include "io/snapshot_detail.hpp"
#include "io/snapshot_files.hpp"
#include "io/snapshot_read_detail.hpp"

namespace virial::io {

namespace read_detail {

using h5::Handle;

std::string quoted(const std::string& path) {
  return "'" + path + "'";
}

// Fails with the file name in front.
void fail(const std::string& path, const std::string& msg) {
  throw InputError("file " + quoted(path) + ": " + msg);
}

Format detect(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError("cannot open " + quoted(path) + ": no such file or not readable");
  if (!file_exists(path)) throw InputError("cannot read " + quoted(path) + ": not a regular file");
  unsigned char sig[8] = {};
  in.read(reinterpret_cast<char*>(sig), 8);
  const unsigned char hdf5_sig[8] = {0x89, 'H', 'D', 'F', '\r', '\n', 0x1a, '\n'};
  if (in.gcount() == 8 && std::equal(sig, sig + 8, hdf5_sig)) return Format::Hdf5;
  if (looks_like_gadget_binary(path)) return Format::Gadget;
  // HDF5 allows a user block of 512, 1024, ... bytes before the signature.
  for (std::streamoff off = 512; off <= (1 << 20); off *= 2) {
    in.clear();
    in.seekg(off);
    in.read(reinterpret_cast<char*>(sig), 8);
    if (in.gcount() != 8) break;
    if (std::equal(sig, sig + 8, hdf5_sig)) return Format::Hdf5;
  }
  return Format::Unknown;
}

Handle open_hdf5(const std::string& path) {
  Handle file = h5::open_readonly(path);
  if (!file.valid())
    fail(path, "cannot be opened as HDF5 (the file is damaged or truncated; rewrite it)");
  return file;
}

Header read_header(hid_t file, const std::string& path, bool allow_pieces) {
  Header h;
  if (!h5::exists(file, "/Header"))
    fail(path, "has no /Header group (not a GADGET/SWIFT-style snapshot; add the header)");
  Handle hdr(H5Gopen2(file, "/Header", H5P_DEFAULT));
  if (!hdr.valid()) fail(path, "/Header cannot be opened (damaged file?)");
  const hid_t g = hdr.get();
  try {
    auto ints6 = [&](const char* name, bool required) -> std::array<std::int64_t, 6> {
      std::array<std::int64_t, 6> out{};
      auto v = h5::read_attr_ints(g, name);
      if (!v) {
        if (required) fail(path, std::string("/Header has no attribute ") + name + " (add it)");
        return out;
      }
      if (v->size() != 6)
        fail(path, std::string("/Header/") + name + " has " + std::to_string(v->size()) +
                       " values, expected 6 (one per particle type)");
      for (int t = 0; t < 6; ++t) {
        if ((*v)[t] < 0)
          fail(path, std::string("/Header/") + name + "[" + std::to_string(t) +
                         "] = " + std::to_string((*v)[t]) + " is negative");
        out[t] = (*v)[t];
      }
      return out;
    };
    auto scalar = [&](const char* name, double dflt) {
      auto v = h5::read_attr_doubles(g, name);
      if (!v) return dflt;
      if (v->size() != 1)
        fail(path, std::string("/Header/") + name + " has " + std::to_string(v->size()) +
                       " values, expected 1");
      if (!std::isfinite((*v)[0]))
        fail(path, std::string("/Header/") + name + " is not a finite number");
      return (*v)[0];
    };
    const auto this_file = ints6("NumPart_ThisFile", true);
    const auto total = ints6("NumPart_Total", false);
    const auto high = ints6("NumPart_Total_HighWord", false);
    h.num_files = static_cast<int>(scalar("NumFilesPerSnapshot", 1));
    if (h.num_files < 1)
      fail(path, "/Header/NumFilesPerSnapshot = " + std::to_string(h.num_files) +
                     " (must be at least 1)");
    if (h.num_files > 1 && !allow_pieces)
      fail(path, "is part of a multi-file snapshot (NumFilesPerSnapshot = " +
                     std::to_string(h.num_files) +
                     ") but was read as a single file; read the set through "
                     "find_snapshot_files (read_particles, inspect)");
    const bool has_total = h5::has_attr(g, "NumPart_Total");
    for (int t = 0; t < 6; ++t) {
      h.count[t] = static_cast<std::uint64_t>(this_file[t]);
      const std::uint64_t tot =
          static_cast<std::uint64_t>(total[t]) + (static_cast<std::uint64_t>(high[t]) << 32);
      h.total[t] = has_total ? tot : h.count[t];
      if (has_total && h.num_files > 1 && tot < h.count[t])
        fail(path, "/Header/NumPart_Total[" + std::to_string(t) + "] = " + std::to_string(tot) +
                       " is below NumPart_ThisFile = " + std::to_string(h.count[t]) +
                       " (fix the header)");
      if (has_total && h.num_files == 1 && tot != h.count[t])
        fail(path, "/Header/NumPart_Total[" + std::to_string(t) + "] = " + std::to_string(tot) +
                       " differs from NumPart_ThisFile = " + std::to_string(h.count[t]) +
                       " in a single-file snapshot (fix the header)");
    }
    if (auto mt = h5::read_attr_doubles(g, "MassTable")) {
      if (mt->size() != 6)
        fail(path, "/Header/MassTable has " + std::to_string(mt->size()) + " values, expected 6");
      for (int t = 0; t < 6; ++t) {
        if (!std::isfinite((*mt)[t]) || (*mt)[t] < 0)
          fail(path, "/Header/MassTable[" + std::to_string(t) +
                         "] is negative or not finite (use 0 for per-particle masses)");
        h.mass_table[t] = (*mt)[t];
      }
    }
    h.time = scalar("Time", 0);
    h.redshift = scalar("Redshift", 0);
    h.softening = scalar("Softening", 0);
    h.omega0 = scalar("Omega0", 0);
    h.omega_lambda = scalar("OmegaLambda", 0);
    h.hubble_param = scalar("HubbleParam", 1);
    if (h.softening < 0) fail(path, "/Header/Softening is negative");
    const double dim = scalar("Dimension", 3);
    if (dim != 1 && dim != 2 && dim != 3)
      fail(path, "/Header/Dimension = " + std::to_string(dim) + " (must be 1, 2 or 3)");
    h.dimension = static_cast<int>(dim);
    if (auto b = h5::read_attr_doubles(g, "BoxSize")) {
      if (b->size() == 1) {
        h.box.fill((*b)[0]);
      } else if (b->size() == 3) {
        h.box_vector = true;
        for (int d = 0; d < 3; ++d) h.box[d] = (*b)[d];
      } else {
        fail(path, "/Header/BoxSize has " + std::to_string(b->size()) +
                       " values, expected 1 (cubic) or 3");
      }
      for (double L : h.box)
        if (!std::isfinite(L) || L < 0)
          fail(path, "/Header/BoxSize is negative or not finite (0 means open boundaries)");
    }
  } catch (const std::runtime_error& e) {
    if (dynamic_cast<const InputError*>(&e)) throw;
    fail(path, std::string("/Header cannot be read: ") + e.what());
  }
  if (h5::exists(file, "/Units")) {
    Handle u(H5Gopen2(file, "/Units", H5P_DEFAULT));
    try {
      auto get = [&](const char* name) {
        auto v = h5::read_attr_doubles(u.get(), name);
        return (v && v->size() == 1 && std::isfinite((*v)[0]) && (*v)[0] > 0) ? (*v)[0] : 0.0;
      };
      const double L = get("Unit length in cgs (U_L)"), M = get("Unit mass in cgs (U_M)"),
                   T = get("Unit time in cgs (U_t)");
      if (L > 0) h.units.length_in_cm = L;
      if (M > 0) h.units.mass_in_g = M;
      if (L > 0 && T > 0) h.units.velocity_in_cm_per_s = L / T;
    } catch (const std::runtime_error&) {
      // Units are informative; unreadable ones fall back to code units.
    }
  }
  return h;
}

std::string type_name(const h5::DatasetInfo& d) {
  switch (d.type_class) {
    case H5T_FLOAT:
      return "float" + std::to_string(8 * d.type_size);
    case H5T_INTEGER:
      return (d.is_signed ? "int" : "uint") + std::to_string(8 * d.type_size);
    case H5T_STRING:
      return "string";
    default:
      return "other";
  }
}

}  // namespace read_detail

namespace {

using h5::Handle;
using namespace read_detail;

// Reads rows [first, first + n) of one field of particle type t (n_file rows
// in the file) into entries [offset, offset + n) of v; the columns d >= Dim
// of a vector field into `beyond` when given (the gas velocities out of a
// 1D / 2D MHD run's dimensions, ParticleStore::vel_out).
template <int Dim, class Vecs>
void read_field(hid_t grp, const std::string& path, int t, const FieldInfo& info, Vecs& v,
                std::size_t offset, std::size_t first, std::size_t n, std::size_t n_file,
                std::vector<Vec3>* beyond) {
  using T = detail::elem_t<Vecs>;
  const std::string name(info.dataset);
  const std::string where = "/" + detail::type_group(t) + "/" + name;
  h5::DatasetInfo di;
  try {
    di = h5::dataset_info(grp, name);
  } catch (const std::runtime_error& e) {
    fail(path, where + ": " + e.what() + " (damaged file?)");
  }
  auto shape = [&] {
    std::string s;
    for (std::size_t k = 0; k < di.dims.size(); ++k)
      s += (k ? " x " : "") + std::to_string(di.dims[k]);
    return s.empty() ? std::string("scalar") : s;
  };
  const std::string header_says = " but /Header/NumPart_ThisFile says " + std::to_string(n_file) +
                                  " particles of type " + std::to_string(t);
  // The whole dataset in one read, or the rows of this part.
  const auto read = [&](hid_t mem_type, void* out) {
    if (first == 0 && n == n_file)
      h5::read_dataset(grp, name, mem_type, out);
    else
      h5::read_rows(grp, name, mem_type, first, n, out);
  };
  try {
    if constexpr (detail::is_vec_v<T>) {
      if (di.dims.size() != 2 || di.dims[0] != n_file || (di.dims[1] != 3 && di.dims[1] != Dim))
        fail(path, where + " has shape " + shape() + header_says + " (expected " +
                       std::to_string(n_file) + " x 3)");
      if (di.type_class != H5T_FLOAT && di.type_class != H5T_INTEGER)
        fail(path, where + " has type " + type_name(di) + ", expected floating point");
      const std::size_t cols = di.dims[1];
      std::vector<double> buf(cols * n);
      if (n > 0) read(H5T_NATIVE_DOUBLE, buf.data());
      // Vec<Dim> fields take Dim columns, the three-component ones (B) all
      // the file has; the rest stay zero.
      const std::size_t taken = std::min<std::size_t>(cols, T::RowsAtCompileTime);
      for (std::size_t k = 0; k < n; ++k)
        for (std::size_t d = 0; d < taken; ++d) v[offset + k][d] = buf[cols * k + d];
      if (beyond)
        for (std::size_t k = 0; k < n; ++k)
          for (std::size_t d = Dim; d < cols; ++d) (*beyond)[offset + k][d] = buf[cols * k + d];
    } else {
      const bool ok_shape = (di.dims.size() == 1 && di.dims[0] == n_file) ||
                            (di.dims.size() == 2 && di.dims[0] == n_file && di.dims[1] == 1);
      if (!ok_shape)
        fail(path, where + " has shape " + shape() + header_says + " (expected " +
                       std::to_string(n_file) + ")");
      if constexpr (std::is_same_v<T, std::uint64_t>) {
        if (di.type_class != H5T_INTEGER)
          fail(path, where + " has type " + type_name(di) + ", expected integers");
        std::vector<std::int64_t> sbuf;
        if (di.is_signed) {
          sbuf.resize(n);
          if (n > 0) read(H5T_NATIVE_INT64, sbuf.data());
          for (std::size_t k = 0; k < n; ++k) {
            if (sbuf[k] < 0)
              fail(path, where + "[" + std::to_string(first + k) +
                             "] = " + std::to_string(sbuf[k]) +
                             " is negative (IDs must be non-negative integers)");
            v[offset + k] = static_cast<std::uint64_t>(sbuf[k]);
          }
        } else if (n > 0) {
          read(H5T_NATIVE_UINT64, v.data() + offset);
        }
      } else if constexpr (std::is_same_v<T, double>) {
        if (di.type_class != H5T_FLOAT && di.type_class != H5T_INTEGER)
          fail(path, where + " has type " + type_name(di) + ", expected floating point");
        if (n > 0) read(H5T_NATIVE_DOUBLE, v.data() + offset);
      }
    }
  } catch (const InputError&) {
    throw;
  } catch (const std::runtime_error& e) {
    fail(path, where + ": " + e.what());
  }
}

//! The adiabatic index our writer encoded in the unit exponents of
//! /PartType0/Entropy (U_M = 1 - gamma, U_L = 2 - D + D gamma), when they are
//! there and agree with each other; files of other codes give nothing.
std::optional<double> gamma_from_entropy_units(hid_t file, int dim) {
  const std::string where = "/PartType0/Entropy";
  if (!h5::exists(file, where)) return std::nullopt;
  Handle ds(H5Dopen2(file, where.c_str(), H5P_DEFAULT));
  if (!ds.valid()) return std::nullopt;
  try {
    const auto L = h5::read_attr_doubles(ds.get(), "U_L exponent");
    const auto M = h5::read_attr_doubles(ds.get(), "U_M exponent");
    if (!L || !M || L->size() != 1 || M->size() != 1) return std::nullopt;
    const double gamma = 1.0 - (*M)[0];
    if (!(gamma > 1.0) || std::abs((*L)[0] - (2.0 - dim + dim * gamma)) > 1e-9) return std::nullopt;
    return gamma;
  } catch (const std::runtime_error&) {
    return std::nullopt;
  }
}

// One open file with its checked header, domain and header quantities.
template <int Dim>
struct OpenFile {
  Handle file;
  Header h;
  Box<Dim> box;
  SnapshotMeta meta;
  bool magnetic = false;  //!< its gas carries MagneticFluxDensities
};

// Opens `path` and checks the header against Dim and the Coordinates
// datasets against the counts (before anything is allocated).
template <int Dim>
OpenFile<Dim> open_checked(const std::string& path, bool allow_pieces) {
  OpenFile<Dim> out;
  out.file = open_hdf5(path);
  const Handle& file = out.file;
  const Header& h = out.h = read_header(file.get(), path, allow_pieces);
  if (h.dimension != Dim)
    fail(path, "is " + std::to_string(h.dimension) +
                   "-dimensional (/Header/Dimension = " + std::to_string(h.dimension) + ") but a " +
                   std::to_string(Dim) + "-dimensional run was asked to read it; use a " +
                   std::to_string(h.dimension) + "D set-up or regenerate the file");
  out.meta.time = h.time;
  out.meta.redshift = h.redshift;
  out.meta.softening = h.softening;
  out.meta.omega0 = h.omega0;
  out.meta.omega_lambda = h.omega_lambda;
  out.meta.hubble_param = h.hubble_param;
  out.meta.units = h.units;
  out.magnetic = h5::exists(file.get(), "PartType0") &&
                 h5::exists(file.get(), "PartType0/MagneticFluxDensities");
  bool periodic = false;
  for (int d = 0; d < Dim; ++d) periodic = periodic || h.box[d] > 0;
  if (periodic) {
    out.box.periodic = true;
    for (int d = 0; d < Dim; ++d) {
      if (!(h.box[d] > 0))
        fail(path, "/Header/BoxSize has a zero side in a periodic box (give every side)");
      out.box.size[d] = h.box[d];
    }
  }
  std::uint64_t total = 0;
  for (auto c : h.count) total += c;
  if (total > (std::uint64_t{1} << 40)) fail(path, "/Header/NumPart_ThisFile is implausibly large");
  // Check every type's Coordinates against the header before allocating, so a
  // damaged count cannot make us allocate more than the file holds.
  for (int t = 0; t < 6; ++t) {
    if (h.count[t] == 0) continue;
    const std::string where = "/" + detail::type_group(t) + "/Coordinates";
    if (!h5::exists(file.get(), "/" + detail::type_group(t)))
      fail(path, "has no group /" + detail::type_group(t) + " but the header says " +
                     std::to_string(h.count[t]) + " particles of type " + std::to_string(t));
    if (!h5::exists(file.get(), where))
      fail(path, where + " is missing (Particle positions; required in IC files)");
    std::vector<hsize_t> dims;
    try {
      dims = h5::dataset_info(file.get(), where).dims;
    } catch (const std::runtime_error& e) {
      fail(path, where + ": " + e.what() + " (damaged file?)");
    }
    hsize_t elements = dims.empty() ? 0 : 1;
    for (auto d : dims) elements = d == 0 ? 0 : std::min<hsize_t>(elements * d, hsize_t{1} << 50);
    if (elements < h.count[t])
      fail(path, where + " holds " + std::to_string(elements) +
                     " values but /Header/NumPart_ThisFile says " + std::to_string(h.count[t]) +
                     " particles of type " + std::to_string(t) +
                     " (fix the header or the dataset)");
  }
  if (const std::optional<double> g = gamma_from_entropy_units(file.get(), Dim)) {
    out.meta.gamma = *g;
    out.meta.gamma_in_file = true;
  }
  return out;
}

// Reads rows [rows.first[t], + rows.count[t]) of every type t of an opened
// file into the store entries from at[t] on (the store is already sized).
template <int Dim>
void read_rows_into(const std::string& path, const OpenFile<Dim>& f, const RowRange& rows,
                    const std::array<std::size_t, 6>& at, ParticleStore<Dim>& s) {
  const Handle& file = f.file;
  const Header& h = f.h;
  for (int t = 0; t < 6; ++t) {
    const std::size_t n = rows.count[t], n_file = h.count[t], first = rows.first[t], offset = at[t];
    const std::string gname = detail::type_group(t);
    const bool has_group = h5::exists(file.get(), "/" + gname);
    if (n_file == 0) {
      // A stray non-empty group contradicts the header.
      if (has_group && h5::exists(file.get(), "/" + gname + "/Coordinates")) {
        try {
          auto di = h5::dataset_info(file.get(), "/" + gname + "/Coordinates");
          if (!di.dims.empty() && di.dims[0] > 0)
            fail(path, "/" + gname + "/Coordinates holds " + std::to_string(di.dims[0]) +
                           " particles but /Header/NumPart_ThisFile[" + std::to_string(t) +
                           "] = 0 (fix the header)");
        } catch (const std::runtime_error& e) {
          if (dynamic_cast<const InputError*>(&e)) throw;
        }
      }
      continue;
    }
    if (n == 0) continue;
    if (!has_group)
      fail(path, "has no group /" + gname + " but the header says " + std::to_string(n_file) +
                     " particles of type " + std::to_string(t));
    Handle grp(H5Gopen2(file.get(), gname.c_str(), H5P_DEFAULT));
    if (!grp.valid()) fail(path, "/" + gname + " cannot be opened (damaged file?)");
    // PartType3 with AccretionRadius: our sinks; PartType4: stars (GADGET's
    // new stars, with or without their formation times); types 1, 2, 3 and 5:
    // collisionless.
    const bool sinks = t == 3 && h5::exists(grp.get(), "AccretionRadius");
    const bool stars = t == 4;
    const auto ptype = t == 0  ? ParticleType::Gas
                       : sinks ? ParticleType::Sink
                       : stars ? ParticleType::Star
                               : ParticleType::Collisionless;
    for (std::size_t k = 0; k < n; ++k) s.type[offset + k] = ptype;
    s.for_each_field([&](const FieldInfo& info, auto& v) {
      if (info.dataset.empty() || !s.holds(info)) return;
      if (info.scope == FieldScope::GasOnly && t != 0) return;
      if (info.scope == FieldScope::SinkOnly && !sinks) return;
      if (info.scope == FieldScope::StarOnly && !stars) return;
      if (info.scope == FieldScope::StarAndFormingGas && !stars && t != 0) return;
      const std::string name(info.dataset);
      if (!h5::exists(grp.get(), name)) {
        if (info.member == "mass" && h.mass_table[t] > 0) {
          for (std::size_t k = 0; k < n; ++k) s.mass[offset + k] = h.mass_table[t];
          return;
        }
        if (info.required_in_ic)
          fail(path, "/" + gname + "/" + name + " is missing (" + std::string(info.description) +
                         "; required in IC files" +
                         (info.member == "mass"
                              ? ", or set /Header/MassTable[" + std::to_string(t) + "] > 0)"
                              : ")"));
        return;
      }
      const bool out_of_plane =
          t == 0 && info.columns_beyond_dim_from_vel_out && s.holds(FieldGroup::OutOfPlane);
      read_field<Dim>(grp.get(), path, t, info, v, offset, first, n, n_file,
                      out_of_plane ? &s.vel_out : nullptr);
    });
  }
}

template <int Dim>
Loaded<Dim> read_hdf5(const std::string& path) {
  h5::QuietErrors quiet;
  const OpenFile<Dim> f = open_checked<Dim>(path, false);
  Loaded<Dim> out{{}, f.box, f.meta};
  const RowRange rows{{}, f.h.count};
  std::array<std::size_t, 6> at{};
  std::size_t total = 0;
  for (int t = 0; t < 6; ++t) at[t] = total, total += f.h.count[t];
  auto& s = out.store;
  s.resize(total, detail::groups_for_counts(f.h.count)
                      .with(FieldGroup::Magnetic, f.magnetic)
                      .with(FieldGroup::OutOfPlane, Dim < 3 && f.h.count[0] > 0));
  detail::zero_fields(s);
  read_rows_into(path, f, rows, at, s);
  validate_particles(s, "file " + quoted(path));
  if (out.box.periodic)
    for (auto& x : s.pos) x = out.box.wrap(x);
  return out;
}

}  // namespace

template <int Dim>
Loaded<Dim> read_particles(const std::string& path) {
  const SnapshotFiles files = find_snapshot_files(path);
  if (files.paths.size() > 1) {
    std::vector<FilePart> parts;
    for (std::size_t k = 0; k < files.paths.size(); ++k)
      parts.push_back({files.paths[k], {{}, files.counts[k]}});
    return read_particle_parts<Dim>(parts);
  }
  const std::string& file = files.paths.front();
  switch (detect(file)) {
    case Format::Hdf5:
      return read_hdf5<Dim>(file);
    case Format::Gadget:
      return read_gadget_binary<Dim>(file);
    case Format::Unknown:
      break;
  }
  throw InputError("file " + quoted(file) +
                   " is neither HDF5 nor a GADGET format-1/-2 binary (first bytes not recognised;"
                   " check the path, or whether the file is complete)");
}

template <int Dim>
Loaded<Dim> read_particle_parts(const std::vector<FilePart>& parts) {
  h5::QuietErrors quiet;
  Loaded<Dim> out;
  if (parts.empty()) return out;
  // Headers first, then the rows; one file open at a time (a process may read many).
  std::array<std::size_t, 6> per_type{};
  bool magnetic = false;
  std::vector<bool> hdf5(parts.size());
  for (std::size_t k = 0; k < parts.size(); ++k) {
    const FilePart& p = parts[k];
    const Format format = detect(p.path);
    if (format == Format::Unknown)
      fail(p.path, "is neither HDF5 nor a GADGET format-1/-2 binary (first bytes not recognised)");
    hdf5[k] = format == Format::Hdf5;
    std::array<std::uint64_t, 6> count{};
    if (hdf5[k]) {
      const OpenFile<Dim> f = open_checked<Dim>(p.path, true);
      count = f.h.count;
      magnetic = magnetic || f.magnetic;
      if (k == 0) {
        out.box = f.box, out.meta = f.meta;
      } else if (f.box.periodic != out.box.periodic ||
                 (f.box.periodic && !(f.box.size == out.box.size)) ||
                 f.meta.time != out.meta.time) {
        fail(p.path, "disagrees with " + quoted(parts.front().path) +
                         " on /Header/BoxSize or Time (files of different snapshots?)");
      }
    } else {
      // GADGET binaries: the header goes into out with the rows (read_gadget_rows).
      count = inspect_gadget_header(p.path).count;
    }
    for (int t = 0; t < 6; ++t) {
      if (p.rows.first[t] + p.rows.count[t] > count[t])
        fail(p.path, "holds " + std::to_string(count[t]) + " particles of type " +
                         std::to_string(t) + ", fewer than the " +
                         std::to_string(p.rows.first[t] + p.rows.count[t]) + " asked for");
      per_type[t] += p.rows.count[t];
    }
  }
  // Type-major: every part's type-0 rows, then type 1, ... (gas first).
  std::array<std::size_t, 6> at{};
  std::size_t total = 0;
  for (int t = 0; t < 6; ++t) at[t] = total, total += per_type[t];
  auto& s = out.store;
  s.resize(total, detail::groups_for_counts(per_type)
                      .with(FieldGroup::Magnetic, magnetic)
                      .with(FieldGroup::OutOfPlane, Dim < 3 && per_type[0] > 0));
  detail::zero_fields(s);
  for (std::size_t k = 0; k < parts.size(); ++k) {
    const FilePart& p = parts[k];
    if (hdf5[k])
      read_rows_into(p.path, open_checked<Dim>(p.path, true), p.rows, at, s);
    else
      read_gadget_rows(p.path, p.rows, at, out);
    for (int t = 0; t < 6; ++t) at[t] += p.rows.count[t];
  }
  validate_particles(s, "file " + quoted(parts.front().path) +
                            (parts.size() > 1 ? " (and the other files of the snapshot)" : ""));
  if (out.box.periodic)
    for (auto& x : s.pos) x = out.box.wrap(x);
  return out;
}

#define VIRIAL_INSTANTIATE(D)                               \
  template Loaded<D> read_particles<D>(const std::string&); \
  template Loaded<D> read_particle_parts<D>(const std::vector<FilePart>&);
VIRIAL_FOR_EACH_DIM(VIRIAL_INSTANTIATE)
#undef VIRIAL_INSTANTIATE

}  // namespace virial::io
