#pragma once
//! The primordial cooling function at one redshift evaluated directly
//! (docs/physics.md §27.2): each call solves T(u) with its ionisation
//! equilibrium and sums the rates of primordial_rates. The reference of
//! primordial_table, and its answer outside the table's range.
#include <cmath>

#include "cooling/gas_state.hpp"
#include "cooling/metal_cooling.hpp"
#include "cooling/primordial_rates.hpp"
#include "core/primordial_gas.hpp"

namespace virial::cooling {

class PrimordialExact {
 public:
  PrimordialExact(double gamma, double metallicity, double z, const PhotoRates& photo)
      : gamma_(gamma), metallicity_(metallicity), z_(z), photo_(photo) {}
  //! T and the state of specific energy u [erg/g] at density rho [g/cm^3]:
  //! the root of g(T) = (gamma - 1) mu(T) m_p u / k_B - T, from the
  //! last solve's (or the neutral) mu by a fixed-point step and then secant steps (one
  //! equilibrium each: neutral or fully ionised gas settles at once,
  //! photo-ionised gas in a few), to 1e-12; where eight do not settle it
  //! (mu falling fast with T), equilibrium_at_energy's bracketing solve.
  EquilibriumGas equilibrium(double rho, double u) const {
    const double n_H = hydrogen_number_density(rho);
    auto step = [&](double T, IonisationState& s) {
      s = ionisation_equilibrium(n_H, T, photo_);
      return temperature_of_energy(u, gamma_, mean_molecular_weight(s));
    };
    // The start: the T of the last solve's mu (the stages of one update
    // are near each other), else the neutral mu's.
    const double mu0 = mu_last_ > 0 ? mu_last_ : mean_molecular_weight(Ionisation::Neutral);
    IonisationState s;
    double T0 = temperature_of_energy(u, gamma_, mu0);
    double g0 = step(T0, s) - T0;
    EquilibriumGas found{T0, s};
    bool settled = std::abs(g0) <= 1e-12 * T0;
    double T1 = T0 + g0;
    for (int k = 0; k < 8 && !settled; ++k) {
      const double g1 = step(T1, s) - T1;
      if (std::abs(g1) <= 1e-12 * T1) {
        found = {T1, s};
        settled = true;
        break;
      }
      if (g1 == g0) break;
      const double T2 = T1 - g1 * (T1 - T0) / (g1 - g0);
      if (!(T2 > 0)) break;
      T0 = T1, g0 = g1, T1 = T2;
    }
    if (!settled) found = equilibrium_at_energy(n_H, u, gamma_, photo_);
    mu_last_ = mean_molecular_weight(found.state);
    return found;
  }
  double temperature(double rho, double u) const { return equilibrium(rho, u).T; }
  //! u of temperature T with mu of the equilibrium state at T.
  double energy(double rho, double T) const {
    const IonisationState s = ionisation_equilibrium(hydrogen_number_density(rho), T, photo_);
    return energy_of_temperature(T, gamma_, mean_molecular_weight(s));
  }
  //! du/dt = -n_H^2 L / rho, L = (Lambda - Gamma) / n_H^2 [erg g^-1 s^-1].
  double net_heating(double rho, double u) const {
    const double n_H = hydrogen_number_density(rho);
    const EquilibriumGas g = equilibrium(rho, u);
    double lambda = net_cooling_rate(n_H, g.T, z_, photo_, g.state);
    if (metallicity_ > 0) lambda += metal_line_cooling_rate(g.T, metallicity_);
    return -n_H * n_H * lambda / rho;
  }
  GasState state(double rho, double u) const {
    const EquilibriumGas g = equilibrium(rho, u);
    return {g.T, mean_molecular_weight(g.state), g.state.e, g.state.HI};
  }

  double gamma() const { return gamma_; }
  double metallicity() const { return metallicity_; }
  double redshift() const { return z_; }
  const PhotoRates& photo() const { return photo_; }

 private:
  double gamma_, metallicity_, z_;
  PhotoRates photo_;
  //! The mu of the last solve (0: none yet). One object serves one
  //! particle update (or one table row) on one thread.
  mutable double mu_last_ = 0;
};

}  // namespace virial::cooling
