//! The run loop around Simulation::step: output schedule, statistics rows,
//! snapshots, checkpoints and the progress line.
#include "driver/run.hpp"

#include <omp.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <optional>
#include <string>

#include "core/errors.hpp"
#include "core/units_params.hpp"
#include "driver/cooling_fields.hpp"
#include "driver/cosmological_run.hpp"
#include "driver/distributed_summary.hpp"
#include "driver/output_dir.hpp"
#include "driver/output_schedule.hpp"
#include "driver/params_file.hpp"
#include "driver/progress.hpp"
#include "driver/resume.hpp"
#include "driver/sink_log.hpp"
#include "driver/statistics_log.hpp"
#include "driver/stop_request.hpp"
#include "integrate/diagnostics.hpp"
#include "integrate/simulation.hpp"
#include "io/checkpoint.hpp"
#include "io/file_util.hpp"
#include "io/snapshot.hpp"
#include "parallel/collective.hpp"
#include "parallel/snapshot_set.hpp"

namespace virial::driver {
namespace fs = std::filesystem;
namespace {

std::string snapshot_name(const std::string& dir, int index) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "snapshot_%04d.h5", index);
  return (fs::path(dir) / buf).string();
}

//! Everything the loop needs besides the Simulation itself.
struct LoopState {
  std::string out_dir;
  std::uint64_t step = 0;
  int next_snapshot = 0;
  double E_tot0 = 0;
  double t_begin = 0;
  //! omp_get_wtime() before the first forces (start or resume): the phase
  //! times include them, so the wall clock does too.
  double wall0 = 0;
  //! The processes of the run (one for restarts and plain runs).
  std::optional<parallel::Communicator> comm;
};

using integrate::measure;
using integrate::PhaseTimes;
using integrate::ScopedTimer;
using integrate::Simulation;

//! Reports the gas particles a density pass had to limit (`what`, with the
//! cause and the fix in `why`): at the first step that has any, and whenever
//! the count doubles.
class LimitReport {
 public:
  LimitReport(std::string what, std::string why) : what_(std::move(what)), why_(std::move(why)) {}
  void check(std::size_t n, const std::string& when, ProgressLine& progress) {
    if (n == 0 || n < 2 * reported_) return;
    reported_ = n;
    max_ = std::max(max_, n);
    progress.message("virial: warning: " + what_ + " for " + std::to_string(n) +
                     " gas particles at " + when + " (" + why_ + ")");
  }
  //! The closing summary line (to anything with message()), when any step had some.
  template <class Out>
  void summary(Out& progress) const {
    if (max_ > 0)
      progress.message("virial: " + what_ + " for up to " + std::to_string(max_) +
                       " gas particles in a step");
  }

 private:
  std::string what_, why_;
  std::size_t reported_ = 0, max_ = 0;
};

