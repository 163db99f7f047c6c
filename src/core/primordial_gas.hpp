#pragma once
//! Primordial gas (hydrogen and helium, no metals): the Boltzmann constant,
//! the proton mass, the mean molecular weight of the gas in a given
//! ionisation state and the conversion between specific internal energy and
//! temperature of an ideal gas, u = k_B T / ((gamma - 1) mu m_p)
//! (docs/physics.md §21). Each caller chooses the ionisation state it
//! means and says why.
#include "core/units.hpp"

namespace virial {

//! Boltzmann constant [erg/K] (exact since the 2019 SI).
inline constexpr double kBoltzmann_cgs = 1.380649e-16;
//! Proton mass [g] (CODATA 2018).
inline constexpr double kProtonMass_cgs = 1.67262192e-24;
//! Primordial hydrogen mass fraction X (helium Y = 1 - X = 0.24; the
//! big-bang nucleosynthesis value GADGET and SWIFT use).
inline constexpr double kHydrogenMassFraction = 0.76;

//! Ionisation state of hydrogen and helium.
enum class Ionisation {
  Neutral,       //!< atoms: mu = 1 / (X + Y / 4)
  FullyIonised,  //!< H+, He++ and their electrons: mu = 1 / (2 X + 3 Y / 4) = 4 / (3 + 5 X)
};

//! Mean mass per free particle in units of m_p: 1.2195 (neutral) or 0.5882
//! (fully ionised) for X = 0.76.
constexpr double mean_molecular_weight(Ionisation state, double x = kHydrogenMassFraction) {
  const double y = 1.0 - x;
  return state == Ionisation::Neutral ? 1.0 / (x + y / 4.0) : 1.0 / (2.0 * x + 3.0 * y / 4.0);
}

//! Temperature [K] of an ideal gas of specific internal energy u [erg/g]:
//! T = (gamma - 1) mu m_p u / k_B.
constexpr double temperature_of_energy(double u, double gamma, double mu) {
  return (gamma - 1.0) * mu * kProtonMass_cgs * u / kBoltzmann_cgs;
}
//! Its inverse: u [erg/g] of temperature T [K].
constexpr double energy_of_temperature(double T, double gamma, double mu) {
  return kBoltzmann_cgs * T / ((gamma - 1.0) * mu * kProtonMass_cgs);
}
//! Hydrogen nuclei per cm^3 of gas of density rho [g/cm^3]: n_H = X rho / m_p
//! (m_H taken as m_p, as GADGET and SWIFT do).
constexpr double hydrogen_number_density(double rho, double x = kHydrogenMassFraction) {
  return x * rho / kProtonMass_cgs;
}

//! Temperature [K] of one code unit of specific internal energy,
//! (gamma - 1) mu m_p V^2 / k_B with V the velocity unit of `units` [cm/s].
inline double kelvin_per_specific_energy(const UnitSystem& units, double gamma, double mu) {
  const double v = units.velocity_in_cm_per_s;
  return (gamma - 1.0) * mu * kProtonMass_cgs * v * v / kBoltzmann_cgs;
}

}  // namespace virial
