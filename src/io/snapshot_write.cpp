//! Snapshot writer: header, units, parameters and one dataset per store field
//! that has a snapshot name (ParticleStore::for_each_field), written atomically.
#include <cmath>
#include <cstring>
#include <sstream>
#include <stdexcept>

#include "core/dims.hpp"
#include "core/errors.hpp"
#include "io/snapshot.hpp"
#include "io/snapshot_detail.hpp"

namespace virial::io {

namespace detail {

void write_unit_attrs(hid_t dset, const FieldInfo& info, const SnapshotMeta& meta) {
  // Comoving runs record a star's formation as the scale factor, a number.
  const bool scale_factor = meta.omega0 > 0 && info.dataset == "StellarFormationTime";
  const Dimensions dims = scale_factor ? Dimensions{} : info.dims_at(meta.gamma);
  const ScaleExponents e = scale_exponents(info.dataset, dims, meta);
  const double cgs = meta.units.to_cgs(dims);
  const double physical = cgs * (e.a != 0 ? std::pow(meta.time, e.a) : 1.0) *
                          (e.h != 0 ? std::pow(meta.hubble_param, e.h) : 1.0);
  h5::write_attr(dset, "U_L exponent", dims.length);
  h5::write_attr(dset, "U_M exponent", dims.mass);
  h5::write_attr(dset, "U_t exponent", dims.time);
  h5::write_attr(dset, "U_I exponent", 0.0);
  h5::write_attr(dset, "U_T exponent", 0.0);
  h5::write_attr(dset, "a-scale exponent", e.a);
  h5::write_attr(dset, "h-scale exponent", e.h);
  h5::write_attr(dset, "Conversion factor to CGS (not including cosmological corrections)", cgs);
  h5::write_attr(dset, "Conversion factor to physical CGS (including cosmological corrections)",
                 physical);
  h5::write_attr(dset, "Description", std::string(info.description));
}

std::string units_text(const Dimensions& d) {
  std::ostringstream o;
  o << "L^" << d.length << " M^" << d.mass << " t^" << d.time;
  return o.str();
}

}  // namespace detail

ScaleExponents scale_exponents(std::string_view name, const Dimensions& dims,
                               const SnapshotMeta& meta) {
  if (!(meta.omega0 > 0)) return {};
  const double gamma_c = meta.comoving_gamma > 0 ? meta.comoving_gamma : meta.gamma;
  // Lengths in L/h and masses in M/h with velocities in V: time L/V per h too.
  const double h = -(dims.length + dims.mass + dims.time);
  struct Entry {
    std::string_view name;
    double a;
  };
  const Entry table[] = {
      {"Coordinates", 1},
      {"SmoothingLength", 1},
      {"AccretionRadius", 1},
      {"Velocities", 0.5},  // sqrt(a) dx/dt; a dx/dt is the peculiar velocity
      {"Masses", 0},
      {"ParticleIDs", 0},
      {"Acceleration", 0},  // written as the physical peculiar acceleration
      {"Potential", -1},    // comoving phi; phi / a is the peculiar potential
      {"Density", -3},
      {"InternalEnergy", 0},
      {"Entropy", 3 * (meta.gamma - gamma_c)},  // A_c = A a^(3 (gamma_c - gamma))
      {"Pressure", -3 * gamma_c},               // P_c = a^(3 gamma_c) P
      {"AngularMomentum", 0},                   // x x m p = (a x) x m v_pec
      {"ViscosityParameters", 0},               // dimensionless alpha
      {"DiffusionParameters", 0},               // the conduction switch, a number
      {"StellarFormationTime", 0},              // the scale factor a, a number
      {"InitialMasses", 0},
      {"StarFormationRates", 0},  // Msun/yr, physical
      // Runs with a field are not comoving (integrate/mhd_hooks.cpp): physical.
      {"MagneticFluxDensities", 0},
      {"DivergenceCleaningField", 0},
      {"MagneticDivergences", 0},
  };
  for (const Entry& e : table)
    if (e.name == name) return {e.a, h};
  throw std::logic_error("scale_exponents: no cosmological exponents for dataset '" +
                         std::string(name) + "'");
}

namespace {

using h5::Handle;

Handle make_group(hid_t loc, const std::string& name) {
  return h5::create_group(loc, name);
}

template <int Dim>
void write_header(hid_t file, const ParticleStore<Dim>& store, const Box<Dim>& box,
                  const SnapshotMeta& meta, const FilePiece& piece) {
  Handle hdr = make_group(file, "Header");
  std::vector<std::uint64_t> n(6, 0);
  n[0] = store.count(ParticleType::Gas);
  n[1] = store.count(ParticleType::Collisionless);
  n[3] = store.count(ParticleType::Sink);
  n[4] = store.count(ParticleType::Star);
  h5::write_attr(hdr.get(), "NumPart_ThisFile", n);
  if (piece.num_files == 1) {
    h5::write_attr(hdr.get(), "NumPart_Total", n);
    h5::write_attr(hdr.get(), "NumPart_Total_HighWord", std::vector<std::uint64_t>(6, 0), true);
  } else {
    // GADGET splits totals of 2^32 and more into a low and a high word.
    std::vector<std::uint64_t> lo(6), hi(6);
    for (int t = 0; t < 6; ++t) lo[t] = piece.total[t] & 0xffffffffu, hi[t] = piece.total[t] >> 32;
    h5::write_attr(hdr.get(), "NumPart_Total", lo);
    h5::write_attr(hdr.get(), "NumPart_Total_HighWord", hi, true);
  }
  h5::write_attr(hdr.get(), "MassTable", std::vector<double>(6, 0.0));
  h5::write_attr(hdr.get(), "Time", meta.time);
  h5::write_attr(hdr.get(), "Redshift", meta.redshift);
  if (!box.periodic) {
    h5::write_attr(hdr.get(), "BoxSize", 0.0);
  } else {
    bool cubic = true;
    for (int d = 1; d < Dim; ++d) cubic = cubic && box.size[d] == box.size[0];
    if (cubic) {
      h5::write_attr(hdr.get(), "BoxSize", box.size[0]);
    } else {
      std::vector<double> L(3, 0.0);
      for (int d = 0; d < Dim; ++d) L[d] = box.size[d];
      h5::write_attr(hdr.get(), "BoxSize", L);
    }
  }
  h5::write_attr(hdr.get(), "NumFilesPerSnapshot", std::int64_t{piece.num_files});
  h5::write_attr(hdr.get(), "Dimension", std::int64_t{Dim});
  if (meta.softening > 0) h5::write_attr(hdr.get(), "Softening", meta.softening);
  h5::write_attr(hdr.get(), "Omega0", meta.omega0);
  h5::write_attr(hdr.get(), "OmegaLambda", meta.omega_lambda);
  h5::write_attr(hdr.get(), "HubbleParam", meta.hubble_param);
  h5::write_attr(hdr.get(), "Flag_Entropy_ICs", std::int64_t{0});
  h5::write_attr(hdr.get(), "Flag_DoublePrecision", std::int64_t{1});
  h5::write_attr(hdr.get(), "Code", std::string("virial"));
}

void write_units(hid_t file, const UnitSystem& u) {
  Handle g = make_group(file, "Units");
  h5::write_attr(g.get(), "Unit length in cgs (U_L)", u.length_in_cm);
  h5::write_attr(g.get(), "Unit mass in cgs (U_M)", u.mass_in_g);
  h5::write_attr(g.get(), "Unit time in cgs (U_t)", u.time_in_s());
  h5::write_attr(g.get(), "Unit current in cgs (U_I)", 1.0);
  h5::write_attr(g.get(), "Unit temperature in cgs (U_T)", 1.0);
}

void write_parameters(hid_t file, const SnapshotMeta& meta) {
  Handle g = make_group(file, "Parameters");
  for (const auto& [key, value] : meta.parameters) h5::write_attr(g.get(), key, value);
}

// Writes the datasets of one particle type; `idx` lists the store indices.
template <int Dim>
void write_type(hid_t file, int t, const ParticleStore<Dim>& store,
                const std::vector<std::size_t>& idx, const SnapshotMeta& meta) {
  Handle grp = make_group(file, detail::type_group(t));
  const hsize_t n = idx.size();
  store.for_each_field([&](const FieldInfo& info, const auto& v) {
    using T = detail::elem_t<decltype(v)>;
    if (info.dataset.empty()) return;
    if (info.scope == FieldScope::GasOnly && t != 0) return;
    if (info.scope == FieldScope::SinkOnly && t != 3) return;
    if (info.scope == FieldScope::StarOnly && t != 4) return;
    if (info.scope == FieldScope::StarAndFormingGas && t != 4 && !(t == 0 && meta.star_formation))
      return;
    if (info.member == "sfr" && !meta.star_formation) return;
    // The field of runs with [mhd] only; gas without it has none.
    if (info.group() == FieldGroup::Magnetic && !store.holds(info)) return;
    if (!store.holds(info))
      throw std::runtime_error("the store holds no " + std::string(info.member) +
                               " for the particles of " + detail::type_group(t) +
                               " (its field group was not allocated)");
    if (v.size() != store.size())
      throw std::runtime_error("store field " + std::string(info.member) + " has " +
                               std::to_string(v.size()) + " entries for " +
                               std::to_string(store.size()) + " particles");
    const std::string name(info.dataset);
    Handle dset;
    // Block by block (h5::write_dataset_rows): no copy of the whole field.
    if constexpr (detail::is_vec_v<T>) {
      // Three columns in every dimension (GADGET's layout); the columns out
      // of a 1D / 2D run's dimensions are zero, except the gas velocities of
      // MHD runs, which evolve them (ParticleStore::vel_out).
      constexpr int rows_of_t = T::RowsAtCompileTime;
      const bool out_of_plane =
          info.columns_beyond_dim_from_vel_out && store.holds(FieldGroup::OutOfPlane);
      dset = h5::write_dataset_rows(
          grp.get(), name, H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, sizeof(double), {n, 3},
          [&](hsize_t first, hsize_t rows, void* out) {
            auto* buf = static_cast<double*>(out);
            for (hsize_t k = 0; k < rows; ++k) {
              const std::size_t i = idx[first + k];
              for (int d = 0; d < 3; ++d)
                buf[3 * k + d] = d < rows_of_t ? v[i][d] : out_of_plane ? store.vel_out[i][d] : 0.0;
            }
          },
          meta.gzip_level);
    } else if constexpr (std::is_same_v<T, double> || std::is_same_v<T, std::uint64_t>) {
      const bool is_double = std::is_same_v<T, double>;
      dset = h5::write_dataset_rows(
          grp.get(), name, is_double ? H5T_IEEE_F64LE : H5T_STD_U64LE,
          is_double ? H5T_NATIVE_DOUBLE : H5T_NATIVE_UINT64, sizeof(T), {n},
          [&](hsize_t first, hsize_t rows, void* out) {
            auto* buf = static_cast<T*>(out);
            for (hsize_t k = 0; k < rows; ++k) buf[k] = v[idx[first + k]];
          },
          meta.gzip_level);
    } else {
      throw std::runtime_error("field " + name + " has a type snapshots cannot store");
    }
    detail::write_unit_attrs(dset.get(), info, meta);
  });
}

//! The derived gas datasets of the gas rows `idx` (SnapshotMeta::derived_gas).
template <int Dim>
void write_derived_gas(hid_t group, const ParticleStore<Dim>& store,
                       const std::vector<std::size_t>& idx, const SnapshotMeta& meta) {
  std::vector<double> rho(idx.size()), u(idx.size());
  for (std::size_t k = 0; k < idx.size(); ++k) rho[k] = store.rho[idx[k]], u[k] = store.u[idx[k]];
  for (const DerivedGasField& f : meta.derived_gas(rho, u)) {
    if (f.values.size() != idx.size())
      throw std::runtime_error("derived gas field " + f.name + " has " +
                               std::to_string(f.values.size()) + " values for " +
                               std::to_string(idx.size()) + " gas particles");
    Handle dset = h5::write_dataset(group, f.name, H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, {idx.size()},
                                    f.values.data(), meta.gzip_level);
    for (const char* e : {"U_L exponent", "U_M exponent", "U_t exponent", "U_I exponent"})
      h5::write_attr(dset.get(), e, 0.0);
    h5::write_attr(dset.get(), "U_T exponent", f.temperature_exponent);
    h5::write_attr(dset.get(), "a-scale exponent", 0.0);  // physical values
    h5::write_attr(dset.get(), "h-scale exponent", 0.0);
    h5::write_attr(dset.get(), "Conversion factor to CGS (not including cosmological corrections)",
                   1.0);
    h5::write_attr(dset.get(),
                   "Conversion factor to physical CGS (including cosmological corrections)", 1.0);
    h5::write_attr(dset.get(), "Description", f.description);
  }
}

template <int Dim>
void write_all(hid_t file, const ParticleStore<Dim>& store, const Box<Dim>& box,
               const SnapshotMeta& meta, const FilePiece& piece) {
  write_header(file, store, box, meta, piece);
  write_units(file, meta.units);
  write_parameters(file, meta);
  for (int t : {0, 1, 3, 4}) {
    const auto want = static_cast<ParticleType>(t);
    std::vector<std::size_t> idx;
    idx.reserve(store.count(want));
    for (std::size_t i = 0; i < store.size(); ++i)
      if (store.type[i] == want) idx.push_back(i);
    if (idx.empty()) continue;
    write_type(file, t, store, idx, meta);
    if (t == 0 && meta.derived_gas && store.has_gas_fields()) {
      Handle grp(H5Gopen2(file, detail::type_group(0).c_str(), H5P_DEFAULT));
      write_derived_gas(grp.get(), store, idx, meta);
    }
  }
}

}  // namespace

template <int Dim>
void write_snapshot(const std::string& path, const ParticleStore<Dim>& store, const Box<Dim>& box,
                    const SnapshotMeta& meta) {
  write_snapshot_piece(path, store, box, meta, FilePiece{});
}

template <int Dim>
void write_snapshot_piece(const std::string& path, const ParticleStore<Dim>& store,
                          const Box<Dim>& box, const SnapshotMeta& meta, const FilePiece& piece) {
  if (piece.num_files < 1) throw std::invalid_argument("write_snapshot_piece: num_files < 1");
  if (store.type.size() != store.size())
    throw RuntimeFailure("cannot write snapshot '" + path +
                         "': the particle store is inconsistent");
  if (store.count(ParticleType::Gas) > 0 && !store.has_gas_fields())
    throw RuntimeFailure("cannot write snapshot '" + path +
                         "': the store holds gas but no gas fields");
  h5::write_file_atomically(path, "snapshot",
                            [&](hid_t file) { write_all(file, store, box, meta, piece); });
}

#define VIRIAL_INSTANTIATE(D)                                                                 \
  template void write_snapshot<D>(const std::string&, const ParticleStore<D>&, const Box<D>&, \
                                  const SnapshotMeta&);                                       \
  template void write_snapshot_piece<D>(const std::string&, const ParticleStore<D>&,          \
                                        const Box<D>&, const SnapshotMeta&, const FilePiece&);
VIRIAL_FOR_EACH_DIM(VIRIAL_INSTANTIATE)
#undef VIRIAL_INSTANTIATE

}  // namespace virial::io
