#pragma once
//! Linear growth of a matter + curvature + Lambda universe (no radiation;
//! E(a) of cosmology/cosmology_params.hpp; docs/physics.md §19.1), in the
//! integral form of Heath (1977, MNRAS 179, 351, eq. 10; Carroll, Press &
//! Turner 1992, ARA&A 30, 499, eq. 28): D(a) = (5 Omega_m / 2) E(a)
//! int_0^a da' / (a' E(a'))^3, which is exact for any Omega_m, Omega_Lambda
//! (flat or not) and tends to a for a -> 0. Second order (Bouchet et al.
//! 1995, A&A 296, 575, eqs. 43, 46): D2 = -3/7 D1^2 Omega_m(a)^(-1/143),
//! f2 = 2 Omega_m(a)^(6/11).
#include <cmath>

#include "cosmology/cosmology_params.hpp"

namespace virial::ics::cosmo {

//! The cosmological parameters of the ICs: the run's [cosmology] struct
//! (omega_m, omega_lambda, omega_b, h; E(a) and Omega_m(a) there). H0, G and
//! rho_crit in GADGET units come from core/gadget_units.hpp and
//! cosmology::Background.
using Cosmology = cosmology::CosmologyParams;

//! Linear growth factor D(a), normalised so that D -> a for a -> 0 (EdS: D = a).
double growth_factor(const Cosmology& c, double a);

//! Growth rate f = dln D / dln a (EdS: 1), from the derivative of the integral form.
double growth_rate(const Cosmology& c, double a);

//! Second-order growth factor D2 = -3/7 D1^2 Omega_m(a)^(-1/143) for a given D1.
inline double second_order_growth(const Cosmology& c, double a, double d1) {
  return -3.0 / 7.0 * d1 * d1 * std::pow(c.omega_m_at(a), -1.0 / 143.0);
}

//! Second-order growth rate f2 = dln D2 / dln a = 2 Omega_m(a)^(6/11).
inline double second_order_rate(const Cosmology& c, double a) {
  return 2.0 * std::pow(c.omega_m_at(a), 6.0 / 11.0);
}

//! CMB temperature today [K] (Fixsen 2009, ApJ 707, 916).
inline constexpr double kTcmb0 = 2.7255;

//! Gas temperature [K] at scale factor a, the estimate MUSIC uses (Hahn &
//! Abel 2011): coupled to the CMB, T0 / a, before thermal decoupling at
//! 1 / a_dec = 160 (Omega_b h^2 / 0.022)^(2/5), adiabatic T0 a_dec / a^2 after.
double gas_temperature(const Cosmology& c, double a);

//! Specific internal energy [(km/s)^2] of the gas at the start, at
//! temperature T [K] with adiabatic index gamma: u = k T / ((gamma - 1) mu
//! m_p) with the neutral mu = 1.22 (core/primordial_gas.hpp): after
//! recombination (z ~ 1100) and before reionisation (z < 15) the gas is
//! atomic, its residual ionisation fraction ~2e-4.
double internal_energy_of_temperature(double temperature, double gamma);

}  // namespace virial::ics::cosmo
