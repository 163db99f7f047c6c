#pragma once
//! Primordial gas in ionisation equilibrium (`cooling.function =
//! "primordial"`; docs/physics.md §26, §27.2): the rates of Katz, Weinberg &
//! Hernquist (1996) with, when cooling.uv_background is on, the
//! photo-ionisation and photo-heating of the UV background at the redshift
//! (none before its start), inverse Compton off the CMB, and metal lines of
//! cooling.metallicity. The temperature of a specific energy iterates mu of
//! the equilibrium state (equilibrium_at_energy).
#include <string_view>

#include "cooling/cooling_params.hpp"
#include "cooling/gas_state.hpp"
#include "cooling/metal_cooling.hpp"
#include "cooling/primordial_rates.hpp"
#include "cooling/uv_background.hpp"
#include "core/primordial_gas.hpp"

namespace virial::cooling {

class Primordial {
 public:
  static constexpr std::string_view name = "primordial";

  Primordial(const CoolingParams& p, double gamma)
      : gamma_(gamma), uv_(p.uv_background), metallicity_(p.metallicity) {}

  //! The photo rates at z (zero without the background).
  PhotoRates photo(double z) const { return uv_ ? UVBackground::published().at(z) : PhotoRates{}; }

  double temperature(double rho, double u, double z) const {
    return equilibrium_at_energy(hydrogen_number_density(rho), u, gamma_, photo(z)).T;
  }
  //! u of temperature T with mu of the equilibrium state at T.
  double energy(double rho, double T, double z) const {
    const IonisationState s = ionisation_equilibrium(hydrogen_number_density(rho), T, photo(z));
    return energy_of_temperature(T, gamma_, mean_molecular_weight(s));
  }
  //! du/dt = -n_H^2 (Lambda - Gamma) / n_H^2 / rho [erg g^-1 s^-1].
  double net_heating(double rho, double u, double z) const {
    const double n_H = hydrogen_number_density(rho);
    const PhotoRates ph = photo(z);
    const EquilibriumGas g = equilibrium_at_energy(n_H, u, gamma_, ph);
    double lambda = net_cooling_rate(n_H, g.T, z, ph, g.state);
    if (metallicity_ > 0) lambda += metal_line_cooling_rate(g.T, metallicity_);
    return -n_H * n_H * lambda / rho;
  }
  GasState state(double rho, double u, double z) const {
    const EquilibriumGas g =
        equilibrium_at_energy(hydrogen_number_density(rho), u, gamma_, photo(z));
    return {g.T, mean_molecular_weight(g.state), g.state.e, g.state.HI};
  }

 private:
  double gamma_;
  bool uv_;
  double metallicity_;
};

}  // namespace virial::cooling
