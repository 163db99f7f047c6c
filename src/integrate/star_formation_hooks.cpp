//! The Simulation's hooks into the star-formation module (src/star_formation;
//! docs/physics.md §28): the checks and the solver at construction; at the
//! end of each particle's step, the law's verdict on the active gas (the
//! multiphase gas of springel-hernquist relaxes to its effective energy in
//! place of the cooling, which then skips it) and, after the cooling, the
//! stochastic conversion of gas into star particles. Comoving runs use the
//! physical density and energy and the cosmic time of each step.
#include <cmath>
#include <map>
#include <string>

#include "core/dims.hpp"
#include "core/errors.hpp"
#include "integrate/gas_module_checks.hpp"
#include "integrate/simulation.hpp"
#include "star_formation/stochastic.hpp"

namespace virial::integrate {

template <int Dim>
void Simulation<Dim>::setup_star_formation() {
  namespace sf = star_formation;
  const sf::StarFormationParams& p = params_.star_formation;
  if (!p.enabled) return;
  p.validate();
  require_physical_3d_gas(
      "star_formation.enabled", params_.units.has_value(), Dim, params_.hydro.enabled,
      "the thresholds are in cm^-3 and K, the rates in Gyr", "", "stars form from gas");
  if (params_.sinks.enabled)
    throw InputError(
        "star_formation.enabled = true with sinks.enabled = true: a run forms either sinks or "
        "star particles from its gas; set one of them to false");
  std::uint64_t largest = 0;  // of the gas: stars' IDs may carry a generation
  for (std::size_t i = 0; i < store_.size(); ++i)
    if (store_.type[i] == ParticleType::Gas) largest = std::max(largest, store_.id[i]);
  if (distributed()) largest = comm_->allreduce(largest, parallel::Op::Max);
  if (largest > sf::kLargestGasId)
    throw InputError(
        "star_formation.enabled = true needs ParticleIDs below 2^56 (the top 8 bits "
        "number the stars a gas particle forms), and the IC file has gas ID " +
        std::to_string(largest) + "; renumber the particles");
  const double h = params_.cosmology.enabled ? params_.cosmology.h : 1.0;
  // Comoving runs: the mean baryon density today, for the overdensity threshold.
  const double mean_baryons =
      coord_.comoving()
          ? params_.cosmology.omega_b * coord_.background().critical_density(params_.gravity.G)
          : 0.0;
  star_formation_ =
      sf::make_star_formation_solver(p, params_.hydro.gamma, cooling::CodeUnits(*params_.units, h),
                                     params_.units->mass_in_g / h, cooling_.get(), mean_baryons);
}

template <int Dim>
std::vector<double> Simulation<Dim>::physical_steps(std::span<const std::uint8_t> active, double dt,
                                                    std::span<const std::size_t> todo) const {
  // `dt` for global steps; the step from ti_begin to now in the time bins
  // (in comoving runs the cosmic time between its ends, one per step length).
  std::vector<double> steps(todo.size(), dt);
  if (active.empty()) return steps;
  std::map<Tick, double> cosmic;
  for (std::size_t k = 0; k < todo.size(); ++k) {
    const Tick len = store_.ti_end[todo[k]] - store_.ti_begin[todo[k]];
    if (!coord_.comoving()) {
      steps[k] = line_.span(len);
      continue;
    }
    auto [it, fresh] = cosmic.try_emplace(len, 0.0);
    if (fresh)
      it->second = coord_.time(line_.time(ti_now_)) - coord_.time(line_.time(ti_now_ - len));
    steps[k] = it->second;
  }
  return steps;
}

template <int Dim>
std::vector<std::uint8_t> Simulation<Dim>::star_forming_gas(std::span<const std::uint8_t> active,
                                                            double dt) {
  if (!star_formation_) return {};
  ScopedTimer t(times_.integrate);
  const std::size_t n = store_.size();
  std::vector<std::uint8_t> multiphase(n, 0);
  const double a = coord_.scale_factor(time_);
  const double z = coord_.comoving() ? 1.0 / a - 1.0 : 0.0;
  std::vector<std::size_t> todo;
  for (std::size_t i = 0; i < n; ++i)
    if (store_.type[i] == ParticleType::Gas && (active.empty() || active[i])) todo.push_back(i);
  const std::vector<double> steps = physical_steps(active, dt, todo);
  sf_rate_.assign(n, 0.0);
  std::vector<double> lost(todo.size(), 0.0);
  const auto m = static_cast<std::int64_t>(todo.size());
#pragma omp parallel for schedule(dynamic, 64)
  for (std::int64_t k = 0; k < m; ++k) {
    const std::size_t i = todo[k];
    const double u = physical_energy(i);
    const star_formation::StarFormingGas g = star_formation_->evaluate(physical_density(i), u, z);
    sf_rate_[i] = g.specific_rate;
    store_.sfr[i] = star_formation_->solar_masses_per_year(g.specific_rate * store_.mass[i]);
    if (!g.multiphase) continue;
    multiphase[i] = 1;
    // The effective model's energy equation: u relaxes exponentially to u_eff.
    const double u_new = g.u_eff + (u - g.u_eff) * std::exp(-steps[k] / g.relax_time);
    store_.entropy[i] *= u_new / u;  // at fixed density A scales with u
    lost[k] = store_.mass[i] * (u - u_new);
  }
  double sum = 0;
  for (const double l : lost) sum += l;  // in a fixed order: restarts repeat it bit for bit
  if (distributed()) sum = comm_->allreduce(sum, parallel::Op::Sum);
  radiated_ += sum;
  return multiphase;
}

template <int Dim>
void Simulation<Dim>::form_stars(std::span<const std::uint8_t> active, double dt) {
  if (!star_formation_) return;
  ScopedTimer t(times_.integrate);
  namespace sf = star_formation;
  const std::size_t n = store_.size();
  std::vector<std::size_t> todo;
  for (std::size_t i = 0; i < n; ++i)
    if (store_.type[i] == ParticleType::Gas && (active.empty() || active[i]) && sf_rate_[i] > 0)
      todo.push_back(i);
  const std::vector<double> steps = physical_steps(active, dt, todo);
  const double born = coord_.comoving() ? coord_.scale_factor(time_) : time_;
  const double generations = params_.star_formation.generations;
  std::uint64_t changed = 0;
  double taken = 0;  // the thermal energy the stars take from the gas
  for (std::size_t k = 0; k < todo.size(); ++k) {
    const std::size_t i = todo[k];
    if (!(store_.initial_mass[i] > 0)) store_.initial_mass[i] = store_.mass[i];
    const double m_star = store_.initial_mass[i] / generations;
    const double p = sf::conversion_probability(store_.mass[i], m_star, sf_rate_[i], steps[k]);
    if (!(sf::uniform_draw(store_.id[i], time_) < p)) continue;
    ++changed;
    // The star keeps the gas particle's position, velocity and acceleration:
    // mass and momentum move exactly, and its opening kick completes the
    // pair forces of the last SPH pass (gravity's only from its next step).
    std::size_t s = i;
    if (store_.mass[i] > 1.5 * m_star) {  // a new particle; the gas keeps the rest
      const auto spawned = static_cast<std::uint64_t>(
          std::llround((store_.initial_mass[i] - store_.mass[i]) / m_star) + 1);
      s = store_.size();
      store_.for_each_field([&](const FieldInfo&, auto& v) {
        if (!v.empty()) v.push_back(v[i]);
      });
      store_.id[s] = sf::spawned_star_id(store_.id[i], spawned);
      store_.mass[s] = m_star;
      store_.mass[i] -= m_star;
      store_.sfr[s] = 0;
    }
    taken += store_.mass[s] * physical_energy(i);
    store_.type[s] = ParticleType::Star;
    store_.formation_time[s] = born;
    store_.initial_mass[s] = store_.mass[s];
  }
  if (distributed()) {
    changed = comm_->allreduce(changed, parallel::Op::Sum);
    taken = comm_->allreduce(taken, parallel::Op::Sum);
  }
  // E_tot counts the gas's thermal energy only: the stars' share leaves it,
  // booked with the energy radiated so that E_tot + E_radiated stays conserved.
  radiated_ += taken;
  if (changed == 0) return;
  // The gas and the particle ranges of the tree changed.
  if (distributed())
    decompose_and_build();
  else
    rebuild_tree();
}

#define VIRIAL_INSTANTIATE(Dim)                                                   \
  template void Simulation<Dim>::setup_star_formation();                          \
  template std::vector<double> Simulation<Dim>::physical_steps(                   \
      std::span<const std::uint8_t>, double, std::span<const std::size_t>) const; \
  template std::vector<std::uint8_t> Simulation<Dim>::star_forming_gas(           \
      std::span<const std::uint8_t>, double);                                     \
  template void Simulation<Dim>::form_stars(std::span<const std::uint8_t>, double);
VIRIAL_FOR_EACH_DIM(VIRIAL_INSTANTIATE)
#undef VIRIAL_INSTANTIATE

}  // namespace virial::integrate