template <int Dim>
int run_loop(Simulation<Dim>& sim, const RunParams& p, LoopState& st, bool appending) {
  // Cosmological runs: the variable is ln a, outputs at the redshifts and z_end.
  const RunClock clock = make_clock(p);
  const bool cosmo = clock.cosmological();
  const double end = cosmo ? std::log(clock.a_end) : p.time.t_end;
  const OutputSchedule schedule =
      cosmo ? OutputSchedule(st.t_begin, end, 0, clock.output_taus())
            : OutputSchedule(st.t_begin, p.time.t_end, p.output.interval, p.output.extra_times);
  // Several processes: process 0 writes statistics.txt and the progress
  // line; snapshots are sets of one file per process; every collective call
  // (conserved(), global_count(), the snapshot) is made by all.
  const bool several = st.comm && st.comm->size() > 1;
  const bool root = !several || st.comm->is_root();
  std::optional<StatisticsLog> stats;
  std::optional<ProgressLine> progress_line;
  std::optional<SinkLog> sink_log;
  const parallel::Communicator* comm = st.comm ? &*st.comm : nullptr;
  auto open_logs = [&] {
    if (!root) return;
    const UnitSystem units = p.units.system();
    stats.emplace((fs::path(st.out_dir) / "statistics.txt").string(), appending,
                  StatisticsColumns{cosmo, p.sinks.enabled, sim.cooling() != nullptr,
                                    sim.star_formation() != nullptr, sim.feedback() != nullptr,
                                    sim.magnetic()},
                  p.units.given() ? &units : nullptr);
    if (p.sinks.enabled)
      sink_log.emplace((fs::path(st.out_dir) / "sinks.txt").string(), appending, st.step,
                       p.units.given() ? std::optional(units) : std::nullopt);
    progress_line.emplace(sim.time(), end, cosmo);
  };
  if (several)
    parallel::run_collectively(*st.comm, open_logs);
  else
    open_logs();
  // Output of process 0 only (the others' calls do nothing).
  struct Progress {
    std::optional<ProgressLine>& line;
    void message(const std::string& text) {
      if (line) line->message(text);
    }
    void update(double time, std::uint64_t step, double dt, double err, double wall,
                std::size_t n) {
      if (line) line->update(time, step, dt, err, wall, n);
    }
  } progress{progress_line};
  for (const std::string& w : schedule.warnings()) progress.message("virial: warning: " + w);
  const std::uint64_t n_total = sim.global_count();
  const double wall0 = st.wall0;
  double last_checkpoint = omp_get_wtime();
  io::SnapshotMeta meta{0, 0, p.gravity.enabled ? p.gravity.softening : 0, {}, {}};
  meta.parameters = parameter_attributes(p);
  meta.gamma = p.hydro.gamma;  // the units of the Entropy field depend on it
  meta.gzip_level = p.output.gzip_level();
  if (p.units.given()) meta.units = p.units.system();
  if (cosmo) {
    meta.omega0 = p.cosmology.omega_m;
    meta.omega_lambda = p.cosmology.omega_lambda;
    meta.hubble_param = p.cosmology.h;
    meta.comoving_gamma = sim.coordinate().gamma();
  }
  LimitReport clamps("the grad-h factor was clamped (f <= 10)",
                     "(nearly) coincident particles; docs/physics.md §3");
  // Periodic boxes only: in open boxes the cap (twice the root cell) holds
  // particles that have left the gas, which is no error of the run.
  LimitReport caps("the smoothing length was capped at half the periodic box",
                   "fewer than hydro.n_ngb neighbours fit within half the box: lower "
                   "hydro.n_ngb or use more particles; docs/physics.md §3");

  auto write_snapshot = [&] {
    ScopedTimer t(sim.times().io);
    io::SnapshotMeta m = meta;
    m.time = sim.time();
    m.star_formation = sim.star_formation() != nullptr;
    if (sim.cooling()) {
      const double a = clock.scale_factor(sim.time());
      m.derived_gas = [&sim, a](std::span<const double> rho, std::span<const double> u) {
        return cooling_fields(*sim.cooling(), a, rho, u);
      };
    }
    const std::string path = snapshot_name(st.out_dir, st.next_snapshot);
    auto write = [&](const ParticleStore<Dim>& s) {
      if (!several)
        io::write_snapshot(path, s, sim.box(), m);
      else if (p.output.single_file)
        parallel::write_snapshot_gathered(*st.comm, path, s, sim.box(), m);
      else
        parallel::write_snapshot_set(*st.comm, path, s, sim.box(), m);
    };
    if (cosmo) {  // header Time = a, velocities sqrt(a) dx/dt, physical accelerations
      m.time = clock.scale_factor(sim.time());
      m.redshift = 1.0 / m.time - 1.0;
      write(snapshot_store(sim.store(), m.time, m.comoving_gamma));
    } else {
      write(sim.store());
    }
    ++st.next_snapshot;
    return path;
  };
  auto checkpoint = [&](double dt) {
    ScopedTimer t(sim.times().io);
    io::CheckpointState cs;
    cs.time = sim.time();
    cs.step = st.step;
    cs.next_snapshot = st.next_snapshot;
    cs.next_output_time = schedule.next_after(sim.time());
    cs.dt = dt;
    cs.E_tot0 = st.E_tot0;
    cs.t_begin = st.t_begin;
    cs.params_toml = to_toml(p);
    const integrate::TimeLineState tl = sim.timeline();
    cs.segment_open = tl.open;
    cs.segment_begin = tl.line.t_begin;
    cs.segment_end = tl.line.t_end;
    cs.tick_now = tl.ti_now;
    cs.pm_begin = tl.pm_begin;
    cs.pm_end = tl.pm_end;
    cs.sinks_formed = sim.sinks_formed();
    cs.sink_accretions = sim.sink_accretions();
    cs.E_radiated = sim.radiated();
    cs.E_feedback = sim.feedback_energy();
    if (several) {  // one piece per process, restartable with as many
      const std::string piece = checkpoint_piece(st.out_dir, st.comm->rank(), st.comm->size());
      parallel::run_collectively(*st.comm,
                                 [&] { io::write_checkpoint(piece, sim.store(), sim.box(), cs); });
    } else {
      io::write_checkpoint(st.out_dir, sim.store(), sim.box(), cs);
    }
    last_checkpoint = omp_get_wtime();
  };
  // |dE/E| is reported only where E_tot + E_radiated - E_feedback is
  // conserved (E_radiated: cooling's net loss; E_feedback: the supernova
  // energy given to the gas): not in comoving coordinates (the
  // Layzer-Irvine term is not integrated), not for isothermal or barotropic
  // gas (the EOS radiates the work of compression) and not with sinks or
  // star formation (accreted gas and new stars take mass from the gas, and
  // the SPH density of the gas around them, with its energy at fixed
  // entropy, changes with it).
  const bool energy_conserved = !cosmo && !p.sinks.enabled && !sim.star_formation() &&
                                (!sim.hydro() || sim.hydro()->evolves_entropy());
  auto rel_error = [&](const Conserved& c) {
    return st.E_tot0 != 0
               ? std::abs(c.E_tot() + c.E_radiated - c.E_feedback - st.E_tot0) / std::abs(st.E_tot0)
               : 0.0;
  };

  // "t = ..." or, in cosmological runs (whose variable is ln a), "a = ..., z = ..." for the
  // messages.
  auto when = [&] {
    char w[64];
    const double a = clock.scale_factor(sim.time());
    if (cosmo)
      std::snprintf(w, sizeof w, "a = %.6g, z = %.6g", a, 1.0 / a - 1.0);
    else
      std::snprintf(w, sizeof w, "t = %.6g", sim.time());
    return std::string(w);
  };
  if (!appending) {
    const Conserved c0 = sim.conserved();
    st.E_tot0 = c0.E_tot();
    if (stats)
      stats->write(st.step, clock.time(sim.time()), 0.0, c0, 0.0, n_total,
                   clock.scale_factor(sim.time()));
    log_sinks(sink_log, sim, comm, st.step, true);
    const std::string path = write_snapshot();
    progress.message("virial: " + path + " at " +
                     (cosmo ? when() : "t = " + std::to_string(sim.time())) +
                     ", E_tot = " + std::to_string(st.E_tot0));
  }

  auto too_short = [&](double dt) {
    checkpoint(dt);
    throw RuntimeFailure("time step " + std::to_string(dt) + " at " + when() +
                         " fell below [time] dt_min = " + std::to_string(p.time.dt_min) +
                         " (a checkpoint was written; check the ICs, softening and courant)");
  };
  double dt = 0;
  std::uint64_t updates = 0;  // particles whose forces were computed, this run
  for (double target = schedule.next_after(sim.time()); schedule.has_next_after(sim.time());
       target = schedule.next_after(sim.time())) {
    bool lands = false;
    std::size_t n_active = n_total;
    if (sim.block_steps()) {
      // The target is reached when every particle's step ends on it.
      const integrate::BinStep r = sim.step_bins(target);
      if (r.too_short > 0) too_short(r.too_short);
      dt = r.dt;
      lands = r.synchronised;
      n_active = r.n_active;
    } else {
      dt = step_towards(sim.timestep(), sim.time(), target, lands);
      if (!(dt >= p.time.dt_min)) too_short(dt);
      sim.step(dt);
      if (lands) sim.set_time(target);
    }
    updates += n_active;
    ++st.step;
    const double wall = omp_get_wtime() - wall0;
    const Conserved c = sim.conserved();
    if (!stats) {
    } else if (cosmo) {
      const double t = clock.time(sim.time());
      stats->write(st.step, t, t - clock.time(sim.time() - dt), c, wall, n_active,
                   clock.scale_factor(sim.time()));
    } else {
      stats->write(st.step, sim.time(), dt, c, wall, n_active);
    }
    log_sinks(sink_log, sim, comm, st.step, lands);
    if (root) {
      clamps.check(sim.density_stats().n_grad_h_clamped, when(), *progress_line);
      if (sim.box().periodic) caps.check(sim.density_stats().n_capped, when(), *progress_line);
    }
    if (lands) {
      const std::string path = write_snapshot();
      char line[256];
      if (!energy_conserved)
        std::snprintf(line, sizeof line, "virial: %s at %s (step %llu)", path.c_str(),
                      when().c_str(), static_cast<unsigned long long>(st.step));
      else
        std::snprintf(line, sizeof line, "virial: %s at %s (step %llu, |dE/E| = %.3e)",
                      path.c_str(), when().c_str(), static_cast<unsigned long long>(st.step),
                      rel_error(c));
      progress.message(line);
    }
    progress.update(sim.time(), st.step, dt, energy_conserved ? rel_error(c) : std::nan(""), wall,
                    n_active);
    // A signal may reach the processes at different steps: they stop together.
    const bool stop = several ? !parallel::all_true(*st.comm, !stop_requested()) : stop_requested();
    if (stop) {
      checkpoint(dt);
      progress.message("virial: stopped by signal " + std::to_string(stop_signal()) + " at " +
                       when() + "; checkpoint written, continue with: virial restart " +
                       st.out_dir);
      return kStoppedBySignal;
    }
    // Several processes: process 0's clock decides, for all.
    bool due = omp_get_wtime() - last_checkpoint > p.output.restart_interval;
    if (several) due = !parallel::all_true(*st.comm, !(root && due));
    if (due) checkpoint(dt);
  }
  checkpoint(dt);
  const PhaseTimes& tm = sim.times();
  const double wall = omp_get_wtime() - wall0;
  char line[512];
  std::snprintf(
      line, sizeof line,
      "virial: reached %s in %llu steps, %.1f s (tree %.1f, density %.1f, hydro %.1f, "
      "gravity %.1f, integrate %.1f, I/O %.1f s); %.3g particle updates/s (%.3g force "
      "evaluations per particle)",
      when().c_str(), static_cast<unsigned long long>(st.step), wall, tm.tree, tm.density, tm.hydro,
      tm.gravity, tm.integrate, tm.io, wall > 0 ? static_cast<double>(updates) / wall : 0.0,
      static_cast<double>(updates) / static_cast<double>(std::max<std::uint64_t>(1, n_total)));
  progress.message(line);
  std::uint64_t refreshes = sim.neighbour_refreshes();
  if (several) refreshes = st.comm->allreduce(refreshes, parallel::Op::Sum);
  if (refreshes > 0) {
    std::snprintf(
        line, sizeof line,
        "virial: %.3g density evaluations per particle for inactive neighbours of "
        "active particles (time.refresh_neighbours)",
        static_cast<double>(refreshes) / static_cast<double>(std::max<std::uint64_t>(1, n_total)));
    progress.message(line);
  }
  if (several)
    for (const std::string& l :
         distributed_summary(*st.comm, tm, sim.distributed_times(), sim.store().size(), wall))
      progress.message(l);
  if (sim.sinks_formed() > 0 || sim.sink_accretions() > 0)
    progress.message("virial: " + std::to_string(sim.sinks_formed()) + " sinks formed, " +
                     std::to_string(sim.sink_accretions()) + " gas particles accreted");
  clamps.summary(progress);
  caps.summary(progress);
  return 0;
}

