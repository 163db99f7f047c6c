//! The Simulation's hooks into the cooling module (src/cooling;
//! docs/physics.md §27): the checks and the solver at construction, the
//! cooling of the particles whose step ended, operator-split after their
//! closing kick (each over its own step, at its end-of-step density), and
//! the cooling time-step limit. Comoving runs cool with the physical density
//! rho_c / a^3, the physical u and the cosmic time of the step.
#include <cmath>
#include <limits>
#include <string>

#include "core/dims.hpp"
#include "core/errors.hpp"
#include "integrate/gas_module_checks.hpp"
#include "integrate/simulation.hpp"

namespace virial::integrate {

template <int Dim>
void Simulation<Dim>::setup_cooling() {
  const cooling::CoolingParams& c = params_.cooling;
  if (!c.enabled) return;
  c.validate();
  require_physical_3d_gas("cooling.enabled", params_.units.has_value(), Dim, params_.hydro.enabled,
                          "the cooling rates are in cgs", ": the rates need densities per cm^3",
                          "it cools the gas");
  // Asked of the equation of state also on a process without gas of its
  // own, so that every process decides alike.
  const auto made = hydro_ ? nullptr : sph::make_hydro_solver<Dim>(params_.hydro);
  if (!(hydro_ ? *hydro_ : *made).evolves_entropy())
    throw InputError("cooling.enabled = true with hydro.eos = \"" + params_.hydro.eos +
                     "\": isothermal and barotropic gas have no thermal energy to radiate; use "
                     "hydro.eos = \"adiabatic\"");
  const double h = params_.cosmology.enabled ? params_.cosmology.h : 1.0;
  cooling_ =
      cooling::make_cooling_solver(c, params_.hydro.gamma, cooling::CodeUnits(*params_.units, h));
}

template <int Dim>
double Simulation<Dim>::physical_density(std::size_t i) const {
  const double a = coord_.scale_factor(time_);
  return store_.rho[i] / (a * a * a);
}

template <int Dim>
double Simulation<Dim>::physical_energy(std::size_t i) const {
  // A is physical (docs/physics.md §22.2): u = A rho^(gamma - 1) / (gamma - 1).
  const double gm1 = params_.hydro.gamma - 1;
  return store_.entropy[i] * std::pow(physical_density(i), gm1) / gm1;
}

template <int Dim>
void Simulation<Dim>::cool(std::span<const std::uint8_t> active, double dt,
                           std::span<const std::uint8_t> skip) {
  if (!cooling_) return;  // alike on every process
  ScopedTimer t(times_.integrate);
  const std::size_t n = hydro_on() ? store_.size() : 0;
  const double a = coord_.scale_factor(time_);
  const double z = coord_.comoving() ? 1.0 / a - 1.0 : 0.0;
  std::vector<std::size_t> todo;
  for (std::size_t i = 0; i < n; ++i) {
    if (store_.type[i] != ParticleType::Gas || (!active.empty() && !active[i])) continue;
    if (!skip.empty() && skip[i]) continue;
    todo.push_back(i);
  }
  const std::vector<double> steps = physical_steps(active, dt, todo);
  // Comoving runs: the physical density falls as a^-3 along the step (the
  // comoving one is held at its end value), so the rates see -3 H.
  const double dlnrho_dt = coord_.comoving() ? -3 * coord_.background().hubble(a) : 0.0;
  std::vector<double> lost(todo.size(), 0.0);
  const auto m = static_cast<std::int64_t>(todo.size());
  // The rates at z once (a process without such gas builds no tables).
  const auto rates = m > 0 ? cooling_->at(z) : nullptr;
  // Dense gas takes more sub-steps: dynamic chunks balance the threads.
#pragma omp parallel for schedule(dynamic, 64)
  for (std::int64_t k = 0; k < m; ++k) {
    const std::size_t i = todo[k];
    const double u = physical_energy(i);
    const double u_new = rates->cooled(physical_density(i), u, steps[k], dlnrho_dt);
    // At fixed density, A scales with u.
    store_.entropy[i] *= u_new / u;
    lost[k] = store_.mass[i] * (u - u_new);
  }
  double sum = 0;
  for (const double l : lost) sum += l;  // in a fixed order: restarts repeat it bit for bit
  if (distributed()) sum = comm_->allreduce(sum, parallel::Op::Sum);
  radiated_ += sum;
}

template <int Dim>
void Simulation<Dim>::cooling_timesteps(std::span<double> crit, bool starting_only) const {
  if (!cooling_ || !hydro_on() || !(params_.cooling.timestep_fraction > 0)) return;
  const double f = params_.cooling.timestep_fraction;
  const double a = coord_.scale_factor(time_);
  const double z = coord_.comoving() ? 1.0 / a - 1.0 : 0.0;
  const auto n = static_cast<std::int64_t>(store_.size());
  const auto rates = cooling_->at(z);
#pragma omp parallel for schedule(static)
  for (std::int64_t i = 0; i < n; ++i) {
    if (store_.type[i] != ParticleType::Gas) continue;
    if (starting_only && store_.ti_end[i] != ti_now_) continue;
    // Multiphase gas follows the star-formation model's energy equation.
    if (star_formation_ && star_formation_->multiphase_at(physical_density(i), z)) continue;
    const double t_cool = rates->cooling_time(physical_density(i), physical_energy(i));
    if (std::isfinite(t_cool)) crit[i] = std::min(crit[i], coord_.variable_step(f * t_cool, time_));
  }
}

#define VIRIAL_INSTANTIATE(Dim)                                              \
  template void Simulation<Dim>::setup_cooling();                            \
  template double Simulation<Dim>::physical_density(std::size_t) const;      \
  template double Simulation<Dim>::physical_energy(std::size_t) const;       \
  template void Simulation<Dim>::cool(std::span<const std::uint8_t>, double, \
                                      std::span<const std::uint8_t>);        \
  template void Simulation<Dim>::cooling_timesteps(std::span<double>, bool) const;
VIRIAL_FOR_EACH_DIM(VIRIAL_INSTANTIATE)
#undef VIRIAL_INSTANTIATE

}  // namespace virial::integrate
