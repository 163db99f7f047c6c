#pragma once
//! A run's state and its kick-drift-kick step (Springel 2005, sec. 4;
//! docs/physics.md §8), with one global step (step()) or individual
//! power-of-two time bins (step_bins(); docs/physics.md §18). One Simulation
//! owns the particle store, the octree, the parameters and the physics (hydro
//! and gravity solvers, their variants resolved once at construction); the
//! steps read like the algorithm. It knows nothing of files: the run loop
//! around it is driver/.
#include <array>
#include <cstdint>
#include <memory>
#include <optional>
#include <span>
#include <vector>

#include "cooling/cooling_solver.hpp"
#include "core/box.hpp"
#include "core/particle_store.hpp"
#include "feedback/feedback_solver.hpp"
#include "gravity/gravity_solver.hpp"
#include "integrate/diagnostics.hpp"
#include "integrate/simulation_params.hpp"
#include "integrate/time_bins.hpp"
#include "integrate/time_coordinate.hpp"
#include "integrate/timers.hpp"
#include "parallel/communicator.hpp"
#include "parallel/domain.hpp"
#include "parallel/halo.hpp"
#include "sph/hydro_solver.hpp"
#include "star_formation/star_formation_solver.hpp"
#include "tree/octree.hpp"

namespace virial::integrate {

//! What one step of the time bins did.
struct BinStep {
  double dt = 0;              //!< simulated time advanced [T]
  std::size_t n_active = 0;   //!< particles whose forces were computed
  bool synchronised = false;  //!< every particle ended its step: the target time is reached
  //! > 0: nothing was done, because some particle's step would be this short
  //! (below time.dt_min, or below one tick of the timeline) [T].
  double too_short = 0;
};

//! Where the integer timeline of the time bins stands (checkpoints).
struct TimeLineState {
  bool open = false;  //!< a segment is in progress (not every particle synchronised)
  TimeLine line;      //!< the segment
  Tick ti_now = 0;    //!< the current tick
  //! TreePM's PM step [pm_begin, pm_end] (ticks; equal before the first one).
  Tick pm_begin = 0, pm_end = 0;
};

template <int Dim>
class Simulation {
 public:
  //! Takes ownership of the particles and makes the solvers; validates that
  //! the physics fits them (gravity needs Dim = 3 and a softening; hydro
  //! needs gas fields). Throws InputError naming the key otherwise.
  Simulation(SimulationParams params, ParticleStore<Dim> store, Box<Dim> box, double time);

  //! Makes this one of comm.size() processes that run the simulation
  //! together (docs/notes/parallel.md); call before start(), on every
  //! process, each holding any share of the particles. With one process
  //! nothing changes. Throws InputError (on every process) for what is not
  //! distributed: tree.leaf_size = 1.
  void distribute(const parallel::Communicator& comm);
  //! True when several processes share the particles.
  bool distributed() const { return comm_.has_value() && comm_->size() > 1; }
  //! Particles over all processes.
  std::uint64_t global_count() const;
  //! Several processes: the density pass's tries with a wider halo margin
  //! when some h grew beyond it (8) before every process throws; a test
  //! lowers it to reach that failure.
  void set_halo_attempts(int n) { halo_attempts_ = n; }

  //! New run: builds the tree, solves for h and rho, converts the ICs'
  //! internal energy u to entropy A, and computes the first forces.
  void start();
  //! Continues from a checkpoint: rebuilds the tree exactly as it was (from
  //! the stored build positions) and keeps the stored forces. Several
  //! processes: each with its own piece, the decomposition and local trees
  //! of those positions.
  void resume();

  //! The global time step from the Courant and gravity criteria (no output cap).
  double timestep() const;
  //! One kick-drift-kick step of length dt for every particle (time.block_steps = false).
  void step(double dt);

  //! Individual time steps (time.block_steps = true): the particles whose
  //! step has ended get new steps (power-of-two fractions of the segment from
  //! the current time to `target`, which starts when every particle is
  //! synchronised; limiter and wake-up per time.limiter) and their opening
  //! kick; then every particle is drifted to the next time at which some end
  //! their step, those get forces and their closing kick, and the others'
  //! velocities, entropies, densities and h are predicted. Returns at that
  //! time; `synchronised` once it is `target`.
  BinStep step_bins(double target);
  //! True when the run uses individual time steps.
  bool block_steps() const { return params_.time.block_steps; }
  //! The timeline (checkpoints) and its restoration on resume.
  TimeLineState timeline() const { return {segment_open_, line_, ti_now_, pm_begin_, pm_end_}; }
  void set_timeline(const TimeLineState& s);
  //! Energies and momenta of the whole system now: particles in mid-step with
  //! their predicted velocities, entropies and potentials.
  Conserved conserved() const;
  //! Particles whose forces were computed, summed over all force computations.
  std::uint64_t force_evaluations() const { return force_evaluations_; }
  //! Densities of inactive gas neighbours recomputed for their active
  //! neighbours' forces (time.refresh_neighbours), summed over all steps;
  //! this process's particles only.
  std::uint64_t neighbour_refreshes() const { return neighbour_refreshes_; }
  //! Long-range (mesh) solves of TreePM on its own PM step (0 otherwise).
  std::uint64_t pm_steps() const { return pm_steps_; }

