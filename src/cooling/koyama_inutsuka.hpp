#pragma once
//! The heating and cooling of the atomic interstellar medium of Koyama &
//! Inutsuka (2002, ApJ 564, L97, eqs. 4-5) with the typographical
//! corrections of Vazquez-Semadeni et al. (2007, ApJ 657, 870, sec. 2.1):
//!   rho du/dt = n_H Gamma - n_H^2 Lambda(T),  Gamma = 2e-26 erg/s,
//!   Lambda / Gamma = 1e7 exp(-1.184e5 / (T + 1000)) + 1.4e-2 sqrt(T) exp(-92 / T) cm^3,
//! per hydrogen nucleus, n_H = X rho / m_p, for neutral atomic gas (mu =
//! 1.22): docs/physics.md §27.2.
#include <cmath>
#include <string_view>

#include "cooling/cooling_params.hpp"
#include "cooling/gas_state.hpp"
#include "core/primordial_gas.hpp"

namespace virial::cooling {

class KoyamaInutsuka {
 public:
  static constexpr std::string_view name = "koyama-inutsuka";
  //! Photoelectric heating per hydrogen nucleus [erg/s].
  static constexpr double kHeating = 2e-26;

  //! Lambda(T) / Gamma [cm^3] (Vazquez-Semadeni et al. 2007, eq. 4).
  static double lambda_over_gamma(double T) {
    return 1e7 * std::exp(-1.184e5 / (T + 1000.0)) + 1.4e-2 * std::sqrt(T) * std::exp(-92.0 / T);
  }
  //! Neutral atomic H and He.
  static double mu() { return mean_molecular_weight(Ionisation::Neutral); }

  KoyamaInutsuka(const CoolingParams&, double gamma) : gamma_(gamma) {}
  //! The rates at redshift z: the same at every z.
  const KoyamaInutsuka& at(double /*redshift*/) const { return *this; }

  //! T [K] of specific energy u [erg/g].
  double temperature(double /*rho*/, double u) const {
    return temperature_of_energy(u, gamma_, mu());
  }
  //! u [erg/g] of temperature T [K].
  double energy(double /*rho*/, double T) const { return energy_of_temperature(T, gamma_, mu()); }
  //! du/dt [erg g^-1 s^-1] at density rho [g/cm^3] and u [erg/g]: > 0 heats.
  double net_heating(double rho, double u) const {
    const double n_H = hydrogen_number_density(rho);
    const double T = temperature(rho, u);
    return n_H * kHeating * (1.0 - n_H * lambda_over_gamma(T)) / rho;
  }
  //! Neutral gas: no free electrons, all hydrogen atomic.
  GasState state(double rho, double u) const { return {temperature(rho, u), mu(), 0.0, 1.0}; }

 private:
  double gamma_;
};

}  // namespace virial::cooling
