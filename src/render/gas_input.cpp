//! Reading the gas of a snapshot for `virial render`: from HDF5 only the
//! datasets a map needs (Coordinates, Masses, SmoothingLength, Density, the
//! shown field), checked; GADGET binaries through io::read_particles; kernel
//! and gamma from /Parameters, cosmology flags from /Header.
#include "render/gas_input.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>

#include "core/errors.hpp"
#include "core/primordial_gas.hpp"
#include "io/hdf5_util.hpp"
#include "io/snapshot.hpp"
#include "io/snapshot_files.hpp"

namespace virial::render {
namespace {

[[noreturn]] void fail(const std::string& path, const std::string& msg) {
  throw InputError("render: snapshot '" + path + "': " + msg);
}

const io::DatasetSummary* find_dataset(const io::FileSummary& f, const std::string& name) {
  for (const auto& d : f.datasets)
    if (d.group == "PartType0" && d.name == name) return &d;
  return nullptr;
}

std::string gas_fields(const io::FileSummary& f) {
  std::string s;
  for (const auto& d : f.datasets)
    if (d.group == "PartType0" && (d.dims.size() == 1 || (d.dims.size() == 2 && d.dims[1] == 1)))
      s += (s.empty() ? "" : ", ") + d.name;
  return s;
}

//! /Parameters "section:key" (a string attribute), /Header HubbleParam and Omega0.
struct FileExtras {
  std::string kernel, gamma;
  double hubble = 0, omega0 = 0;
};

FileExtras read_extras(const std::string& path) {
  FileExtras e;
  io::h5::QuietErrors quiet;
  io::h5::Handle file = io::h5::open_readonly(path);
  if (!file.valid()) return e;
  try {
    if (io::h5::exists(file.get(), "/Parameters")) {
      io::h5::Handle g(H5Gopen2(file.get(), "/Parameters", H5P_DEFAULT));
      if (g.valid()) {
        e.kernel = io::h5::read_attr_string(g.get(), "hydro:kernel").value_or("");
        e.gamma = io::h5::read_attr_string(g.get(), "hydro:gamma").value_or("");
      }
    }
    io::h5::Handle hdr(H5Gopen2(file.get(), "/Header", H5P_DEFAULT));
    if (hdr.valid()) {
      if (auto v = io::h5::read_attr_doubles(hdr.get(), "HubbleParam"); v && !v->empty())
        e.hubble = (*v)[0];
      if (auto v = io::h5::read_attr_doubles(hdr.get(), "Omega0"); v && !v->empty())
        e.omega0 = (*v)[0];
    }
  } catch (const std::exception&) {
    // Optional metadata: a damaged attribute means "not given".
  }
  return e;
}

//! Reads PartType0/name of the open `file` (N or N x 1 values) as doubles.
std::vector<double> read_gas_dataset(hid_t file, const std::string& path, const std::string& name,
                                     std::size_t n) {
  const std::string ds = "PartType0/" + name;
  try {
    const auto info = io::h5::dataset_info(file, ds);
    std::size_t count = 1;
    for (auto d : info.dims) count *= d;
    if (info.dims.empty() || info.dims[0] != n || count != n)
      fail(path, "field '" + name + "' is not one number per gas particle (shape " +
                     std::to_string(info.dims.empty() ? 0 : info.dims[0]) +
                     (info.dims.size() > 1 ? " x " + std::to_string(info.dims[1]) : "") + " for " +
                     std::to_string(n) + " particles); give a scalar field");
    if (info.type_class != H5T_FLOAT && info.type_class != H5T_INTEGER)
      fail(path, "field '" + name + "' is not numeric");
    std::vector<double> v(n);
    io::h5::read_dataset(file, ds, H5T_NATIVE_DOUBLE, v.data());
    return v;
  } catch (const std::runtime_error& e) {
    if (dynamic_cast<const InputError*>(&e)) throw;
    fail(path, "cannot read field '" + name + "': " + e.what());
  }
}

//! PartType0/Coordinates (N x 3) of the open `file`.
std::vector<Vec<3>> read_gas_positions(hid_t file, const std::string& path, std::size_t n) {
  static_assert(sizeof(Vec<3>) == 3 * sizeof(double), "Vec<3> is three packed doubles");
  const std::string ds = "PartType0/Coordinates";
  try {
    const auto info = io::h5::dataset_info(file, ds);
    if (info.dims.size() != 2 || info.dims[0] != n || info.dims[1] != 3)
      fail(path, "PartType0/Coordinates is not " + std::to_string(n) +
                     " x 3 (one position per gas particle, as /Header/NumPart_ThisFile says)");
    if (info.type_class != H5T_FLOAT && info.type_class != H5T_INTEGER)
      fail(path, "PartType0/Coordinates is not numeric");
    std::vector<Vec<3>> pos(n);
    io::h5::read_dataset(file, ds, H5T_NATIVE_DOUBLE, pos.data());
    return pos;
  } catch (const std::runtime_error& e) {
    if (dynamic_cast<const InputError*>(&e)) throw;
    fail(path, std::string("cannot read PartType0/Coordinates: ") + e.what());
  }
}

//! Fails naming the first particle i with !ok(v[i]) in PartType0/name.
template <class V, class Ok>
void check_each(const std::string& path, const V& v, const char* name, Ok&& ok, const char* what) {
  for (std::size_t i = 0; i < v.size(); ++i)
    if (!ok(v[i]))
      fail(path, std::string("PartType0/") + name + " of particle " + std::to_string(i) + " " +
                     what + "; render a snapshot written by `virial run`");
}

//! The gas of an HDF5 snapshot, reading only the datasets a map needs (the
//! header through io::inspect's summary `f`; u only when `need_u`; the
//! dataset `field` into g.field unless empty).
void read_hdf5_gas(const std::string& path, const io::FileSummary& f, bool need_u,
                   const std::string& field, GasInput& g, std::vector<double>& u) {
  const std::size_t n = f.count[0];
  g.time = f.time;
  g.redshift = f.redshift;
  g.units = f.units;
  bool periodic = false;
  for (double L : f.box_sides) periodic = periodic || L > 0;
  if (periodic) {
    g.box.periodic = true;
    for (int d = 0; d < 3; ++d) {
      if (!(f.box_sides[d] > 0))
        fail(path, "/Header/BoxSize has a zero side in a periodic box (give every side)");
      g.box.size[d] = f.box_sides[d];
    }
  }
  io::h5::QuietErrors quiet;
  io::h5::Handle file = io::h5::open_readonly(path);
  if (!file.valid()) fail(path, "cannot be opened as HDF5");
  g.pos = read_gas_positions(file.get(), path, n);
  if (find_dataset(f, "Masses")) {
    g.mass = read_gas_dataset(file.get(), path, "Masses", n);
  } else if (f.mass_table[0] > 0) {
    g.mass.assign(n, f.mass_table[0]);
  } else {
    fail(path, "has no PartType0/Masses and /Header/MassTable[0] is 0; give the masses");
  }
  g.h = read_gas_dataset(file.get(), path, "SmoothingLength", n);
  g.rho = read_gas_dataset(file.get(), path, "Density", n);
  if (need_u) {
    if (!find_dataset(f, "InternalEnergy"))
      fail(path, "has no PartType0/InternalEnergy, which --quantity temperature needs");
    u = read_gas_dataset(file.get(), path, "InternalEnergy", n);
  }
  if (!field.empty()) g.field = read_gas_dataset(file.get(), path, field, n);
  check_each(
      path, g.pos, "Coordinates", [](const Vec<3>& x) { return x.allFinite(); },
      "is NaN or infinite");
  check_each(
      path, g.mass, "Masses", [](double m) { return m > 0 && std::isfinite(m); },
      "is not a positive number");
  check_each(
      path, u, "InternalEnergy", [](double x) { return x >= 0 && std::isfinite(x); },
      "is negative or not finite");
  if (g.box.periodic)
    for (auto& x : g.pos) x = g.box.wrap(x);
}

//! The gas of a multi-file HDF5 snapshot: read_hdf5_gas piece by piece, in
//! file order (as io::read_particles orders it), the header from the first.
void read_hdf5_gas_set(const io::SnapshotFiles& files, bool need_u, const std::string& field,
                       GasInput& g, std::vector<double>& u) {
  bool first = true;
  for (const std::string& piece : files.paths) {
    const io::FileSummary f = io::inspect_piece(piece);
    if (f.count[0] == 0) continue;
    GasInput p;
    std::vector<double> pu;
    read_hdf5_gas(piece, f, need_u, field, p, pu);
    if (first) g.time = p.time, g.redshift = p.redshift, g.units = p.units, g.box = p.box;
    first = false;
    g.pos.insert(g.pos.end(), p.pos.begin(), p.pos.end());
    g.mass.insert(g.mass.end(), p.mass.begin(), p.mass.end());
    g.h.insert(g.h.end(), p.h.begin(), p.h.end());
    g.rho.insert(g.rho.end(), p.rho.begin(), p.rho.end());
    g.field.insert(g.field.end(), p.field.begin(), p.field.end());
    u.insert(u.end(), pu.begin(), pu.end());
  }
}

//! The gas of any other file (GADGET binaries) through io::read_particles.
void read_other_gas(const std::string& path, std::size_t n, GasInput& g, std::vector<double>& u) {
  auto loaded = io::read_particles<3>(path);
  const auto& s = loaded.store;
  g.box = loaded.box;
  g.time = loaded.meta.time;
  g.redshift = loaded.meta.redshift;
  g.units = loaded.meta.units;
  g.pos.assign(s.pos.begin(), s.pos.begin() + n);
  g.mass.assign(s.mass.begin(), s.mass.begin() + n);
  g.h.assign(s.h.begin(), s.h.begin() + n);
  g.rho.assign(s.rho.begin(), s.rho.begin() + n);
  u.assign(s.u.begin(), s.u.begin() + n);
}

}  // namespace

GasInput read_gas(const std::string& path, const std::string& quantity, const std::string& kernel,
                  std::optional<double> mu) {
  const io::FileSummary f = io::inspect(path);
  if (f.dimension != 3)
    fail(path, "is " + std::to_string(f.dimension) +
                   "D; render draws projections and slices of 3D snapshots");
  if (f.count[0] == 0) fail(path, "has no gas (PartType0); render shows SPH gas only");
  for (const char* need : {"Density", "SmoothingLength"})
    if (!find_dataset(f, need))
      fail(path, std::string("has no PartType0/") + need +
                     " (an IC file?); render a snapshot written by `virial run`, which has "
                     "Density and SmoothingLength");
  // A run with cooling wrote each particle's temperature: read it, unless
  // --mu asks for the temperature of one fixed molecular weight.
  const bool stored_temperature =
      quantity == "temperature" && !mu && find_dataset(f, "Temperature") != nullptr;
  const bool builtin =
      quantity == "column-density" || quantity == "density" || quantity == "temperature";
  const io::DatasetSummary* field_ds =
      stored_temperature ? find_dataset(f, "Temperature") : nullptr;
  if (!builtin) {
    field_ds = find_dataset(f, quantity);
    if (!field_ds)
      throw InputError("render: --quantity '" + quantity + "': snapshot '" + path +
                       "' has no field PartType0/" + quantity +
                       "; use column-density, density, temperature or one of: " + gas_fields(f));
    if (f.format.rfind("HDF5", 0) != 0)
      fail(path, "fields other than density and temperature are read from HDF5 snapshots only");
  }

  const std::size_t n = f.count[0];
  const bool hdf5 = f.format.rfind("HDF5", 0) == 0;
  GasInput g;
  g.path = path;
  std::vector<double> u;
  const io::SnapshotFiles files = io::find_snapshot_files(path);
  const bool need_u = quantity == "temperature" && !stored_temperature;
  const std::string field = field_ds ? field_ds->name : "";
  if (hdf5 && files.paths.size() > 1)
    read_hdf5_gas_set(files, need_u, field, g, u);
  else if (hdf5)
    read_hdf5_gas(files.paths.front(), f, need_u, field, g, u);
  else
    read_other_gas(path, n, g, u);
  check_each(
      path, g.h, "SmoothingLength", [](double h) { return h > 0 && std::isfinite(h); },
      "is not positive");
  check_each(
      path, g.rho, "Density", [](double r) { return r > 0 && std::isfinite(r); },
      "is not positive");

  const FileExtras extras = read_extras(files.paths.front());
  g.hubble = extras.hubble;
  g.cosmological = extras.hubble > 0 && extras.omega0 > 0;
  g.kernel = !kernel.empty() ? kernel : !extras.kernel.empty() ? extras.kernel : "cubic";
  if (!extras.gamma.empty()) {
    char* end = nullptr;
    const double gm = std::strtod(extras.gamma.c_str(), &end);
    if (end != extras.gamma.c_str() && gm > 1.0) g.gamma = gm;
  }

  if (stored_temperature) {
    g.field_units = "K";
  } else if (quantity == "temperature") {
    const bool physical = !g.units.is_code_units();
    const double factor =
        physical ? kelvin_per_specific_energy(g.units, g.gamma, mu.value_or(kDefaultMu))
                 : (g.gamma - 1.0);
    g.field.resize(n);
    for (std::size_t i = 0; i < n; ++i) g.field[i] = factor * u[i];
    g.field_units = physical ? "K" : "(gamma - 1) u, code units";
    if (physical) {
      g.field_dims_known = false;
    } else {
      g.field_dims = {2, 0, -2};
      g.field_dims_known = true;
    }
  } else if (field_ds) {
    g.field_units = field_ds->units;
  }
  return g;
}

}  // namespace virial::render