  //! The integration variable: simulated time, or ln a in comoving runs.
  double time() const { return time_; }
  //! The integration variable's drift/kick factors (identity for Newtonian runs).
  const TimeCoordinate& coordinate() const { return coord_; }
  //! Overrides the simulated time (to land exactly on an output time).
  void set_time(double t) { time_ = t; }
  const ParticleStore<Dim>& store() const { return store_; }
  ParticleStore<Dim>& store() { return store_; }
  const Box<Dim>& box() const { return box_; }
  //! The parameters (hydro.n_ngb resolved for Dim).
  const SimulationParams& params() const { return params_; }
  //! The gravity solver (null without gravity): one for the whole run.
  const gravity::GravitySolver* gravity() const { return gravity_.get(); }
  //! The last density pass's summary (grad-h clamps, neighbour counts).
  const sph::DensityStats& density_stats() const { return density_stats_; }
  const tree::Octree<Dim>& tree() const { return tree_; }
  const PhaseTimes& times() const { return times_; }
  //! Phase timers, also charged by the run loop (I/O).
  PhaseTimes& times() { return times_; }
  //! Several processes: the distributed-only parts of the phases.
  const DistributedTimes& distributed_times() const { return dist_times_; }
  //! Number of tree rebuilds (the rest of the steps refit).
  std::uint64_t rebuilds() const { return rebuilds_; }
  //! Sinks formed and gas particles accreted by sinks since the start (src/sinks).
  std::uint64_t sinks_formed() const { return sinks_formed_; }
  std::uint64_t sink_accretions() const { return sink_accretions_; }
  //! The hydro solver, its variants resolved (null without hydro or gas).
  const sph::HydroSolver<Dim>* hydro() const { return hydro_.get(); }
  //! The cooling solver (null without cooling: cooling.enabled = false).
  const cooling::CoolingSolver* cooling() const { return cooling_.get(); }
  //! The star-formation law (null without star formation).
  const star_formation::StarFormationSolver* star_formation() const {
    return star_formation_.get();
  }
  //! Stellar feedback (null without it).
  const feedback::FeedbackSolver* feedback() const { return feedback_.get(); }
  //! Energy that feedback gave the gas since the start (over all processes,
  //! alike on each) [code units]: E_tot + E_radiated - E_feedback is conserved.
  double feedback_energy() const { return feedback_energy_; }
  //! Restores it (a restart from a checkpoint).
  void set_feedback_energy(double e) { feedback_energy_ = e; }
  //! Net energy radiated by cooling since the start (radiated minus heating
  //! gained), and the thermal energy of the gas turned into stars (over all
  //! processes, alike on each) [code units].
  double radiated() const { return radiated_; }
  //! Restores it (a restart from a checkpoint).
  void set_radiated(double e) { radiated_ = e; }
  //! The run evolves a magnetic field ([mhd] enabled).
  bool magnetic() const { return params_.mhd.enabled; }
  //! E_mag = sum m |B|^2 / (2 mu_0 rho) over the gas of this process [code units].
  double magnetic_energy() const;
  //! Restores both counts (a restart from a checkpoint).
  void set_sink_counts(std::uint64_t formed, std::uint64_t accreted) {
    sinks_formed_ = formed;
    sink_accretions_ = accreted;
  }

