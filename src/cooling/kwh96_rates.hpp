#pragma once
//! The two-body rate coefficients of primordial gas (H, He and their ions)
//! at one temperature: Katz, Weinberg & Hernquist (1996, ApJS 105, 19),
//! Table 1 (docs/physics.md §26.1). Pure functions of T, cgs units.
namespace virial::cooling {

//! Recombination and collisional-ionisation rate coefficients [cm^3 s^-1]
//! and cooling coefficients [erg cm^3 s^-1] at temperature T; each cooling
//! coefficient multiplies n_e n_X of the species it names.
struct RateCoefficients {
  // Radiative recombination (alpha) and dielectronic recombination of He+.
  double recomb_HII = 0, recomb_HeII = 0, recomb_dielectronic_HeII = 0, recomb_HeIII = 0;
  // Collisional ionisation by electrons.
  double collis_ion_HI = 0, collis_ion_HeI = 0, collis_ion_HeII = 0;
  // Cooling: collisional excitation of HI and HeII (n_e n_HI, n_e n_HeII).
  double excitation_HI = 0, excitation_HeII = 0;
  // Cooling: collisional ionisation (n_e n_HI, n_e n_HeI, n_e n_HeII).
  double ionisation_HI = 0, ionisation_HeI = 0, ionisation_HeII = 0;
  // Cooling: radiative recombination onto HII, HeII, HeIII and dielectronic
  // recombination of HeII (n_e n_HII, n_e n_HeII, n_e n_HeIII, n_e n_HeII).
  double recombination_HII = 0, recombination_HeII = 0, recombination_HeIII = 0;
  double dielectronic_HeII = 0;
  // Cooling: bremsstrahlung per n_e (n_HII + n_HeII + 4 n_HeIII), Gaunt factor included.
  double free_free = 0;
};

//! The Gaunt factor of KWH96's bremsstrahlung, 1.1 + 0.34 exp(-(5.5 - log10 T)^2 / 3).
double free_free_gaunt_factor(double T);

//! Table 1 of KWH96 at temperature T [K]. T is clamped to at least
//! `kMinimumRateTemperature`; below ~1e4 K the collisional terms underflow
//! to exact zeros (exp of a large negative argument), never NaN.
RateCoefficients kwh96_rate_coefficients(double T);

//! Lowest temperature at which the coefficients are evaluated [K]; the
//! recombination coefficients grow as T^-0.7 below it, the collisional ones
//! are zero there.
inline constexpr double kMinimumRateTemperature = 1.0;

}  // namespace virial::cooling
