//! Individual time steps in power-of-two bins (docs/physics.md §18):
//! kick-drift-kick per particle on an integer timeline (Springel 2005, MNRAS
//! 364, 1105, sec. 4), forces for the active particles only with their
//! neighbours' predicted state, and the Saitoh & Makino (2009) limiter with
//! the Durier & Dalla Vecchia (2012) wake-up.
//!
//! A particle's step [ti_begin, ti_end] opens with a half-kick to vel_half
//! (and entropy_half); every particle drifts with its vel_half; at ti_end its
//! forces are computed and the closing half-kick completes the step. In
//! between, its velocity and entropy are predicted from the half-step values
//! and the last rates, its h and rho from div v (GADGET-2).
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <string>
#include <utility>
#include <vector>

#include "core/dims.hpp"
#include "core/errors.hpp"
#include "gravity/timestep.hpp"
#include "integrate/mid_step_factors.hpp"
#include "integrate/simulation.hpp"
#include "sph/wake_up.hpp"

namespace virial::integrate {
template <int Dim>
void Simulation<Dim>::set_timeline(const TimeLineState& s) {
  segment_open_ = s.open;
  line_ = s.line;
  ti_now_ = s.ti_now;
  pm_begin_ = s.pm_begin;
  pm_end_ = s.pm_end;
}

template <int Dim>
void Simulation<Dim>::open_segment(double target) {
  // Every particle is synchronised here (start, or the end of the previous
  // segment): the new timeline starts at tick 0 for all of them.
  line_ = TimeLine{time_, target};
  ti_now_ = 0;
  std::fill(store_.ti_begin.begin(), store_.ti_begin.end(), Tick{0});
  std::fill(store_.ti_end.begin(), store_.ti_end.end(), Tick{0});
  pm_begin_ = pm_end_ = 0;
  segment_open_ = true;
}

template <int Dim>
BinStep Simulation<Dim>::step_bins(double target) {
  if (!started_) throw RuntimeFailure("Simulation::step_bins called before start() or resume()");
  if (!segment_open_) {
    if (!(target > time_))
      throw RuntimeFailure("Simulation::step_bins: the target time is not after the current time");
    open_segment(target);
  }
  BinStep r;
  r.too_short = assign_steps();
  if (r.too_short > 0) return r;
  Tick ti_next = kSegmentTicks;
  for (const Tick te : store_.ti_end) ti_next = std::min(ti_next, te);
  if (distributed())
    ti_next = comm_->allreduce(static_cast<std::uint64_t>(ti_next), parallel::Op::Min);
  const double t_before = time_;
  drift_bins(ti_next);
  update_tree();
  const auto n = store_.size();
  active_.assign(n, 0);
  for (std::size_t i = 0; i < n; ++i) {
    active_[i] = store_.ti_end[i] == ti_now_;
    r.n_active += active_[i];
  }
  compute_forces(/*first=*/false, active_, params_.time.refresh_neighbours);
  if (distributed()) r.n_active = comm_->allreduce(std::uint64_t{r.n_active}, parallel::Op::Sum);
  close_kicks();
  const std::vector<std::uint8_t> multiphase = star_forming_gas(active_, 0.0);
  cool(active_, 0.0, multiphase);
  form_stars(active_, 0.0);
  active_.resize(store_.size(), 0);  // stars spawned now end no step
  stellar_feedback();
  sink_pass(active_);
  update_internal_energy();
  r.dt = time_ - t_before;
  if (ti_now_ == kSegmentTicks) {
    segment_open_ = false;
    r.synchronised = true;
  }
  return r;
}

template <int Dim>
double Simulation<Dim>::assign_steps() {
  const std::size_t n = store_.size();
  const double tick = line_.tick();
  const bool gas = hydro_on();
  const bool limiter = params_.time.limiter && gas;
  // Each criterion per particle (docs/physics.md §7): Courant, gravity,
  // dt_max, and the limiter's factor times the smallest neighbour step (gathered by the
  // last force computation).
  std::vector<double> crit(n, std::numeric_limits<double>::infinity());
  if (coord_.comoving()) {
    comoving_criteria(std::span<double>(crit));  // in ln a
  } else if (gas) {
    hydro_->timesteps(store_, std::span<double>(crit));
  }
  if constexpr (Dim == 3) {
    if (gravity_on() && !coord_.comoving()) {
      const auto& g = gravity_->params();
      const auto ns = static_cast<std::int64_t>(n);
#pragma omp parallel for schedule(static)
      for (std::int64_t i = 0; i < ns; ++i) {
        const double a =
            pm_split_ ? (store_.acc[i] + store_.acc_long[i]).norm() : store_.acc[i].norm();
        crit[i] = std::min(crit[i], gravity::gravity_dt(a, g.eta, g.softening));
      }
    }
  }
  sink_timesteps(crit);
  cooling_timesteps(crit, /*starting_only=*/true);
  // TreePM: a new PM step where the last one ended (every particle is
  // synchronised there); no particle's step is longer (pm_step.cpp).
  const bool new_pm_step = pm_split_ && ti_now_ == pm_end_;
  const Tick pm_len = new_pm_step ? choose_pm_step() : pm_end_ - pm_begin_;
  if (pm_split_ && pm_len == 0) {  // alike on every process
    const double dt = pm_step_limit();
    if (dt < params_.time.dt_min) return std::max(dt, std::numeric_limits<double>::min());
    const std::string var = coord_.comoving() ? "ln a" : "t";
    throw RuntimeFailure("TreePM's PM step of " + format_double(dt) + " (in " + var + ") at " +
                         var + " = " + format_double(time_) +
                         " is shorter than one tick of the time bins' timeline (" +
                         format_double(line_.tick()) + " = the time to the next output / " +
                         "2^56); set time.dt_max to 0 or above one tick, or write outputs more " +
                         "often (output.interval, output.extra_times, output.redshifts)");
  }
  std::vector<Tick> steps(n, 0);
  double shortest = std::numeric_limits<double>::infinity();
  double below_tick = std::numeric_limits<double>::infinity();  // the shortest step of 0 ticks
  std::uint64_t below_tick_id = 0;
  for (std::size_t i = 0; i < n; ++i) {
    if (store_.ti_end[i] != ti_now_) continue;
    double dt = crit[i];
    if (params_.time.dt_max > 0) dt = std::min(dt, params_.time.dt_max);
    if (limiter && store_.type[i] == ParticleType::Gas && store_.dt_neighbours[i] > 0)
      dt = std::min(dt, params_.time.limiter_factor * store_.dt_neighbours[i]);  // 0: no data yet
    steps[i] = choose_step(dt, tick, ti_now_);
    if (pm_split_) steps[i] = std::min(steps[i], pm_len);
    shortest = std::min(shortest, steps[i] > 0 ? line_.span(steps[i]) : dt);
    if (steps[i] == 0 && dt < below_tick) {
      below_tick = dt;
      below_tick_id = store_.id[i];
    }
  }
  // Too short a step: report it before anything changes (the run loop
  // writes a checkpoint of this state and stops); on every process alike.
  if (distributed()) shortest = comm_->allreduce(shortest, parallel::Op::Min);
  if (shortest < params_.time.dt_min) return std::max(shortest, std::numeric_limits<double>::min());
  refuse_steps_below_tick(below_tick, below_tick_id);
  if (limiter) wake_up(steps);

  ScopedTimer t(times_.integrate);
  if (new_pm_step) {
    pm_begin_ = ti_now_;
    pm_end_ = ti_now_ + pm_len;
  }
  const auto ns = static_cast<std::int64_t>(n);
  if (gas && hydro_->has_switches()) advance_switches(steps);
  // Comoving runs: the opening kicks' factors per bin (docs/physics.md §22).
  std::vector<StepFactors> open_f(coord_.comoving() ? kMaxBin + 1 : 0);
  for (std::size_t b = 0; b < open_f.size(); ++b) {
    const double t0 = line_.time(ti_now_);
    open_f[b] = coord_.factors(t0, t0 + 0.5 * line_.span(Tick{1} << (kMaxBin - b)));
  }
  // The long-range kick so far belongs to the PM step, not to the new steps.
  const double long_kick = pm_split_ ? long_range_kick(ti_now_) : 0.0;
#pragma omp parallel for schedule(static)
  for (std::int64_t i = 0; i < ns; ++i) {
    const bool is_gas = gas && store_.type[i] == ParticleType::Gas;
    const Tick len = store_.ti_end[i] - store_.ti_begin[i];
    if (store_.ti_end[i] == ti_now_ && coord_.comoving()) {
      const StepFactors& f = open_f[bin_of(steps[i])];
      store_.vel_half[i] = kicked(i, store_.vel[i], f);
      if (pm_split_) store_.vel_half[i] -= store_.acc_long[i] * long_kick;
      if (is_gas)
        store_.entropy_half[i] = store_.entropy[i] + store_.dentropy_dt[i] * f.kick_entropy;
      store_.ti_begin[i] = ti_now_;
      store_.ti_end[i] = ti_now_ + steps[i];
    } else if (store_.ti_end[i] == ti_now_) {  // the opening half-kick of the new step
      const double half = 0.5 * line_.span(steps[i]);
      store_.vel_half[i] = store_.vel[i] + store_.acc[i] * half;
      if (pm_split_) store_.vel_half[i] -= store_.acc_long[i] * long_kick;
      if (is_gas) store_.entropy_half[i] = store_.entropy[i] + store_.dentropy_dt[i] * half;
      if (is_gas && magnetic()) open_field_kick(i, half);
      store_.ti_begin[i] = ti_now_;
      store_.ti_end[i] = ti_now_ + steps[i];
    } else if (limiter && is_gas && store_.dt_wake[i] > 0 && store_.dt_wake[i] < line_.span(len)) {
      shorten_step(i, store_.dt_wake[i]);  // woken by a neighbour with a much shorter step
    }
  }
  return 0.0;
}

template <int Dim>
void Simulation<Dim>::shorten_step(std::size_t i, double within) {
  // The step now ends at the first multiple after ti_now of the longest
  // power-of-two step within `within`, and the opening kick is cut to half
  // the shortened step (Durier & Dalla Vecchia 2012), so the two kicks
  // still add up.
  const Tick w = std::max<Tick>(1, choose_step(within, line_.tick(), 0));
  const Tick end = std::min(store_.ti_end[i], (ti_now_ / w + 1) * w);
  if (end == store_.ti_end[i]) return;
  const double cut = 0.5 * line_.span(store_.ti_end[i] - end);
  if (coord_.comoving()) {  // the kick from the new mid-step to the old one, undone
    const double mid_new =
        line_.time(store_.ti_begin[i]) + 0.5 * line_.span(end - store_.ti_begin[i]);
    const StepFactors f = coord_.factors(mid_new, mid_new + cut);
    store_.vel_half[i] = kicked(i, store_.vel_half[i], {0, -f.kick_grav, -f.kick_hydro});
    store_.entropy_half[i] -= store_.dentropy_dt[i] * f.kick_entropy;
  } else {
    store_.vel_half[i] -= store_.acc[i] * cut;
    store_.entropy_half[i] -= store_.dentropy_dt[i] * cut;
    if (magnetic()) {
      store_.b_half[i] -= store_.db_dt[i] * cut;
      store_.psi_half[i] -= store_.dpsi_dt[i] * cut;
      if constexpr (Dim < 3) store_.vel_out_half[i] -= store_.acc_out[i] * cut;
    }
  }
  store_.ti_end[i] = end;
}

template <int Dim>
void Simulation<Dim>::advance_switches(std::span<const Tick> steps) {
  // The particles that start a step now, over the step they start, in the
  // time of the switch's rates: physical time, or for comoving runs (rates
  // of the comoving u, h and v_sig: a^((3 gamma_c - 1) / 2) times the
  // physical ones) int dt / a^((3 gamma_c - 1) / 2) over the step (the drift
  // factor for gamma_c = 5/3).
  const double tau = line_.time(ti_now_);
  // One integral per step length, not one per particle: the particles that
  // start a step now share a few lengths (one per bin). Per particle it was
  // 3 % of the cluster example's samples, all on one thread.
  std::vector<std::pair<Tick, double>> factor_of;
  auto factor = [&](Tick len) {
    for (const auto& [l, f] : factor_of)
      if (l == len) return f;
    const double span = line_.span(len);
    const double f = coord_.comoving() ? coord_.switch_factor(tau, tau + span) : span;
    factor_of.emplace_back(len, f);
    return f;
  };
  std::vector<double> dt(store_.size(), 0.0);
  for (std::size_t i = 0; i < store_.size(); ++i)
    if (store_.ti_end[i] == ti_now_) dt[i] = factor(steps[i]);
  hydro_->advance_switches(store_, dt);
}

template <int Dim>
void Simulation<Dim>::refuse_steps_below_tick(double dt, std::uint64_t id) const {
  // A step of 0 ticks would not advance the timeline: no time bin holds it.
  // Every process throws the same error: the particle's step and ID are
  // reduced over all of them.
  if (distributed()) {
    const double shortest = comm_->allreduce(dt, parallel::Op::Min);
    id = comm_->allreduce(std::isfinite(shortest) && dt == shortest ? id : std::uint64_t{0},
                          parallel::Op::Max);
    dt = shortest;
  }
  if (!std::isfinite(dt)) return;
  const std::string var = coord_.comoving() ? "ln a" : "t";
  throw RuntimeFailure(
      "particle ID " + std::to_string(id) + " needs a time step of " + format_double(dt) + " (in " +
      var + ") at " + var + " = " + format_double(time_) +
      ", shorter than one tick of the time bins' timeline (" + format_double(line_.tick()) +
      " = the time to the next output, " + format_double(line_.t_end - line_.t_begin) +
      ", / 2^56): no time bin can hold it. Set time.dt_min above one tick to stop such a run "
      "with a checkpoint, write outputs more often (output.interval, output.extra_times, "
      "output.redshifts) for shorter ticks, or check the ICs, gravity.softening and "
      "hydro.courant");
}

template <int Dim>
void Simulation<Dim>::wake_up(std::span<Tick> steps) {
  // The limiter's wake-up with the steps just chosen (Saitoh & Makino 2009;
  // SWIFT's limiter loop after its time-step task): every gas particle i
  // that starts a step now asks its neighbours for steps within F Delta_i.
  // Only those can ask anything whose step got shorter (a neighbour that
  // starts a step now had its step capped by i's old one) or whose longest
  // neighbour step, gathered by the force pass just done (dt_wake), exceeds
  // F Delta_i.
  ScopedTimer t(times_.hydro);
  const std::size_t n = store_.size();
  const double factor = params_.time.limiter_factor;
  const double inf = std::numeric_limits<double>::infinity();
  std::vector<std::uint8_t> wakers(n, 0);
  std::vector<double> cap(n, inf);
  std::uint64_t count = 0;
  const auto ns = static_cast<std::int64_t>(n);
#pragma omp parallel for schedule(static) reduction(+ : count)
  for (std::int64_t i = 0; i < ns; ++i) {
    if (store_.ti_end[i] != ti_now_ || store_.type[i] != ParticleType::Gas) continue;
    cap[i] = factor * line_.span(steps[i]);
    wakers[i] = steps[i] < store_.ti_end[i] - store_.ti_begin[i] || cap[i] < store_.dt_wake[i];
    count += wakers[i];
  }
  if (distributed()) count = comm_->allreduce(count, parallel::Op::Sum);
  // The requests to the particles in mid-step, the smallest of all rounds
  // (+inf: none); assign_steps reads them from dt_wake.
  std::vector<double> requests(n, inf);
  // A neighbour that starts a step now takes one within the cap (SWIFT's
  // timestep_limiter task), and then asks its own neighbours in turn: rounds
  // until no step changes, so that the condition holds for the steps taken.
  while (count > 0) {
    std::fill(store_.dt_wake.begin(), store_.dt_wake.end(), inf);
    if (distributed()) {
      Halo h = with_ghosts(0.0, wakers);  // the wakers' neighbours, here and elsewhere
      std::vector<std::uint8_t> row_wakers(h.store.size(), 0);
      std::vector<double> row_cap(h.store.size(), inf);
      for (std::size_t k = 0; k < h.store.size(); ++k) {
        if (!h.local[k] || !wakers[h.at[k]]) continue;
        row_wakers[k] = 1;
        row_cap[k] = cap[h.at[k]];
      }
      h.store.dt_wake.assign(h.store.size(), inf);
      sph::wake_neighbours(h.store, h.tree, box_, row_wakers, row_cap, h.store.dt_wake);
      return_wake_ups(h);
    } else {
      sph::wake_neighbours(store_, tree_, box_, wakers, cap, store_.dt_wake);
    }
    count = 0;
#pragma omp parallel for schedule(static) reduction(+ : count)
    for (std::int64_t i = 0; i < ns; ++i) {
      wakers[i] = 0;
      if (!std::isfinite(store_.dt_wake[i])) continue;
      if (store_.ti_end[i] != ti_now_) {
        requests[i] = std::min(requests[i], store_.dt_wake[i]);
        continue;
      }
      const Tick w = choose_step(store_.dt_wake[i], line_.tick(), ti_now_);
      if (w == 0 || w >= steps[i]) continue;
      steps[i] = w;
      cap[i] = factor * line_.span(w);
      wakers[i] = 1;
      ++count;
    }
    if (distributed()) count = comm_->allreduce(count, parallel::Op::Sum);
  }
  std::copy(requests.begin(), requests.end(), store_.dt_wake.begin());
}

template <int Dim>
void Simulation<Dim>::drift_bins(Tick ti_next) {
  ScopedTimer t(times_.integrate);
  const bool comoving = coord_.comoving();
  // Comoving runs: the drift factor, and each particle's kick factors from
  // the middle of its step to ti_next for the prediction.
  const double dt = comoving ? coord_.factors(line_.time(ti_now_), line_.time(ti_next)).drift
                             : line_.span(ti_next - ti_now_);
  const double long_kick = pm_split_ ? long_range_kick(ti_next) : 0.0;
  const double half_tick = 0.5 * line_.tick();
  const auto n = static_cast<std::int64_t>(store_.size());
  const bool gas = hydro_on();
  const double h_cap = box_.periodic ? 0.5 * box_.size.minCoeff() * (1.0 - 1e-6)
                                     : std::numeric_limits<double>::infinity();
  bool wrapped = false;
#pragma omp parallel reduction(|| : wrapped)
  {
    MidStepFactors mid_step(coord_, line_, ti_next);  // comoving runs' predictions
#pragma omp for schedule(static)
    for (std::int64_t i = 0; i < n; ++i) {
      const StepFactors* pf = comoving ? &mid_step(store_.ti_begin[i], store_.ti_end[i]) : nullptr;
      const Vec<Dim> x = store_.pos[i] + store_.vel_half[i] * dt;
      store_.pos[i] = box_.wrap(x);
      wrapped = wrapped || (store_.pos[i] != x);
      // t_next - t_mid of the particle's step: the prediction from the half-step values.
      const auto tb = static_cast<std::int64_t>(store_.ti_begin[i]);
      const auto te = static_cast<std::int64_t>(store_.ti_end[i]);
      const double dtp =
          static_cast<double>(2 * static_cast<std::int64_t>(ti_next) - tb - te) * half_tick;
      store_.vel[i] = comoving ? kicked(i, store_.vel_half[i], *pf)
                               : Vec<Dim>(store_.vel_half[i] + store_.acc[i] * dtp);
      if (pm_split_) {
        store_.vel[i] += store_.acc_long[i] * long_kick;
        store_.drift_since_pm[i] += store_.vel_half[i] * dt;
      }
      if (!gas || store_.type[i] != ParticleType::Gas) continue;
      store_.entropy[i] =
          store_.entropy_half[i] + store_.dentropy_dt[i] * (comoving ? pf->kick_entropy : dtp);
      if (magnetic()) close_field_kick(i, dtp);  // no comoving field (setup_mhd)
      if (store_.ti_end[i] != ti_next) {  // stays inactive: h and rho follow div v (GADGET-2)
        const double dv = store_.div_v[i] * dt;
        store_.h[i] = std::min(h_cap, store_.h[i] * std::exp(dv / Dim));
        store_.rho[i] *= std::exp(-dv);
      }
    }
  }
  wrapped_since_build_ = wrapped_since_build_ || wrapped;
  ti_now_ = ti_next;
  time_ = line_.time(ti_next);
}

template <int Dim>
void Simulation<Dim>::close_kicks() {
  ScopedTimer t(times_.integrate);
  const auto n = static_cast<std::int64_t>(store_.size());
  const bool gas = hydro_on();
  const double long_kick = pm_split_ ? long_range_kick(ti_now_) : 0.0;
  if (coord_.comoving()) {
#pragma omp parallel
    {
      MidStepFactors mid_step(coord_, line_, ti_now_);
#pragma omp for schedule(static)
      for (std::int64_t i = 0; i < n; ++i) {
        if (!active_[i]) continue;
        const StepFactors& f = mid_step(store_.ti_begin[i], store_.ti_end[i]);
        store_.vel[i] = kicked(i, store_.vel_half[i], f);
        if (pm_split_) store_.vel[i] += store_.acc_long[i] * long_kick;
        if (gas && store_.type[i] == ParticleType::Gas)
          store_.entropy[i] = store_.entropy_half[i] + store_.dentropy_dt[i] * f.kick_entropy;
      }
    }
    return;
  }
#pragma omp parallel for schedule(static)
  for (std::int64_t i = 0; i < n; ++i) {
    if (!active_[i]) continue;
    const double half = 0.5 * line_.span(store_.ti_end[i] - store_.ti_begin[i]);
    store_.vel[i] = store_.vel_half[i] + store_.acc[i] * half;
    if (pm_split_) store_.vel[i] += store_.acc_long[i] * long_kick;
    if (gas && store_.type[i] == ParticleType::Gas) {
      store_.entropy[i] = store_.entropy_half[i] + store_.dentropy_dt[i] * half;
      if (magnetic()) close_field_kick(i, half);
    }
  }
}

template <int Dim>
std::uint64_t Simulation<Dim>::refresh_neighbour_density(ParticleStore<Dim>& store,
                                                         const tree::Octree<Dim>& tree,
                                                         std::span<const std::uint8_t> targets) {
  std::uint64_t refreshed = 0;
  for (std::size_t i = 0; i < targets.size(); ++i) refreshed += targets[i];
  if (refreshed == 0) return 0;
  // The warnings count clamps of the step's every density evaluation.
  sph::add_warning_counts(density_stats_, hydro_->density(store, tree, box_, targets));
  return refreshed;
}

#define VIRIAL_INSTANTIATE(Dim)                                                        \
  template std::uint64_t Simulation<Dim>::refresh_neighbour_density(                   \
      ParticleStore<Dim>&, const tree::Octree<Dim>&, std::span<const std::uint8_t>);   \
  template void Simulation<Dim>::set_timeline(const TimeLineState&);                   \
  template BinStep Simulation<Dim>::step_bins(double);                                 \
  template void Simulation<Dim>::open_segment(double);                                 \
  template double Simulation<Dim>::assign_steps();                                     \
  template void Simulation<Dim>::refuse_steps_below_tick(double, std::uint64_t) const; \
  template void Simulation<Dim>::wake_up(std::span<Tick>);                             \
  template void Simulation<Dim>::shorten_step(std::size_t, double);                    \
  template void Simulation<Dim>::advance_switches(std::span<const Tick>);              \
  template void Simulation<Dim>::drift_bins(Tick);                                     \
  template void Simulation<Dim>::close_kicks();
VIRIAL_FOR_EACH_DIM(VIRIAL_INSTANTIATE)
#undef VIRIAL_INSTANTIATE

}  // namespace virial::integrate