 private:
  bool hydro_on() const { return hydro_ != nullptr; }
  bool gravity_on() const { return gravity_ != nullptr; }
  void kick(double dt_half);
  void drift(double dt);
  void predict(double dt_half);
  void correct(double dt_half);
  void update_tree();
  void rebuild_tree();
  //! Forces of the particles with active[i] != 0 (all when empty); with
  //! `refresh_neighbours` (step_bins, alike on every process) also the density
  //! of the active particles' inactive gas neighbours (docs/physics.md §18).
  void compute_forces(bool first, std::span<const std::uint8_t> active = {},
                      bool refresh_neighbours = false);
  void update_internal_energy();
  //! Time bins with time.refresh_neighbours: the density of the gas
  //! particles with targets[i] != 0 (the inactive neighbours of active ones);
  //! their number (block_step.cpp).
  std::uint64_t refresh_neighbour_density(ParticleStore<Dim>& store, const tree::Octree<Dim>& tree,
                                          std::span<const std::uint8_t> targets);
  // Several processes (integrate/distributed.cpp).
  void decompose_and_build();
  //! Work weights of the decomposition: each particle's force evaluations
  //! per unit time relative to the longest step's (time bins; empty, i.e.
  //! unit weights, for global steps).
  std::vector<double> work_weights() const;
  //! Time bins: the work weights' largest process sum exceeds the mean by
  //! kImbalance. Collective.
  bool imbalanced() const;
  //! A new decomposition by the work weights between tree rebuilds: cut,
  //! redistributed and built at the build positions, then refitted, so that
  //! the trees stay the one-process tree's.
  void rebalance();
  void distributed_hydro(bool first, std::span<const std::uint8_t> active, bool refresh_neighbours);
  //! Gas without h (h <= 0): the density pass's starting guess, made before
  //! the first halo is sized by h. Collective.
  void guess_missing_h();
  //! The work store of the SPH passes on several processes: the gas
  //! particles that this process's targets can reach, its own and the other
  //! processes' (ghosts), with only the fields the passes read and write
  //! (parallel::GhostRecord), in curve order, and its tree.
  struct Halo {
    ParticleStore<Dim> store;  //!< trimmed: the passes' fields only
    tree::Octree<Dim> tree;
    std::vector<std::uint8_t> local;         //!< per row: a particle of this process
    std::vector<std::uint32_t> at;           //!< per row: its index in store_, or its arrival index
    std::vector<std::uint8_t> target;        //!< per row: a target of this process's passes
    std::vector<double> step;                //!< per row: the step length (the limiter's)
    std::vector<std::uint32_t> ghost_row;    //!< per arrival: its row
    std::vector<std::uint8_t> ghost_target;  //!< per arrival: a target of its owner
    std::vector<std::size_t> from;           //!< arrivals per source process
    parallel::HaloRoutes routes;             //!< where this process's ghosts went
    std::vector<std::uint8_t> route_target;  //!< per route entry: a target here
  };
  //! The work store for the targets `active` (all gas when empty), ghosts
  //! for h up to (1 + margin) times the current.
  Halo with_ghosts(double margin, std::span<const std::uint8_t> active);
  //! What a ghost carries of the field ([mhd]): B, psi / c_h and, in 1D and
  //! 2D, the velocity out of the plane.
  struct MagneticGhost {
    double b[3];
    double psi;
    std::array < double, Dim<3 ? 3 : 0> v_out;  //!< the velocity out of a 1D / 2D run's plane
  };
  MagneticGhost magnetic_ghost(std::size_t i) const {
    MagneticGhost m{};
    for (int d = 0; d < 3; ++d) m.b[d] = store_.b_field[i][d];
    if constexpr (Dim < 3)
      for (int d = 0; d < 3; ++d) m.v_out[d] = store_.vel_out[i][d];
    m.psi = store_.psi[i];
    return m;
  }
  //! Between the passes: the owners' new h, rho, f, div v, |curl v| and A of
  //! the target ghosts, then the pressures (EOS) and the tree's h_max.
  void refresh_ghosts(Halo& h);
  //! Per particle of this process: 1 for the gas that the density pass of
  //! the `active` particles can mark (within their h, for h up to (1 +
  //! margin) times the current), here or as ghosts elsewhere; active gas
  //! included. Collective.
  std::vector<std::uint8_t> markable_gas(double margin, std::span<const std::uint8_t> active);
  //! Per particle of this process: 1 where `marks` (per row of h.store)
  //! marks it here or, as a ghost, on another process.
  std::vector<std::uint8_t> owners_marks(const Halo& h, std::span<const std::uint8_t> marks);
  //! The wake-ups that the wake-up pass gave the rows of `h` (w.dt_wake), to
  //! the owners of the particles (each keeps the smallest).
  void return_wake_ups(const Halo& h);
  // Comoving runs (integrate/comoving.cpp).
  void setup_comoving();
  void prepare_comoving_forces();
  void comoving_criteria(std::span<double> crit) const;
  void comoving_scale(Conserved& c) const;
  std::vector<double> predicted_potentials() const;
  //! v0 plus the kick with factors f of particle i's gravity and SPH accelerations.
  Vec<Dim> kicked(std::size_t i, const Vec<Dim>& v0, const StepFactors& f) const {
    return v0 + store_.acc_grav[i] * f.kick_grav +
           (store_.acc[i] - store_.acc_grav[i]) * f.kick_hydro;
  }
  //! Sink creation and accretion for the active particles (all when empty),
  //! after the closing kicks (integrate/sink_hooks.cpp).
  void sink_pass(std::span<const std::uint8_t> active);
  // Cooling (integrate/cooling_hooks.cpp).
  void setup_cooling();
  //! Gas particle i's physical density and specific energy [code units].
  double physical_density(std::size_t i) const;
  double physical_energy(std::size_t i) const;
  //! Cools the gas particles with active[i] != 0 over their step that ends
  //! now (all gas, over `dt`, when empty), at fixed density: A scales with u;
  //! adds the energy lost to radiated(). Skips the particles with
  //! skip[i] != 0 (the multiphase gas of star formation). Collective.
  void cool(std::span<const std::uint8_t> active, double dt,
            std::span<const std::uint8_t> skip = {});
  //! The physical length of the step that ends now of each particle
  //! todo[k]: `dt` for global steps (active empty), else its step in the
  //! time bins (in comoving runs the cosmic time between its ends).
  std::vector<double> physical_steps(std::span<const std::uint8_t> active, double dt,
                                     std::span<const std::size_t> todo) const;
  // Star formation (integrate/star_formation_hooks.cpp).
  void setup_star_formation();
  //! The law's verdict on the active gas (all gas when empty) at the end of
  //! its step: each one's rate (sfr, and its specific rate for form_stars)
  //! and, for multiphase gas, the relaxation of u to u_eff over the step
  //! (the energy change to radiated()). Returns 1 per multiphase particle
  //! (empty without star formation). Collective.
  std::vector<std::uint8_t> star_forming_gas(std::span<const std::uint8_t> active, double dt);
  //! Turns the active star-forming gas into stars, stochastically
  //! (star_formation/stochastic.hpp); appends the spawned stars to the
  //! store and rebuilds the tree when any formed. Collective.
  void form_stars(std::span<const std::uint8_t> active, double dt);
  // Feedback (integrate/feedback_hooks.cpp).
  void setup_feedback();
  //! The supernovae of the stars whose age reached the delay since the last
  //! call: their energy to their nearest gas (feedback/feedback_solver.hpp),
  //! the heated particles in mid-step woken (shorten_step). Collective.
  void stellar_feedback();
  //! Gives gas particle i the specific energy du at fixed density (A and its
  //! half-step value; P and u follow in update_internal_energy), and in the
  //! time bins ends a step in progress early enough for its new sound speed.
  void heat(std::size_t i, double du);
  //! Ends gas particle i's step in progress (not one ending now) at the
  //! first multiple after now of the longest power-of-two step within
  //! `within` [the integration variable], its opening kick cut to match
  //! (Durier & Dalla Vecchia 2012). No change when its step is that short.
  void shorten_step(std::size_t i, double within);
  //! Lowers `crit` (in the integration variable) to timestep_fraction times
  //! the net cooling time of each gas particle (only those starting a step
  //! now when `starting_only`).
  void cooling_timesteps(std::span<double> crit, bool starting_only) const;
  //! Lowers the sinks' entries of `dt` to their orbital criterion.
  void sink_timesteps(std::span<double> dt) const;
  // Time bins (integrate/block_step.cpp).
  void open_segment(double target);
  double assign_steps();
  //! Throws RuntimeFailure (on every process) naming the particle when some
  //! step is shorter than one tick: dt (+inf: none here) and its ID.
  void refuse_steps_below_tick(double dt, std::uint64_t id) const;
  //! The limiter's wake-up with the new `steps` of the particles starting one
  //! now (Saitoh & Makino 2009): lowers those of their neighbours that start
  //! one too, and leaves in dt_wake the requests for those in mid-step.
  //! Collective.
  void wake_up(std::span<Tick> steps);
  //! The hydro solver's per-particle switches (sph::HydroSolver::advance_switches)
  //! of the particles starting one of the new `steps` now, over that step.
  void advance_switches(std::span<const Tick> steps);
  void drift_bins(Tick ti_next);
  void close_kicks();
  // TreePM's PM step with individual steps (integrate/pm_step.cpp).
  bool splits_long_range() const { return pm_split_; }
  //! The PM step's length from its criteria [T]. Collective.
  double pm_step_limit() const;
  //! The PM step on the timeline: pm_step_limit() in ticks (0: below one tick).
  Tick choose_pm_step() const;
  //! The long-range kick factor from the middle of the PM step to tick ti:
  //! t - t_mid, or in comoving runs the gravity kick factor of that interval
  //! (negative before the middle). acc_long times it is the part of a
  //! particle's velocity that the PM step's kicks owe it at ti.
  double long_range_kick(Tick ti) const;
  void long_range_forces();
  //! Makes the store hold the field groups the run's physics uses (and no others).
  void hold_field_groups();
  //! The hydro solver of [hydro], with the field of [mhd] when enabled.
  std::unique_ptr<sph::HydroSolver<Dim>> make_hydro() const;
  // MHD (integrate/mhd_hooks.cpp): B and psi / c_h advance with the entropy,
  // by the same kicks and predictions.
  //! Checks that the run can evolve a field (InputError naming what can't).
  void setup_mhd();
  // In 1D and 2D the velocity out of the plane (vel_out) rides with B: the
  // field's tension is its only force.
  //! Gas particle i: b_half = b + db_dt dt (the opening kick).
  void open_field_kick(std::size_t i, double dt) {
    store_.b_half[i] = store_.b_field[i] + store_.db_dt[i] * dt;
    store_.psi_half[i] = store_.psi[i] + store_.dpsi_dt[i] * dt;
    if constexpr (Dim < 3) store_.vel_out_half[i] = store_.vel_out[i] + store_.acc_out[i] * dt;
  }
  //! Gas particle i: b = b_half + db_dt dt (the closing kick, or a prediction).
  void close_field_kick(std::size_t i, double dt) {
    store_.b_field[i] = store_.b_half[i] + store_.db_dt[i] * dt;
    store_.psi[i] = store_.psi_half[i] + store_.dpsi_dt[i] * dt;
    if constexpr (Dim < 3) store_.vel_out[i] = store_.vel_out_half[i] + store_.acc_out[i] * dt;
  }
  //! Gas particle i: b += db_dt dt (the global step's opening kick).
  void kick_field(std::size_t i, double dt) {
    store_.b_field[i] += store_.db_dt[i] * dt;
    store_.psi[i] += store_.dpsi_dt[i] * dt;
    if constexpr (Dim < 3) store_.vel_out[i] += store_.acc_out[i] * dt;
  }
  //! The field's half-step values from the current ones (the global step's prediction).
  void keep_field_half_step() {
    store_.b_half = store_.b_field;
    store_.psi_half = store_.psi;
    if constexpr (Dim < 3) store_.vel_out_half = store_.vel_out;
  }
  //! mu_0 of the run's units: 1 in code units, 4 pi with physical units (Gauss).
  double mu0_ = 1;

