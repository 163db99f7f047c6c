//! Restart checkpoints (io/checkpoint.hpp): every store member by name, raw
//! and bit-exact, plus box and integrator state, committed atomically.
#include "io/checkpoint.hpp"

#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <string_view>

#include "core/dims.hpp"
#include "core/errors.hpp"
#include "io/file_util.hpp"
#include "io/hdf5_util.hpp"
#include "io/snapshot_detail.hpp"

namespace virial::io {

namespace {

using h5::Handle;
// 2: the time bins' state; 3: the PM step; 4: the sink counters; 5: the
// particles' force_cost (the decomposition's weights); 6: the viscosity
// switch's per-particle state (alpha_visc, div_v_prev, t_div_v_prev,
// visc_limiter) and the conduction switch (alpha_cond and its source); 7:
// the energy radiated by cooling (ERadiated; 0 for older formats, whose
// runs had no cooling); 8: stars (type 4) and the store's formation_time,
// initial_mass and sfr (0 for older formats, whose runs had no star formation);
// 9: the energy of stellar feedback (EFeedback; 0 for older formats, whose
// runs had none); 10: the fields of groups the run did not hold
// (ParticleStore's FieldGroup: sinks, stars, the long-range field) have no rows;
// 11: B (b_field, db_dt, b_half) has three components in every dimension,
// and 1D / 2D MHD runs hold the velocities out of their plane (vel_out,
// acc_out, vel_out_half; format 10's 2D field had two columns, read as B_z = 0,
// v_z = 0).
// Formats 4 and 5 are read too: force_cost of format 4 is 0 (never measured:
// unit cost until the next evaluation), and without the switches' state
// their runs (balsara or constant viscosity, no conduction, the only ones
// those versions had) continue as they were.
constexpr std::int64_t kFormatVersion = 11;
constexpr std::int64_t kOldestReadable = 4;

//! The store members that format 8 added (stars and star formation).
bool is_star_formation_state(std::string_view member) {
  return member == "formation_time" || member == "initial_mass" || member == "sfr";
}

//! The store members that format 6 added (the viscosity switch's state).
bool is_viscosity_state(std::string_view member) {
  return member == "alpha_visc" || member == "div_v_prev" || member == "t_div_v_prev" ||
         member == "visc_limiter";
}

std::string restart_dir(const std::string& dir) {
  return (std::filesystem::path(dir) / "restart").string();
}
std::string main_file(const std::string& dir) {
  return restart_dir(dir) + "/checkpoint.h5";
}
std::string prev_file(const std::string& dir) {
  return restart_dir(dir) + "/checkpoint.prev.h5";
}

template <class T>
hid_t mem_type() {
  if constexpr (std::is_same_v<T, double>) return H5T_NATIVE_DOUBLE;
  if constexpr (std::is_same_v<T, std::uint64_t>) return H5T_NATIVE_UINT64;
  if constexpr (std::is_same_v<T, ParticleType>) return H5T_NATIVE_UINT8;
  return H5T_NATIVE_DOUBLE;  // Vec<Dim>: Dim doubles
}

template <int Dim>
void write_all(hid_t file, const ParticleStore<Dim>& store, const Box<Dim>& box,
               const CheckpointState& st) {
  Handle hdr = h5::create_group(file, "Header");
  if (!hdr.valid()) throw std::runtime_error("cannot create /Header");
  const hid_t g = hdr.get();
  h5::write_attr(g, "FormatVersion", kFormatVersion);
  h5::write_attr(g, "Dimension", std::int64_t{Dim});
  h5::write_attr(g, "NumParticles", static_cast<std::int64_t>(store.size()));
  h5::write_attr(g, "HasGasFields", std::int64_t{store.has_gas_fields()});
  h5::write_attr(g, "Periodic", std::int64_t{box.periodic});
  h5::write_attr(g, "BoxSize", std::vector<double>(box.size.data(), box.size.data() + Dim));
  h5::write_attr(g, "Time", st.time);
  h5::write_attr(g, "Step", std::vector<std::uint64_t>{st.step});
  h5::write_attr(g, "NextSnapshot", std::int64_t{st.next_snapshot});
  h5::write_attr(g, "NextOutputTime", st.next_output_time);
  h5::write_attr(g, "Dt", st.dt);
  h5::write_attr(g, "E_tot0", st.E_tot0);
  h5::write_attr(g, "TimeBegin", st.t_begin);
  h5::write_attr(g, "SegmentOpen", std::int64_t{st.segment_open});
  h5::write_attr(g, "SegmentBegin", st.segment_begin);
  h5::write_attr(g, "SegmentEnd", st.segment_end);
  h5::write_attr(g, "TickNow", static_cast<std::int64_t>(st.tick_now));
  h5::write_attr(g, "PmBegin", static_cast<std::int64_t>(st.pm_begin));
  h5::write_attr(g, "PmEnd", static_cast<std::int64_t>(st.pm_end));
  h5::write_attr(g, "SinksFormed", static_cast<std::int64_t>(st.sinks_formed));
  h5::write_attr(g, "SinkAccretions", static_cast<std::int64_t>(st.sink_accretions));
  h5::write_attr(g, "ERadiated", st.E_radiated);
  h5::write_attr(g, "EFeedback", st.E_feedback);
  const std::vector<std::uint8_t> text(st.params_toml.begin(), st.params_toml.end());
  h5::write_dataset(file, "ParamsToml", H5T_STD_U8LE, H5T_NATIVE_UINT8, {text.size()}, text.data());
  Handle grp = h5::create_group(file, "Store");
  if (!grp.valid()) throw std::runtime_error("cannot create /Store");
  store.for_each_field([&](const FieldInfo& info, const auto& v) {
    using T = detail::elem_t<decltype(v)>;
    const std::string name(info.member);
    if constexpr (detail::is_vec_v<T>) {
      // A vector of Vec<Dim> (or of Vec3: B, vel_out) is its rows of doubles
      // per particle, contiguous: written in place, without a copy of the field.
      constexpr int rows = T::RowsAtCompileTime;
      static_assert(sizeof(T) == rows * sizeof(double));
      h5::write_dataset(grp.get(), name, H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE,
                        {v.size(), static_cast<hsize_t>(rows)}, v.empty() ? nullptr : v[0].data());
    } else if constexpr (std::is_same_v<T, double>) {
      h5::write_dataset(grp.get(), name, H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, {v.size()}, v.data());
    } else if constexpr (std::is_same_v<T, std::uint64_t>) {
      h5::write_dataset(grp.get(), name, H5T_STD_U64LE, H5T_NATIVE_UINT64, {v.size()}, v.data());
    } else {
      static_assert(sizeof(T) == 1, "enum fields are stored as one byte");
      h5::write_dataset(grp.get(), name, H5T_STD_U8LE, H5T_NATIVE_UINT8, {v.size()}, v.data());
    }
  });
}

template <int Dim>
CheckpointState read_file(const std::string& path, ParticleStore<Dim>& store, Box<Dim>& box) {
  auto fail = [&](const std::string& msg) -> void {
    throw InputError("checkpoint '" + path + "': " + msg);
  };
  if (!file_exists(path)) fail("does not exist (was the run started with checkpoints on?)");
  Handle file = h5::open_readonly(path);
  if (!file.valid()) fail("cannot be opened as HDF5 (damaged or truncated)");
  CheckpointState st;
  try {
    Handle hdr(H5Gopen2(file.get(), "Header", H5P_DEFAULT));
    if (!hdr.valid()) throw std::runtime_error("no /Header");
    const hid_t g = hdr.get();
    auto one_int = [&](const char* name) {
      auto v = h5::read_attr_ints(g, name);
      if (!v || v->size() != 1) throw std::runtime_error(std::string("missing attribute ") + name);
      return (*v)[0];
    };
    auto one_double = [&](const char* name) {
      auto v = h5::read_attr_doubles(g, name);
      if (!v || v->size() != 1) throw std::runtime_error(std::string("missing attribute ") + name);
      return (*v)[0];
    };
    const std::int64_t version = one_int("FormatVersion");
    if (version < kOldestReadable || version > kFormatVersion)
      fail("was written by an incompatible version of virial (format " + std::to_string(version) +
           ")");
    const std::int64_t dim = one_int("Dimension");
    if (dim != Dim)
      fail("is " + std::to_string(dim) + "-dimensional, not " + std::to_string(Dim) +
           "-dimensional (use checkpoint_dimension to choose)");
    const std::int64_t n = one_int("NumParticles");
    if (n < 0 || n > (std::int64_t{1} << 40)) throw std::runtime_error("bad NumParticles");
    const bool gas = one_int("HasGasFields") != 0;
    box.periodic = one_int("Periodic") != 0;
    auto L = h5::read_attr_doubles(g, "BoxSize");
    if (!L || L->size() != Dim) throw std::runtime_error("bad BoxSize");
    for (int d = 0; d < Dim; ++d) box.size[d] = (*L)[d];
    st.time = one_double("Time");
    auto step = h5::read_attr_ints(g, "Step");
    if (!step || step->size() != 1) throw std::runtime_error("missing attribute Step");
    st.step = static_cast<std::uint64_t>((*step)[0]);
    st.next_snapshot = static_cast<int>(one_int("NextSnapshot"));
    st.next_output_time = one_double("NextOutputTime");
    st.dt = one_double("Dt");
    st.E_tot0 = one_double("E_tot0");
    st.t_begin = one_double("TimeBegin");
    st.segment_open = one_int("SegmentOpen") != 0;
    st.segment_begin = one_double("SegmentBegin");
    st.segment_end = one_double("SegmentEnd");
    st.tick_now = static_cast<std::uint64_t>(one_int("TickNow"));
    st.pm_begin = static_cast<std::uint64_t>(one_int("PmBegin"));
    st.pm_end = static_cast<std::uint64_t>(one_int("PmEnd"));
    st.sinks_formed = static_cast<std::uint64_t>(one_int("SinksFormed"));
    st.sink_accretions = static_cast<std::uint64_t>(one_int("SinkAccretions"));
    if (version >= 7) st.E_radiated = one_double("ERadiated");
    if (version >= 9) st.E_feedback = one_double("EFeedback");
    auto ti = h5::dataset_info(file.get(), "ParamsToml");
    if (ti.dims.size() != 1) throw std::runtime_error("bad ParamsToml");
    std::vector<std::uint8_t> text(ti.dims[0]);
    if (!text.empty()) h5::read_dataset(file.get(), "ParamsToml", H5T_NATIVE_UINT8, text.data());
    st.params_toml.assign(text.begin(), text.end());
    ParticleStore<Dim> s;
    Handle grp(H5Gopen2(file.get(), "Store", H5P_DEFAULT));
    if (!grp.valid()) throw std::runtime_error("no /Store");
    // The field groups the run held: those whose fields have a row per particle.
    FieldGroups groups = FieldGroups{}.with(FieldGroup::Gas, gas);
    s.for_each_field([&](const FieldInfo& info, const auto&) {
      const FieldGroup g = info.group();
      if (g == FieldGroup::Common || g == FieldGroup::Gas || n == 0) return;
      const std::string name(info.member);
      if (!h5::exists(grp.get(), name)) return;
      auto di = h5::dataset_info(grp.get(), name);
      if (!di.dims.empty() && di.dims[0] == static_cast<hsize_t>(n)) groups = groups.with(g);
    });
    s.resize(static_cast<std::size_t>(n), groups);
    s.for_each_field([&](const FieldInfo& info, auto& v) {
      using T = detail::elem_t<decltype(v)>;
      const std::string name(info.member);
      if (!s.holds(info)) return;  // a group the run did not hold (its dataset has no rows)
      if (!h5::exists(grp.get(), name)) {
        if (version < 5 && info.member == "force_cost") return;      // resized: 0, never measured
        if (version < 6 && is_viscosity_state(info.member)) return;  // 0: not read by their runs
        if (version < 6 && (info.member == "alpha_cond" || info.member == "alpha_cond_source"))
          return;  // resized: 0, the switch of a run without conduction
        if (version < 8 && is_star_formation_state(info.member))
          return;  // resized: 0, a run without stars
        fail("has no field " + name + " (written by an older virial? restart from a snapshot)");
      }
      auto di = h5::dataset_info(grp.get(), name);
      hsize_t rows = 1;
      if constexpr (detail::is_vec_v<T>) rows = T::RowsAtCompileTime;
      const bool vector_ok =
          di.dims.size() == 2 && (di.dims[1] == rows || (version < 11 && di.dims[1] == Dim));
      const bool ok = !di.dims.empty() && di.dims[0] == v.size() &&
                      (detail::is_vec_v<T> ? vector_ok : di.dims.size() == 1);
      if (!ok)
        fail("field " + name + " has the wrong shape for " + std::to_string(n) + " particles");
      if (v.empty()) return;
      if constexpr (detail::is_vec_v<T>) {
        const hsize_t cols = di.dims[1];
        std::vector<double> buf(cols * v.size());
        h5::read_dataset(grp.get(), name, H5T_NATIVE_DOUBLE, buf.data());
        for (std::size_t i = 0; i < v.size(); ++i) {
          v[i].setZero();
          for (hsize_t d = 0; d < cols; ++d) v[i][d] = buf[cols * i + d];
        }
      } else {
        h5::read_dataset(grp.get(), name, mem_type<T>(), v.data());
      }
    });
    for (auto t : s.type)
      if (t != ParticleType::Gas && t != ParticleType::Collisionless && t != ParticleType::Sink &&
          t != ParticleType::Star)
        fail("holds an invalid particle type");
    store = std::move(s);
  } catch (const InputError&) {
    throw;
  } catch (const std::runtime_error& e) {
    fail(std::string("is damaged: ") + e.what());
  }
  return st;
}

}  // namespace

template <int Dim>
void write_checkpoint(const std::string& dir, const ParticleStore<Dim>& store, const Box<Dim>& box,
                      const CheckpointState& state) {
  const std::string rdir = restart_dir(dir);
  std::error_code ec;
  std::filesystem::create_directories(rdir, ec);
  if (ec) throw RuntimeFailure("cannot create checkpoint folder '" + rdir + "': " + ec.message());
  const std::string path = main_file(dir);
  h5::QuietErrors quiet;
  TmpFile tmp(path + ".tmp");
  try {
    {
      Handle file = h5::create_file(tmp.path());
      if (!file.valid()) throw std::runtime_error("cannot create '" + tmp.path() + "'");
      write_all(file.get(), store, box, state);
      if (H5Fflush(file.get(), H5F_SCOPE_GLOBAL) < 0)
        throw std::runtime_error("cannot flush (disk full?)");
      if (!file.reset()) throw std::runtime_error("cannot close the file (disk full?)");
    }
    fsync_path(tmp.path());
    if (file_exists(path)) {
      // Keep the previous checkpoint: hard-link it to a temporary name, rename that over prev.
      const std::string prev_tmp = prev_file(dir) + ".tmp";
      ::unlink(prev_tmp.c_str());
      if (::link(path.c_str(), prev_tmp.c_str()) == 0) {
        if (std::rename(prev_tmp.c_str(), prev_file(dir).c_str()) != 0) ::unlink(prev_tmp.c_str());
      }
    }
    commit_file(tmp.path(), path);
    tmp.commit();
  } catch (const RuntimeFailure& e) {
    throw RuntimeFailure(std::string(e.what()) + " (the previous checkpoint is kept)");
  } catch (const std::exception& e) {
    throw RuntimeFailure("cannot write checkpoint '" + path + "': " + e.what() +
                         " (the previous checkpoint is kept)");
  }
}

std::string checkpoint_path(const std::string& dir, CheckpointFile which) {
  return which == CheckpointFile::Main ? main_file(dir) : prev_file(dir);
}

template <int Dim>
CheckpointState read_checkpoint_file(const std::string& dir, CheckpointFile which,
                                     ParticleStore<Dim>& store, Box<Dim>& box) {
  h5::QuietErrors quiet;
  return read_file(checkpoint_path(dir, which), store, box);
}

bool is_dimension_mismatch(const InputError& e) {
  return std::string(e.what()).find("-dimensional") != std::string::npos;
}

std::optional<std::uint64_t> checkpoint_step(const std::string& path) {
  h5::QuietErrors quiet;
  if (!file_exists(path)) return std::nullopt;
  Handle file = h5::open_readonly(path);
  if (!file.valid()) return std::nullopt;
  Handle hdr(H5Gopen2(file.get(), "Header", H5P_DEFAULT));
  if (!hdr.valid()) return std::nullopt;
  try {
    auto v = h5::read_attr_ints(hdr.get(), "Step");
    if (v && v->size() == 1 && (*v)[0] >= 0) return static_cast<std::uint64_t>((*v)[0]);
  } catch (const std::runtime_error&) {
  }
  return std::nullopt;
}

std::string fallback_warning(const std::string& reason, const std::string& main,
                             std::optional<std::uint64_t> main_step, const std::string& prev,
                             std::uint64_t prev_step) {
  const std::string main_at = main_step ? "step " + std::to_string(*main_step) : "step unreadable";
  return "virial: warning: " + reason + "; continuing from " + prev + " (step " +
         std::to_string(prev_step) + ") instead of " + main + " (" + main_at +
         "): the steps after " + std::to_string(prev_step) + " are run again";
}

template <int Dim>
CheckpointState read_checkpoint(const std::string& dir, ParticleStore<Dim>& store, Box<Dim>& box,
                                std::string* warning) {
  if (warning) warning->clear();
  try {
    return read_checkpoint_file(dir, CheckpointFile::Main, store, box);
  } catch (const InputError& e) {
    if (!file_exists(prev_file(dir)) || is_dimension_mismatch(e)) throw;
    CheckpointState st = read_checkpoint_file(dir, CheckpointFile::Previous, store, box);
    if (warning)
      *warning =
          fallback_warning(e.what(), "'" + main_file(dir) + "'", checkpoint_step(main_file(dir)),
                           "'" + prev_file(dir) + "'", st.step);
    return st;
  }
}

int checkpoint_dimension(const std::string& dir) {
  h5::QuietErrors quiet;
  for (const std::string& path : {main_file(dir), prev_file(dir)}) {
    if (!file_exists(path)) continue;
    Handle file = h5::open_readonly(path);
    if (!file.valid()) continue;
    Handle hdr(H5Gopen2(file.get(), "Header", H5P_DEFAULT));
    if (!hdr.valid()) continue;
    try {
      auto v = h5::read_attr_ints(hdr.get(), "Dimension");
      if (v && v->size() == 1 && (*v)[0] >= 1 && (*v)[0] <= 3) return static_cast<int>((*v)[0]);
    } catch (const std::runtime_error&) {
    }
  }
  throw InputError("no readable checkpoint in '" + restart_dir(dir) +
                   "' (expected checkpoint.h5; is DIR the output folder of a run?)");
}

#define VIRIAL_INSTANTIATE(D)                                                                   \
  template void write_checkpoint<D>(const std::string&, const ParticleStore<D>&, const Box<D>&, \
                                    const CheckpointState&);                                    \
  template CheckpointState read_checkpoint_file<D>(const std::string&, CheckpointFile,          \
                                                   ParticleStore<D>&, Box<D>&);                 \
  template CheckpointState read_checkpoint<D>(const std::string&, ParticleStore<D>&, Box<D>&,   \
                                              std::string*);
VIRIAL_FOR_EACH_DIM(VIRIAL_INSTANTIATE)
#undef VIRIAL_INSTANTIATE

}  // namespace virial::io
