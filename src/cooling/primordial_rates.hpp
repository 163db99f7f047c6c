#pragma once
//! Primordial gas (hydrogen mass fraction X = 0.76, helium, no metals) in
//! ionisation equilibrium, and its net radiative cooling rate: the rates of
//! Katz, Weinberg & Hernquist (1996, ApJS 105, 19; KWH96) with
//! photo-ionisation and photo-heating by a uniform UV background and inverse
//! Compton scattering off the CMB (docs/physics.md §26). Pure functions, cgs.
#include "core/primordial_gas.hpp"

namespace virial::cooling {

//! Photo-ionisation rates per atom [s^-1] and photo-heating rates per atom
//! [erg s^-1] of HI, HeI and HeII (zero: no radiation field).
struct PhotoRates {
  double gamma_HI = 0, gamma_HeI = 0, gamma_HeII = 0;
  double heat_HI = 0, heat_HeI = 0, heat_HeII = 0;
};

//! Number densities of the species over n_H (so HI + HII = 1 and
//! HeI + HeII + HeIII = kHeliumPerHydrogen); e = n_e / n_H.
struct IonisationState {
  double HI, HII, HeI, HeII, HeIII, e;
};

//! Helium atoms per hydrogen atom, y = Y / (4 X) = 0.0789 (m_He = 4 m_H, as KWH96).
inline constexpr double kHeliumPerHydrogen =
    (1.0 - kHydrogenMassFraction) / (4.0 * kHydrogenMassFraction);

//! CMB temperature today [K] (Fixsen 2009); T_CMB(z) = 2.7255 (1 + z).
inline constexpr double kCmbTemperatureToday = 2.7255;

//! Relative tolerance on n_e of the equilibrium iteration: the returned
//! state satisfies |n_e - n_e(ionisation balance at n_e)| <= this * n_e.
inline constexpr double kElectronDensityTolerance = 1e-10;

//! Ionisation equilibrium (KWH96 eqs. 33-38) at hydrogen density n_H
//! [cm^-3] and temperature T [K]: collisional ionisation and photo-ionisation
//! balance radiative and dielectronic recombination, with n_e found by
//! iteration to `kElectronDensityTolerance`. Without photo-ionisation the
//! fractions do not depend on n_H. Finite for every T > 0 (below ~1e4 K
//! the collisional rates are exact zeros) and every n_H > 0.
IonisationState ionisation_equilibrium(double n_H, double T, const PhotoRates& photo);

//! Net cooling (Lambda - Gamma) / n_H^2 [erg cm^3 s^-1] of gas in state `s`
//! at n_H [cm^-3], T [K] and `redshift`: positive when the gas cools. Lambda
//! sums collisional excitation (HI, HeII), collisional ionisation (HI, HeI,
//! HeII), radiative recombination (HII, HeII, HeIII), dielectronic
//! recombination (HeII), bremsstrahlung with its Gaunt factor and inverse
//! Compton off the CMB at T_CMB(z); Gamma the photo-heating of HI, HeI, HeII.
double net_cooling_rate(double n_H, double T, double redshift, const PhotoRates& photo,
                        const IonisationState& s);

//! The two-body part of net_cooling_rate, Lambda / n_H^2 without Compton
//! [erg cm^3 s^-1]: a function of T and the state alone.
double atomic_cooling_rate(double T, const IonisationState& s);

//! The photo-heating part of net_cooling_rate, Gamma / n_H^2 [erg cm^3 s^-1].
double photo_heating_rate(double n_H, const PhotoRates& photo, const IonisationState& s);

//! Inverse Compton cooling off the CMB per n_e [erg s^-1]:
//! 4 sigma_T a T_CMB^4 k_B (T - T_CMB) / (m_e c) at T_CMB = 2.7255 (1 + z)
//! (negative, heating, below T_CMB).
double compton_cooling_per_electron(double T, double redshift);

//! A temperature and the ionisation equilibrium at it.
struct EquilibriumGas {
  double T;  //!< [K]
  IonisationState state;
};

//! The temperature of gas of specific internal energy u [erg g^-1] at n_H
//! [cm^-3] in ionisation equilibrium: T = (gamma - 1) mu(T) m_p u / k_B with
//! mu of the equilibrium state at T, to 1e-12 relative. mu falls as T rises,
//! so there is one root between the fully ionised and the neutral limits.
//! u <= 0 gives T = 0 and the state of cold gas.
EquilibriumGas equilibrium_at_energy(double n_H, double u, double gamma, const PhotoRates& photo);

//! Mean mass per free particle in units of m_p, (n_H + 4 n_He) / (n_H +
//! n_He + n_e): 1.2195 neutral and 0.5882 fully ionised at X = 0.76
//! (core/primordial_gas.hpp's two limits).
double mean_molecular_weight(const IonisationState& s);

}  // namespace virial::cooling