std::string units_text(const UnitSystem& u) {
  return "length " + format_double(u.length_in_cm) + " cm, mass " + format_double(u.mass_in_g) +
         " g, velocity " + format_double(u.velocity_in_cm_per_s) + " cm/s";
}

//! [units] against the IC file's /Units (docs/interface.md "Units"): physical
//! /Units must agree with [units], or are adopted when there is no [units]
//! (G then becomes Newton's constant in them).
void resolve_ic_units(RunParams& p, const UnitSystem& file) {
  if (file.is_code_units()) return;
  const std::string what = "IC file '" + p.ic.file + "'";
  if (p.units.given()) {
    check_units_agree(p.units, file, what);
    return;
  }
  if (p.was_given("gravity.G"))
    throw InputError(what + " has physical /Units (" + units_text(file) +
                     "), which the run adopts, so G is Newton's constant in them (" +
                     format_double(file.gravitational_constant()) +
                     "), but gravity.G = " + format_double(p.gravity.G) +
                     " is given too: remove gravity.G (or give [units] to say which units)");
  p.units.length_in_cm = file.length_in_cm;
  p.units.mass_in_g = file.mass_in_g;
  p.units.velocity_in_cm_per_s = file.velocity_in_cm_per_s;
  p.resolve_units();
}

//! hydro.gamma against the adiabatic index the IC file was written with (the
//! unit exponents of its PartType0/Entropy, docs/interface.md): adopted when
//! hydro.gamma is not given; a given one that differs is kept (a run may
//! change the gas's index on purpose), with a warning, as the pressures
//! then differ from the generator's P = (gamma - 1) rho u. Returns the line
//! to print (empty: nothing to say).
std::string resolve_ic_gamma(RunParams& p, const io::SnapshotMeta& file) {
  if (!p.hydro.enabled || !file.gamma_in_file) return "";
  const std::string what = "the IC file '" + p.ic.file + "'";
  if (!p.was_given("hydro.gamma")) {
    const bool changed = std::abs(file.gamma - p.hydro.gamma) > 1e-9 * p.hydro.gamma;
    p.hydro.gamma = file.gamma;
    return changed ? "virial: hydro.gamma = " + format_double(file.gamma) + " from " + what +
                         " (its Entropy units), as hydro.gamma is not given"
                   : "";
  }
  if (p.hydro.eos != "adiabatic" || std::abs(file.gamma - p.hydro.gamma) <= 1e-6 * p.hydro.gamma)
    return "";
  return "virial: warning: hydro.gamma = " + format_double(p.hydro.gamma) + " but " + what +
         " was written for gamma = " + format_double(file.gamma) +
         " (its Entropy units): its pressures (gamma - 1) rho u change by the factor " +
         format_double(std::round(1e4 * (p.hydro.gamma - 1) / (file.gamma - 1)) / 1e4) +
         "; drop hydro.gamma to run the file's gas";
}

