//! Comoving integration (Springel 2005, MNRAS 364, 1105, sec. 3-4;
//! docs/physics.md §22): the checks of a cosmological Simulation, the Hubble
//! flow and the factors of a of the SPH viscosity and the capped comoving
//! softening before each force computation, the time-step criteria in ln a,
//! and the energies of statistics.txt in physical peculiar terms.
#include <cmath>
#include <cstdint>
#include <limits>

#include "core/dims.hpp"
#include "core/errors.hpp"
#include "gravity/timestep.hpp"
#include "integrate/simulation.hpp"

namespace virial::integrate {

template <int Dim>
void Simulation<Dim>::setup_comoving() {
  if (Dim != 3)
    throw InputError("[cosmology] enabled = true needs a 3D IC file (this one has Dimension = " +
                     std::to_string(Dim) + ")");
  if (!box_.periodic)
    throw InputError("[cosmology] enabled = true needs a periodic box (the IC file's BoxSize > 0)");
  if (!gravity_on()) throw InputError("[cosmology] enabled = true needs gravity.enabled = true");
  if (!params_.time.block_steps)
    throw InputError(
        "[cosmology] enabled = true needs time.block_steps = true (comoving "
        "integration runs on the time bins' timeline in ln a)");
  if (params_.sinks.enabled)
    throw InputError(
        "[sinks] enabled = true with [cosmology] enabled = true is not supported: sink creation "
        "and accretion test binding with comoving positions and momenta, without the factors of "
        "a of the physical 1/2 |dp|^2 / a^2 - G m / (a r); set sinks.enabled = false for "
        "comoving runs, or run sinks in a non-cosmological run");
  // The equation of state's comoving index sets the hydro factors; one
  // without a comoving form (a physical density scale) cannot run here. Asked
  // of the equation of state also on a process without gas of its own, so
  // that every process has the same factors (distribute() may add gas).
  double gamma_c = params_.hydro.gamma;
  if (params_.hydro.enabled) {
    const auto solver = hydro_on() ? nullptr : sph::make_hydro_solver<Dim>(params_.hydro);
    const sph::HydroSolver<Dim>& hydro = hydro_on() ? *hydro_ : *solver;
    gamma_c = hydro.comoving_gamma();
    if (!(gamma_c > 0))
      throw InputError("hydro.eos = \"" + params_.hydro.eos +
                       "\" with [cosmology] enabled = true is not supported: its density scale "
                       "hydro.rho_crit is physical, but comoving runs evaluate the equation of "
                       "state on the comoving density; use hydro.eos = \"adiabatic\" or "
                       "\"isothermal\" in comoving runs");
  }
  coord_ = TimeCoordinate(cosmology::Background(params_.cosmology, params_.hubble0), gamma_c);
}

template <int Dim>
void Simulation<Dim>::prepare_comoving_forces() {
  const double a = coord_.scale_factor(time_);
  // Relative velocities of the viscosity are physical ones times a: p_ij +
  // a^2 H x_ij; fac_mu puts them on the comoving sound speed's scale; the
  // time-dependent switch works in physical units with a (sph/comoving_viscosity.hpp).
  if (hydro_on())
    hydro_->set_comoving_viscosity(
        {a * a * coord_.background().hubble(a), coord_.viscosity_velocity_factor(time_), a});
  if constexpr (Dim == 3) {
    const double cap = params_.gravity.max_physical_softening;
    double eps = params_.gravity.softening;
    if (cap > 0 && eps * a > cap) eps = cap / a;
    // The solver keeps its Ewald table and mesh (each process alike: all are here with the same a).
    if (gravity_->params().softening != eps) gravity_->set_softening(eps);
  }
}

template <int Dim>
void Simulation<Dim>::comoving_criteria(std::span<double> crit) const {
  const double a = coord_.scale_factor(time_);
  const double H = coord_.background().hubble(a);
  const double gamma = coord_.gamma();
  const std::size_t n = store_.size();
  // Courant: C h / v_sig of the comoving quantities is a^-(1 + 3 (gamma_c - 1) / 2)
  // times the physical one (v_sig on the comoving sound speed's scale, fac_mu).
  if (hydro_on()) {
    hydro_->timesteps(store_, crit);
    const double s = H * std::pow(a, 1 + 1.5 * (gamma - 1));
    for (double& c : crit) c *= s;
  }
  if constexpr (Dim == 3) {
    // Gravity: sqrt(2 eta eps_phys / |a_phys|) with the physical peculiar
    // acceleration g / a^2 + f_sph a^(2 - 3 gamma_c).
    const auto& g = gravity_->params();
    const double hfac = std::pow(a, 2 - 3 * gamma);
    const auto ns = static_cast<std::int64_t>(n);
#pragma omp parallel for schedule(static)
    for (std::int64_t i = 0; i < ns; ++i) {
      // TreePM on its PM step: acc_grav is the short range, acc_long the rest.
      const Vec<Dim> grav =
          pm_split_ ? Vec<Dim>(store_.acc_grav[i] + store_.acc_long[i]) : store_.acc_grav[i];
      const Vec<Dim> acc = grav / (a * a) + (store_.acc[i] - store_.acc_grav[i]) * hfac;
      crit[i] = std::min(crit[i], H * gravity::gravity_dt(acc.norm(), g.eta, g.softening * a));
    }
  }
  if (params_.time.dt_max == 0)
    for (double& c : crit) c = std::min(c, kDefaultMaxStepLnA);
}

template <int Dim>
void Simulation<Dim>::comoving_scale(Conserved& c) const {
  // p = a^2 dx/dt = a v_pec; Phi_pec = phi / a; L = (a x) x (m v_pec) = x x m p.
  const double a = coord_.scale_factor(time_);
  c.E_kin /= a * a;
  c.E_pot /= a;
  for (double& p : c.p) p /= a;
}

#define VIRIAL_INSTANTIATE(Dim)                                              \
  template void Simulation<Dim>::setup_comoving();                           \
  template void Simulation<Dim>::prepare_comoving_forces();                  \
  template void Simulation<Dim>::comoving_criteria(std::span<double>) const; \
  template void Simulation<Dim>::comoving_scale(Conserved&) const;
VIRIAL_FOR_EACH_DIM(VIRIAL_INSTANTIATE)
#undef VIRIAL_INSTANTIATE

}  // namespace virial::integrate
