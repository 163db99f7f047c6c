//! Kick-drift-kick leapfrog with a global adaptive step (Springel 2005,
//! MNRAS 364, 1105, sec. 4 and eqs. 16-17; docs/physics.md §8).
#include "integrate/simulation.hpp"

#include <cmath>
#include <limits>
#include <string>

#include "core/dims.hpp"
#include "core/errors.hpp"
#include "gravity/periodic/short_range.hpp"
#include "parallel/let_gravity.hpp"
#include "tree/neighbours.hpp"

namespace virial::integrate {

template <int Dim>
Simulation<Dim>::Simulation(SimulationParams params, ParticleStore<Dim> store, Box<Dim> box,
                            double time)
    : params_(std::move(params)), store_(std::move(store)), box_(box), time_(time) {
  params_.time.validate();
  params_.tree.validate();
  if (params_.gravity.enabled && Dim != 3) {
    throw InputError("[gravity] enabled = true needs a 3D IC file (this one has Dimension = " +
                     std::to_string(Dim) + "); set gravity.enabled = false for 1D/2D runs");
  }
  if (params_.hydro.enabled && store_.count(ParticleType::Gas) > 0 && !store_.has_gas_fields()) {
    throw InputError("the IC file has gas particles but no gas fields were read");
  }
  if (!params_.hydro.enabled && !params_.gravity.enabled) {
    throw InputError("both [hydro] and [gravity] are disabled: nothing would move but drift");
  }
  setup_mhd();
  if (params_.hydro.enabled && store_.has_gas_fields() && store_.count(ParticleType::Gas) > 0) {
    hydro_ = make_hydro();
    params_.hydro = hydro_->params();  // n_ngb resolved for Dim
  }
  if constexpr (Dim == 3) {
    if (params_.gravity.enabled) gravity_ = gravity::make_gravity_solver(params_.gravity, box_);
    pm_split_ = params_.time.block_steps && gravity_ && gravity_->splits_long_range();
  }
  params_.sinks.validate();
  params_.sinks.check_run(params_.gravity.softening, gravity_on(), hydro_on());
  // The integrator's per-particle state (stores made by hand may lack it;
  // a checkpoint brings its own).
  const std::size_t n = store_.size();
  if (store_.vel_half.size() != n) store_.vel_half = store_.vel;
  if (store_.potential_rate.size() != n) store_.potential_rate.assign(n, 0.0);
  if (store_.potential_curvature.size() != n) store_.potential_curvature.assign(n, 0.0);
  if (store_.potential_step.size() != n) store_.potential_step.assign(n, 0.0);
  if (store_.ti_begin.size() != n) store_.ti_begin.assign(n, 0);
  if (store_.ti_end.size() != n) store_.ti_end.assign(n, 0);
  if (store_.force_cost.size() != n) store_.force_cost.assign(n, 0.0);
  if (store_.has_gas_fields() && store_.entropy_half.size() != n)
    store_.entropy_half = store_.entropy;
  const double inf = std::numeric_limits<double>::infinity();
  if (store_.has_gas_fields() && store_.dt_neighbours.size() != n)
    store_.dt_neighbours.assign(n, inf);
  if (store_.has_gas_fields() && store_.dt_wake.size() != n) store_.dt_wake.assign(n, inf);
  hold_field_groups();
  // Sink fields: zero for every other particle (a store made by hand may
  // leave them unset).
  if (store_.holds(FieldGroup::Sinks)) {
    for (std::size_t i = 0; i < n; ++i) {
      if (store_.type[i] == ParticleType::Sink) continue;
      store_.accretion_radius[i] = 0;
      store_.spin[i].setZero();
    }
  }
  if (params_.cosmology.enabled) setup_comoving();
  setup_cooling();
  // Star fields: zero for every particle that is not a star (gas keeps its
  // initial mass, which sets the mass of its stars and, read back from a
  // snapshot, the generation of its next one).
  if (store_.has_gas_fields() && store_.sfr.size() != n) store_.sfr.assign(n, 0.0);
  if (store_.holds(FieldGroup::Stars)) {
    for (std::size_t i = 0; i < n; ++i) {
      if (store_.type[i] == ParticleType::Star) continue;
      store_.formation_time[i] = 0;
      if (store_.type[i] != ParticleType::Gas) store_.initial_mass[i] = 0;
    }
  }
  setup_star_formation();
  setup_feedback();
}

template <int Dim>
void Simulation<Dim>::hold_field_groups() {
  // What the run's physics reads and writes; what the store brought and the
  // run does not use is released (a snapshot's InitialMasses in a run
  // without star formation, say).
  const bool long_range = gravity_ && gravity_->splits_long_range();
  const bool sinks = params_.sinks.enabled || store_.count(ParticleType::Sink) > 0;
  const bool stars = params_.star_formation.enabled || params_.feedback.enabled ||
                     store_.count(ParticleType::Star) > 0;
  // The field's half-step values need no start: every step's opening kick
  // (or the global step's prediction) sets them before they are read, and a
  // checkpoint's are kept.
  const bool magnetic = params_.mhd.enabled && store_.has_gas_fields();
  store_.set_groups(store_.groups()
                        .with(FieldGroup::LongRange, long_range)
                        .with(FieldGroup::Sinks, sinks)
                        .with(FieldGroup::Stars, stars)
                        .with(FieldGroup::Magnetic, magnetic)
                        .with(FieldGroup::OutOfPlane, magnetic && Dim < 3));
}

template <int Dim>
void Simulation<Dim>::start() {
  // No force pass has gathered the limiter's longest neighbour steps yet:
  // every gas particle may wake its neighbours at the first steps.
  std::fill(store_.dt_wake.begin(), store_.dt_wake.end(), std::numeric_limits<double>::infinity());
  if (distributed())
    decompose_and_build();
  else
    rebuild_tree();
  // The ICs' u is what the user gave: A is derived from it, and u is kept as
  // read (recomputing it from A would change it by round-off).
  const std::vector<double> u_ic = store_.u;
  if (coord_.comoving()) {  // the ICs' u is physical; A from the comoving density needs a^(3 (gamma
                            // - 1)) u
    const double s = std::pow(coord_.scale_factor(time_), 3 * (coord_.gamma() - 1));
    for (double& u : store_.u) u *= s;
  }
  compute_forces(/*first=*/true);
  store_.u = u_ic;
  if (params_.sinks.enabled) {
    double rho_max = 0;
    for (std::size_t i = 0; i < store_.size(); ++i)
      if (store_.type[i] == ParticleType::Gas) rho_max = std::max(rho_max, store_.rho[i]);
    if (distributed()) rho_max = comm_->allreduce(rho_max, parallel::Op::Max);  // alike everywhere
    params_.sinks.check_initial_density(rho_max);
  }
  feedback_until_ = coord_.time(time_);
  started_ = true;
}

template <int Dim>
void Simulation<Dim>::resume() {
  // Rebuild the tree from the positions of its last build: the store is in
  // that build's curve order, so the permutation is the identity and the
  // topology is the one the interrupted run had; then refit to the current
  // positions, as that run had done.
  std::swap(store_.pos, store_.pos_at_build);
  if (distributed()) {
    // Several processes: each has its own piece back, the particles of its
    // key range at the build positions, which give the interrupted run's
    // splitters (whatever weights cut them).
    domain_ = parallel::domain_of_pieces(*comm_, store_, box_);
    tree_ = tree::build_in_cell(store_, tree::TreeParams{params_.tree.leaf_size, 0},
                                domain_.root.lo, domain_.root.size);
  } else {
    tree_ = tree::build(store_, box_, tree::TreeParams{params_.tree.leaf_size, 0});
  }
  std::swap(store_.pos, store_.pos_at_build);
  tree::refit(tree_, store_);
  feedback_until_ = coord_.time(time_);
  started_ = true;
}

template <int Dim>
double Simulation<Dim>::timestep() const {
  double dt = std::numeric_limits<double>::infinity();
  if (hydro_on()) dt = std::min(dt, hydro_->timestep(store_));
  if constexpr (Dim == 3) {
    if (gravity_on()) dt = std::min(dt, gravity_->timestep(store_));
  }
  if (params_.time.dt_max > 0) dt = std::min(dt, params_.time.dt_max);
  if (params_.sinks.enabled) {
    std::vector<double> dts(store_.size(), dt);
    sink_timesteps(dts);
    for (const double d : dts) dt = std::min(dt, d);
  }
  if (cooling_) {
    std::vector<double> dts(store_.size(), dt);
    cooling_timesteps(dts, /*starting_only=*/false);
    for (const double d : dts) dt = std::min(dt, d);
  }
  if (distributed()) dt = comm_->allreduce(dt, parallel::Op::Min);
  return dt;
}

template <int Dim>
void Simulation<Dim>::step(double dt) {
  if (!started_) throw RuntimeFailure("Simulation::step called before start() or resume()");
  if (pm_split_) {
    // Global steps solve the mesh at every step: the long-range field joins
    // the rest (a run that started for the time bins, as tests do).
    for (std::size_t i = 0; i < store_.size(); ++i) store_.acc[i] += store_.acc_long[i];
    pm_split_ = false;
  }
  if (hydro_on() && hydro_->has_switches()) {  // every particle starts a step of dt
    const std::vector<double> steps(store_.size(), dt);
    hydro_->advance_switches(store_, steps);
  }
  kick(0.5 * dt);
  drift(dt);
  time_ += dt;
  update_tree();
  predict(0.5 * dt);
  compute_forces(/*first=*/false);
  correct(0.5 * dt);
  const std::vector<std::uint8_t> multiphase = star_forming_gas({}, dt);
  cool({}, dt, multiphase);
  form_stars({}, dt);
  stellar_feedback();
  sink_pass({});
  update_internal_energy();
}

template <int Dim>
void Simulation<Dim>::kick(double dt_half) {
  ScopedTimer t(times_.integrate);
  const auto n = static_cast<std::int64_t>(store_.size());
#pragma omp parallel for schedule(static)
  for (std::int64_t i = 0; i < n; ++i) store_.vel[i] += store_.acc[i] * dt_half;
  if (hydro_on()) {
#pragma omp parallel for schedule(static)
    for (std::int64_t i = 0; i < n; ++i) {
      if (store_.type[i] != ParticleType::Gas) continue;
      store_.entropy[i] += store_.dentropy_dt[i] * dt_half;
      if (magnetic()) kick_field(i, dt_half);
    }
  }
}

template <int Dim>
void Simulation<Dim>::drift(double dt) {
  ScopedTimer t(times_.integrate);
  const auto n = static_cast<std::int64_t>(store_.size());
  bool wrapped = false;
#pragma omp parallel for schedule(static) reduction(|| : wrapped)
  for (std::int64_t i = 0; i < n; ++i) {
    const Vec<Dim> x = store_.pos[i] + store_.vel[i] * dt;
    store_.pos[i] = box_.wrap(x);
    wrapped = wrapped || (store_.pos[i] != x);
  }
  wrapped_since_build_ = wrapped_since_build_ || wrapped;
}

template <int Dim>
void Simulation<Dim>::predict(double dt_half) {
  if (!hydro_on()) return;
  // Hydro forces at the end of the drift use v and A predicted with the old
  // accelerations (GADGET-2's "predicted velocities"); keep the half-step
  // values for the closing kick.
  ScopedTimer t(times_.integrate);
  store_.vel_half = store_.vel;
  store_.entropy_half = store_.entropy;
  if (magnetic()) keep_field_half_step();
  const auto n = static_cast<std::int64_t>(store_.size());
#pragma omp parallel for schedule(static)
  for (std::int64_t i = 0; i < n; ++i) {
    store_.vel[i] += store_.acc[i] * dt_half;
    if (store_.type[i] != ParticleType::Gas) continue;
    store_.entropy[i] += store_.dentropy_dt[i] * dt_half;
    if (magnetic()) kick_field(i, dt_half);
  }
}

template <int Dim>
void Simulation<Dim>::correct(double dt_half) {
  if (!hydro_on()) {
    kick(dt_half);
    return;
  }
  ScopedTimer t(times_.integrate);
  const auto n = static_cast<std::int64_t>(store_.size());
#pragma omp parallel for schedule(static)
  for (std::int64_t i = 0; i < n; ++i) {
    store_.vel[i] = store_.vel_half[i] + store_.acc[i] * dt_half;
    if (store_.type[i] == ParticleType::Gas) {
      store_.entropy[i] = store_.entropy_half[i] + store_.dentropy_dt[i] * dt_half;
      if (magnetic()) close_field_kick(i, dt_half);
    }
  }
}

template <int Dim>
void Simulation<Dim>::rebuild_tree() {
  ScopedTimer t(times_.tree);
  tree_ = tree::build(store_, box_, tree::TreeParams{params_.tree.leaf_size, 0});
  store_.pos_at_build = store_.pos;
  wrapped_since_build_ = false;
  ++rebuilds_;
}

template <int Dim>
void Simulation<Dim>::update_tree() {
  // Rebuild once any particle has drifted more than a fraction of its leaf
  // cell since the last build (SWIFT's space_maxreldx), or wrapped around a
  // periodic boundary; otherwise refit moments and bounding boxes.
  bool rebuild = wrapped_since_build_ || tree_.size() == 0;
  if (!rebuild) {
    ScopedTimer t(times_.tree);
    const double f = params_.tree.rebuild_fraction;
    const auto nleaves = static_cast<std::int64_t>(tree_.leaves.size());
#pragma omp parallel for schedule(static) reduction(|| : rebuild)
    for (std::int64_t l = 0; l < nleaves; ++l) {
      const auto node = tree_.leaves[l];
      const double limit = f * 2 * tree_.half_size[node];
      const double limit2 = limit * limit;
      for (auto i = tree_.begin[node]; i < tree_.end[node]; ++i) {
        if ((store_.pos[i] - store_.pos_at_build[i]).squaredNorm() > limit2) {
          rebuild = true;
          break;
        }
      }
    }
  }
  // Several processes rebuild together, when one process alone would: a new
  // decomposition and local trees (particles stay with their process between
  // rebuilds, as they stay in their leaf).
  if (distributed()) rebuild = !parallel::all_true(*comm_, !rebuild);
  if (rebuild && distributed()) {
    decompose_and_build();
  } else if (rebuild) {
    rebuild_tree();
  } else if (distributed() && imbalanced()) {
    rebalance();  // integrate/distributed.cpp
  } else {
    ScopedTimer t(times_.tree);
    tree::refit(tree_, store_);
  }
}

template <int Dim>
void Simulation<Dim>::compute_forces(bool first, std::span<const std::uint8_t> active,
                                     bool refresh_neighbours) {
  const auto n = static_cast<std::int64_t>(store_.size());
  auto is_active = [&](std::int64_t i) { return active.empty() || active[i] != 0; };
  if (coord_.comoving()) prepare_comoving_forces();
  std::uint64_t n_active = 0;
  for (std::int64_t i = 0; i < n; ++i) {
    if (!is_active(i)) continue;
    store_.acc[i].setZero();
    store_.force_cost[i] = 0;  // the passes and the walk add this evaluation's cost
    ++n_active;
  }
  force_evaluations_ += n_active;
  if (hydro_on() && distributed()) {
    distributed_hydro(first, active, refresh_neighbours);
  } else if (hydro_on()) {
    {
      ScopedTimer t(times_.density);
      // Time bins: the active particles, then the inactive gas particles
      // within their h, whose density their force pass reads: recomputed, not
      // predicted from div v over up to their whole step (docs/physics.md §18).
      std::vector<std::uint8_t> near(refresh_neighbours ? store_.size() : 0, 0);
      density_stats_ = hydro_->density(store_, tree_, box_, active, near);
      for (std::size_t i = 0; i < near.size(); ++i) near[i] = near[i] && !active[i];
      if (!near.empty()) neighbour_refreshes_ += refresh_neighbour_density(store_, tree_, near);
    }
    {
      ScopedTimer t(times_.tree);
      // h changed: the symmetric neighbour search needs the new node h_max (the
      // moments are still those of update_tree, positions have not moved).
      tree::update_h_max(tree_, store_);
    }
    if (first) hydro_->entropy_from_internal_energy(store_);
    {
      ScopedTimer t(times_.hydro);
      hydro_->update_eos(store_);
      // The switch runs on physical time (cosmic time in comoving runs).
      hydro_->update_viscosity(store_, active, coord_.time(time_), first);
      if (active.empty() || !params_.time.limiter) {
        hydro_->forces(store_, tree_, box_, active, nullptr);
      } else {
        // The limiter's data for the next assignment of steps (block_step.cpp):
        // the targets' shortest and longest neighbour steps (the latter in
        // dt_wake until the wake-up pass).
        std::vector<double> len(store_.size());
        for (std::size_t i = 0; i < len.size(); ++i)
          len[i] = line_.span(store_.ti_end[i] - store_.ti_begin[i]);
        const sph::StepLimiterData lim{len, params_.time.limiter_factor, store_.dt_neighbours,
                                       store_.dt_wake};
        hydro_->forces(store_, tree_, box_, active, &lim);
      }
    }
  }
  if constexpr (Dim == 3) {
    if (gravity_on()) {
      ScopedTimer t(times_.gravity);
      // The potential's history over the last two steps predicts E_pot of
      // particles in mid-step (conserved()).
      const std::vector<double> phi_old = active.empty() ? std::vector<double>{} : store_.potential;
      if (distributed()) {
        // The solver's own walk (its pair law) over the locally essential tree.
        // TreePM: the short range over that tree, then the mesh from this
        // process's particles (on all processes' slabs:
        // GravitySolver::share_mesh).
        const bool mesh = gravity_->splits_long_range();
        // TreePM's PM step (pm_step.cpp): the mesh at its ends, for all.
        if (pm_split_ && (active.empty() || ti_now_ == pm_end_)) long_range_forces();
        const double open_above =
            mesh ? gravity::kMaxNodeOverSplit * gravity_->split_scale(store_.size())
                 : std::numeric_limits<double>::infinity();
        parallel::LetStats let;
        ScopedSent sent(comm_->traffic(), dist_times_.let_sent);
        parallel::let_gravity(
            *comm_, domain_, store_, tree_, params_.tree.leaf_size, params_.gravity, first, active,
            ti_now_, box_.periodic ? box_.size[0] : 0.0,
            [&](ParticleStore<3>& s, const tree::Octree<3>& t, std::span<const std::uint8_t> a) {
              return gravity_->short_range(s, t, first, a);
            },
            open_above, &let);
        dist_times_.let += let.seconds - let.walk_seconds;
        dist_times_.imported_nodes += let.imported_nodes;
        dist_times_.imported_particles += let.imported_particles;
        if (mesh && !pm_split_) {
          gravity_->long_range(store_);
          for (std::int64_t i = 0; i < n; ++i) {
            if (!is_active(i)) continue;
            store_.acc_grav[i] += store_.acc_long[i];
            store_.potential[i] += store_.potential_long[i];
          }
        }
      } else if (pm_split_) {
        // TreePM on its own PM step (integrate/pm_step.cpp): the mesh at its
        // ends, where every particle is active; the tree's short range at every step.
        if (active.empty() || ti_now_ == pm_end_) long_range_forces();
        gravity_->short_range(store_, tree_, first, active);
      } else {
        gravity_->accelerations(store_, tree_, first, active);
      }
#pragma omp parallel for schedule(static)
      for (std::int64_t i = 0; i < n; ++i) {
        if (!is_active(i)) continue;
        store_.acc[i] += store_.acc_grav[i];
        // The mesh potential of the last PM step, carried to here along the
        // constant long-range field.
        if (pm_split_)
          store_.potential[i] +=
              store_.potential_long[i] - store_.acc_long[i].dot(store_.drift_since_pm[i]);
        if (active.empty()) continue;
        const double len = line_.span(store_.ti_end[i] - store_.ti_begin[i]);
        if (!(len > 0)) continue;
        const double rate = (store_.potential[i] - phi_old[i]) / len;
        // The previous rate is the mean over the step before, centred half of
        // `before` back; after the first step (before = 0) only the own-motion
        // estimate of the start is there, which holds for the sum over
        // particles but not for each: the curvature stays that estimate.
        const double before = store_.potential_step[i];
        if (before > 0)
          store_.potential_curvature[i] = 2 * (rate - store_.potential_rate[i]) / (len + before);
        store_.potential_rate[i] = rate;
        store_.potential_step[i] = len;
      }
    }
  }
  if (!gravity_on()) {
    for (std::int64_t i = 0; i < n; ++i) store_.potential[i] = 0;
  } else if (first) {
    // No history yet: the potential's rates from the particle's own motion,
    // doubled, which is exact for the sum E_pot = 1/2 sum m Phi
    // (dE_pot/dt = -sum m g.v; the second derivative without the dg/dt
    // term).
    for (std::int64_t i = 0; i < n; ++i) {
      const Vec<Dim> g = pm_split_ ? Vec<Dim>(store_.acc_grav[i] + store_.acc_long[i])
                                   : Vec<Dim>(store_.acc_grav[i]);
      const Vec<Dim> a =
          pm_split_ ? Vec<Dim>(store_.acc[i] + store_.acc_long[i]) : Vec<Dim>(store_.acc[i]);
      store_.potential_rate[i] = -2 * g.dot(store_.vel[i]);
      store_.potential_curvature[i] = -2 * g.dot(a);
      store_.potential_step[i] = 0;
    }
  }
}

template <int Dim>
Conserved Simulation<Dim>::conserved() const {
  if (distributed()) {
    Conserved c = block_steps() ? measure(store_, std::span<const double>(predicted_potentials()))
                                : measure(store_);
    double v[13] = {c.E_kin,
                    c.E_int,
                    c.E_pot,
                    c.p[0],
                    c.p[1],
                    c.p[2],
                    c.L[0],
                    c.L[1],
                    c.L[2],
                    c.mass,
                    static_cast<double>(c.n_sinks),
                    c.M_stars,
                    magnetic_energy()};
    comm_->allreduce(std::span<double>(v, 13), parallel::Op::Sum);
    c = Conserved{v[0],
                  v[1],
                  v[2],
                  {v[3], v[4], v[5]},
                  {v[6], v[7], v[8]},
                  v[9],
                  static_cast<std::size_t>(v[10])};
    c.M_stars = v[11];
    c.E_mag = v[12];
    if (coord_.comoving()) comoving_scale(c);
    c.E_radiated = radiated_;
    c.E_feedback = feedback_energy_;
    return c;
  }
  Conserved c = block_steps() ? measure(store_, std::span<const double>(predicted_potentials()))
                              : measure(store_);
  if (block_steps() && coord_.comoving()) comoving_scale(c);
  c.E_mag = magnetic_energy();
  c.E_radiated = radiated_;
  c.E_feedback = feedback_energy_;
  return c;
}

template <int Dim>
std::vector<double> Simulation<Dim>::predicted_potentials() const {
  // Mid-step potentials are extrapolated from the last force computation, at
  // the start of the current step (or now, for particles just kicked), by the
  // parabola through the last three values: the mean rate over the last step
  // is the slope half that step back.
  const std::size_t n = store_.size();
  std::vector<double> phi(n);
  for (std::size_t i = 0; i < n; ++i) {
    const Tick since = store_.ti_end[i] == ti_now_ ? 0 : ti_now_ - store_.ti_begin[i];
    const double tau = line_.span(since);
    const double c = store_.potential_curvature[i];
    const double slope = store_.potential_rate[i] + 0.5 * c * store_.potential_step[i];
    phi[i] = store_.potential[i] + (slope + 0.5 * c * tau) * tau;
  }
  return phi;
}

template <int Dim>
void Simulation<Dim>::update_internal_energy() {
  if (!hydro_on()) return;
  ScopedTimer t(times_.integrate);
  hydro_->update_eos(store_);
  if (coord_.comoving()) {  // the EOS gives a^(3 (gamma - 1)) u from the comoving density
    const double s = std::pow(coord_.scale_factor(time_), -3 * (coord_.gamma() - 1));
    const auto n = static_cast<std::int64_t>(store_.size());
#pragma omp parallel for schedule(static)
    for (std::int64_t i = 0; i < n; ++i)
      if (store_.type[i] == ParticleType::Gas) store_.u[i] *= s;
  }
}

#define VIRIAL_INSTANTIATE(Dim) template class Simulation<Dim>;
VIRIAL_FOR_EACH_DIM(VIRIAL_INSTANTIATE)
#undef VIRIAL_INSTANTIATE

}  // namespace virial::integrate