//! A 1D / 2D IC file's gas velocities out of the run's dimensions (vel_out)
//! are evolved only with [mhd], whose magnetic stress is the one force out of
//! the line or plane; a run without it releases them (Simulation::
//! hold_field_groups). Returns the warning to print when they are not all 0
//! (empty: nothing to say). Collective on several processes.
template <int Dim>
std::string dropped_out_of_plane_line(const RunParams& p, const ParticleStore<Dim>& s,
                                      const parallel::Communicator& comm) {
  if (Dim == 3 || p.mhd.enabled) return "";
  double v_max = 0.0;
  if (s.holds(FieldGroup::OutOfPlane))
    for (std::size_t i = 0; i < s.size(); ++i)
      if (s.type[i] == ParticleType::Gas)
        for (int d = Dim; d < 3; ++d) v_max = std::max(v_max, std::abs(s.vel_out[i][d]));
  v_max = comm.allreduce(v_max, parallel::Op::Max);
  if (!(v_max > 0.0)) return "";
  const std::string cols = Dim == 1 ? "columns 2 and 3 (v_y, v_z)" : "column 3 (v_z)";
  return "virial: warning: the IC file '" + p.ic.file + "' gives the gas velocities out of the " +
         std::to_string(Dim) + "D run's dimensions (PartType0/Velocities " + cols +
         ", max |v| = " + format_double(v_max) +
         "); only [mhd] runs evolve them, so this run ignores them and its snapshots write 0 "
         "there: enable [mhd] or set them to 0 in the file";
}