  SimulationParams params_;
  // The physics bundle: null where that physics is off (or has no gas).
  std::unique_ptr<sph::HydroSolver<Dim>> hydro_;
  std::unique_ptr<gravity::GravitySolver> gravity_;
  std::unique_ptr<cooling::CoolingSolver> cooling_;
  std::unique_ptr<star_formation::StarFormationSolver> star_formation_;
  std::unique_ptr<feedback::FeedbackSolver> feedback_;
  double feedback_energy_ = 0;
  //! The time (cosmic time in comoving runs) up to which every star's
  //! supernovae have been handled.
  double feedback_until_ = 0;
  //! Per particle: rho_dot_* / rho [1 / code time] of the last star_forming_gas pass.
  std::vector<double> sf_rate_;
  double radiated_ = 0;
  sph::DensityStats density_stats_;
  ParticleStore<Dim> store_;
  Box<Dim> box_;
  tree::Octree<Dim> tree_;
  double time_ = 0;
  bool started_ = false;
  bool wrapped_since_build_ = false;
  std::uint64_t rebuilds_ = 0;
  PhaseTimes times_;
  DistributedTimes dist_times_;
  std::uint64_t force_evaluations_ = 0;
  std::uint64_t neighbour_refreshes_ = 0;
  std::uint64_t sinks_formed_ = 0, sink_accretions_ = 0;
  // Time bins: the segment, the current tick and who is active at it.
  bool segment_open_ = false;
  TimeLine line_;
  Tick ti_now_ = 0;
  std::vector<std::uint8_t> active_;
  TimeCoordinate coord_;
  // TreePM with individual steps: the long-range force on its own step.
  bool pm_split_ = false;
  Tick pm_begin_ = 0, pm_end_ = 0;
  std::uint64_t pm_steps_ = 0;
  // Several processes: the group and the current decomposition.
  std::optional<parallel::Communicator> comm_;
  int halo_attempts_ = 8;
  parallel::Domain<Dim> domain_;
};

extern template class Simulation<1>;
extern template class Simulation<2>;
extern template class Simulation<3>;

}  // namespace virial::integrate