template <int Dim>
int run_new_dim(const RunParams& params_in, const std::string& out_dir,
                const parallel::Communicator& comm, bool overwrite) {
  const bool several = comm.size() > 1;
  // Several processes: each reads its share of the file (or of the set).
  io::Loaded<Dim> ic = several ? parallel::read_snapshot_set<Dim>(comm, params_in.ic.file)
                               : io::read_particles<Dim>(params_in.ic.file);
  // Defaults that depend on the dimension or the IC file are resolved here, so
  // that params-used.toml and the checkpoint say what was used.
  RunParams params = params_in;
  resolve_ic_units(params, ic.meta.units);
  const std::string gamma_line = resolve_ic_gamma(params, ic.meta);
  if (!gamma_line.empty() && comm.is_root())
    std::fprintf(gamma_line.starts_with("virial: warning") ? stderr : stdout, "%s\n",
                 gamma_line.c_str());
  const std::string dropped = dropped_out_of_plane_line(params, ic.store, comm);
  if (!dropped.empty() && comm.is_root()) std::fprintf(stderr, "%s\n", dropped.c_str());
  const std::string adopted = adopt_ic_softening(params, ic.meta.softening);
  if (!adopted.empty() && comm.is_root()) std::printf("%s\n", adopted.c_str());
  params.hydro.n_ngb = params.hydro.neighbours(Dim);
  const RunClock clock = make_clock(params);
  // Cosmological runs integrate in ln a from the IC file's Time = a.
  const double start =
      clock.cosmological() ? prepare_cosmological_ic(params, clock, ic, comm) : ic.meta.time;
  Simulation<Dim> sim(params.simulation(), std::move(ic.store), ic.box, start);
  sim.distribute(comm);
  auto prepare = [&] {
    if (comm.is_root()) {
      make_output_dir(out_dir);
      if (overwrite) clear_run_outputs(out_dir, {params_in.ic.file});
      io::write_text_atomically((fs::path(out_dir) / "params-used.toml").string(), to_toml(params));
    }
  };
  if (several)
    parallel::run_collectively(comm, prepare);
  else
    prepare();
  LoopState st;
  st.comm = comm;
  st.out_dir = out_dir;
  st.t_begin = start;
  if (!clock.cosmological() && params.time.t_end < st.t_begin) {
    throw InputError("[time] t_end = " + std::to_string(params.time.t_end) +
                     " is before the IC file's Time = " + std::to_string(st.t_begin) +
                     " (t_end = Time writes only snapshot_0000 with densities and forces)");
  }
  st.wall0 = omp_get_wtime();
  sim.start();
  return run_loop(sim, params, st, /*appending=*/false);
}

template <int Dim>
int run_restart_dim(const std::string& dir, const parallel::Communicator& comm) {
  ParticleStore<Dim> store;
  Box<Dim> box;
  const io::CheckpointState cs = read_run_checkpoint(dir, comm, store, box);
  RunParams params = parse_params_text(cs.params_toml, dir + "/restart (checkpoint parameters)");
  Simulation<Dim> sim(params.simulation(), std::move(store), box, cs.time);
  sim.distribute(comm);
  sim.set_timeline(
      {cs.segment_open, {cs.segment_begin, cs.segment_end}, cs.tick_now, cs.pm_begin, cs.pm_end});
  sim.set_sink_counts(cs.sinks_formed, cs.sink_accretions);
  sim.set_radiated(cs.E_radiated);
  sim.set_feedback_energy(cs.E_feedback);
  const double wall0 = omp_get_wtime();
  sim.resume();
  LoopState st;
  st.wall0 = wall0;
  st.out_dir = dir;
  st.step = cs.step;
  st.next_snapshot = cs.next_snapshot;
  st.E_tot0 = cs.E_tot0;
  st.t_begin = cs.t_begin;
  st.comm = comm;
  parallel::run_collectively(comm, [&] {
    if (comm.is_root()) truncate_statistics((fs::path(dir) / "statistics.txt").string(), cs.step);
  });
  return run_loop(sim, params, st, /*appending=*/true);
}

}  // namespace

int run_new(const RunParams& params, const std::string& out_dir, const parallel::Communicator& comm,
            bool overwrite) {
  install_stop_handlers();
  // A forgotten ic.file would otherwise run the default's file, if one of that name exists.
  if (!params.was_given("ic.file"))
    throw InputError(
        "no IC file: ic.file is required by `virial run` (the initial conditions, "
        "HDF5 or GADGET binary, e.g. from `virial ic`); give [ic] file = \"PATH\" "
        "in the parameter file or --set ic.file=PATH");
  parallel::run_collectively(comm, [&] {
    if (comm.is_root()) check_output_dir_unused(out_dir, overwrite);
  });
  // A set of files is inspected by its first piece (headers only).
  const int dim = io::inspect_piece(io::find_snapshot_files(params.ic.file).paths.at(0)).dimension;
  switch (dim) {
    case 1:
      return run_new_dim<1>(params, out_dir, comm, overwrite);
    case 2:
      return run_new_dim<2>(params, out_dir, comm, overwrite);
    case 3:
      return run_new_dim<3>(params, out_dir, comm, overwrite);
    default:
      throw InputError("IC file '" + params.ic.file + "': Dimension must be 1, 2 or 3");
  }
}

int run_restart(const std::string& dir, const parallel::Communicator& comm) {
  install_stop_handlers();
  int dim = 0;
  if (comm.size() > 1) {
    parallel::run_collectively(comm, [&] {
      const std::string piece = checkpoint_piece(dir, comm.rank(), comm.size());
      if (!fs::exists(fs::path(piece) / "restart")) {
        std::string found;
        std::error_code ec;
        for (const auto& e : fs::directory_iterator(fs::path(dir) / "restart", ec))
          if (e.path().filename().string().rfind("process-0-of-", 0) == 0)
            found = " (there is " + e.path().filename().string() + ")";
        throw InputError("no checkpoint of a run on " + std::to_string(comm.size()) +
                         " processes in '" + dir + "/restart'" + found +
                         ": restart with as many processes as the run had");
      }
      dim = io::checkpoint_dimension(piece);
    });
  } else {
    // A run on several processes left pieces only: say with how many to restart.
    std::error_code ec;
    const fs::path restart = fs::path(dir) / "restart";
    if (!fs::exists(restart / "checkpoint.h5") && !fs::exists(restart / "checkpoint.prev.h5"))
      for (const auto& e : fs::directory_iterator(restart, ec)) {
        const std::string name = e.path().filename().string();
        if (name.rfind("process-0-of-", 0) == 0)
          throw InputError("the checkpoint in '" + restart.string() + "' was written by " +
                           name.substr(13) + " processes: restart with mpirun -np " +
                           name.substr(13) + " virial restart " + dir);
      }
    dim = io::checkpoint_dimension(dir);
  }
  switch (dim) {
    case 1:
      return run_restart_dim<1>(dir, comm);
    case 2:
      return run_restart_dim<2>(dir, comm);
    case 3:
      return run_restart_dim<3>(dir, comm);
    default:
      throw InputError("checkpoint in '" + dir + "/restart': Dimension must be 1, 2 or 3");
  }
}

}  // namespace virial::driver
