#include "cooling/primordial_rates.hpp"

#include <algorithm>
#include <cmath>

#include "cooling/kwh96_rates.hpp"

namespace virial::cooling {
namespace {

//! The bracket [lo, hi] of the root of a rising function, f(lo) < 0 < f(hi),
//! narrowed by regula falsi with the Illinois modification: when the same
//! end moves twice, the value at the other end is halved, so the bracket
//! shrinks from both sides (Dowell & Jarratt 1971).
struct IllinoisBracket {
  double lo, f_lo, hi, f_hi;
  int side = 0;  //!< the end that moved last: -1 lo, +1 hi, 0 none
  void narrow(double x, double f) {
    if (f > 0) {
      hi = x, f_hi = f;
      if (side == 1) f_lo *= 0.5;
      side = 1;
    } else {
      lo = x, f_lo = f;
      if (side == -1) f_hi *= 0.5;
      side = -1;
    }
  }
};

// Physical constants of the Compton term [cgs] (CODATA 2018).
constexpr double kThomsonCrossSection = 6.6524587321e-25;  // cm^2
constexpr double kRadiationConstant = 7.565733e-15;        // erg cm^-3 K^-4
constexpr double kElectronMass = 9.1093837015e-28;         // g
constexpr double kSpeedOfLight = 2.99792458e10;            // cm s^-1

// Fewest electrons per hydrogen atom the iteration considers: keeps the
// photo-ionisation rates per electron finite (the root is far above it
// whenever a radiation field is on).
constexpr double kMinimumElectronFraction = 1e-20;
constexpr int kMaximumIterations = 200;
// Densities below this [cm^-3] are evaluated at it (n_H = 0 would divide by zero).
constexpr double kMinimumDensity = 1e-300;

// The species fractions that balance ionisation and recombination when the
// electron density is x_e n_H (KWH96 eqs. 33-37). Every photo-ionisation
// rate enters per electron (Gamma_gamma / n_e), so the balance is written
// as the ratios p = n_HeII / n_HeI and q = n_HeIII / n_HeII, which stay
// finite where the collisional rates underflow.
IonisationState balance_at(double x_e, double n_H, const RateCoefficients& r,
                           const PhotoRates& photo) {
  const double n_e = std::max(x_e, kMinimumElectronFraction) * n_H;
  IonisationState s{};
  const double ionise_HI = r.collis_ion_HI + photo.gamma_HI / n_e;
  // Each fraction from its own ratio: 1 - HI would lose HII below 1e-16.
  s.HI = r.recomb_HII / (r.recomb_HII + ionise_HI);
  s.HII = ionise_HI / (r.recomb_HII + ionise_HI);

  const double ionise_HeI = r.collis_ion_HeI + photo.gamma_HeI / n_e;
  const double ionise_HeII = r.collis_ion_HeII + photo.gamma_HeII / n_e;
  const double p = ionise_HeI / (r.recomb_HeII + r.recomb_dielectronic_HeII);
  const double q = ionise_HeII / r.recomb_HeIII;
  const double he_neutral = kHeliumPerHydrogen / (1.0 + p + p * q);
  s.HeI = he_neutral;
  s.HeII = he_neutral * p;
  s.HeIII = he_neutral * p * q;
  s.e = s.HII + s.HeII + 2.0 * s.HeIII;
  return s;
}

bool has_photo_ionisation(const PhotoRates& photo) {
  return photo.gamma_HI > 0 || photo.gamma_HeI > 0 || photo.gamma_HeII > 0;
}

}  // namespace

IonisationState ionisation_equilibrium(double n_H, double T, const PhotoRates& photo) {
  const RateCoefficients r = kwh96_rate_coefficients(T);
  const double x_max = 1.0 + 2.0 * kHeliumPerHydrogen;
  n_H = std::max(n_H, kMinimumDensity);
  // Collisional ionisation and recombination both scale with n_e: the
  // fractions follow from T alone, in one evaluation.
  if (!has_photo_ionisation(photo)) return balance_at(x_max, n_H, r, photo);

  // The electrons the balance returns, g(x_e), fall as x_e grows, so
  // h(x_e) = x_e - g(x_e) rises through one root in [g(x_max), x_max].
  // Regula falsi with the Illinois modification keeps it bracketed.
  auto excess = [&](double x, IonisationState& s) {
    s = balance_at(x, n_H, r, photo);
    return x - s.e;
  };
  IonisationState s_lo{}, s_hi{}, s{};
  double hi = x_max;
  double f_hi = excess(hi, s_hi);
  if (f_hi <= 0) return s_hi;
  double lo = std::max(s_hi.e, kMinimumElectronFraction);
  double f_lo = excess(lo, s_lo);
  if (f_lo >= 0) return s_lo;
  IllinoisBracket b{lo, f_lo, hi, f_hi};
  s = s_lo;
  for (int it = 0; it < kMaximumIterations; ++it) {
    // The secant point in log x_e: the root can sit decades below x_max.
    const double log_lo = std::log(b.lo), log_hi = std::log(b.hi);
    const double x = std::exp(log_lo - b.f_lo * (log_hi - log_lo) / (b.f_hi - b.f_lo));
    const double f = excess(x, s);
    if (std::abs(f) <= kElectronDensityTolerance * x) return s;
    b.narrow(x, f);
    if (b.hi - b.lo <= kElectronDensityTolerance * b.lo) return s;
  }
  return s;
}

EquilibriumGas equilibrium_at_energy(double n_H, double u, double gamma, const PhotoRates& photo) {
  // T = c mu(T); the ionised and neutral limits of mu bracket the root of
  // h(log T) = log T - log(c mu(T)), which rises with T.
  const double c = (gamma - 1.0) * kProtonMass_cgs * u / kBoltzmann_cgs;
  if (!(c > 0)) return {0.0, ionisation_equilibrium(n_H, 0.0, photo)};
  auto excess = [&](double log_T, EquilibriumGas& g) {
    g.T = std::exp(log_T);
    g.state = ionisation_equilibrium(n_H, g.T, photo);
    return log_T - std::log(c * mean_molecular_weight(g.state));
  };
  const double mu_ionised = virial::mean_molecular_weight(Ionisation::FullyIonised);
  const double mu_neutral = virial::mean_molecular_weight(Ionisation::Neutral);
  EquilibriumGas g_lo{}, g_hi{}, g{};
  double lo = std::log(c * mu_ionised) - 1e-9, hi = std::log(c * mu_neutral) + 1e-9;
  double f_lo = excess(lo, g_lo), f_hi = excess(hi, g_hi);
  if (f_lo >= 0) return g_lo;
  if (f_hi <= 0) return g_hi;
  IllinoisBracket b{lo, f_lo, hi, f_hi};
  for (int it = 0; it < kMaximumIterations; ++it) {
    const double x = b.lo - b.f_lo * (b.hi - b.lo) / (b.f_hi - b.f_lo);
    const double f = excess(x, g);
    if (std::abs(f) <= 1e-12 || b.hi - b.lo <= 1e-12) return g;
    b.narrow(x, f);
  }
  return g;
}

double compton_cooling_per_electron(double T, double redshift) {
  const double T_cmb = kCmbTemperatureToday * (1.0 + redshift);
  const double T_cmb4 = T_cmb * T_cmb * T_cmb * T_cmb;
  return 4.0 * kThomsonCrossSection * kRadiationConstant * T_cmb4 * kBoltzmann_cgs * (T - T_cmb) /
         (kElectronMass * kSpeedOfLight);
}

double atomic_cooling_rate(double T, const IonisationState& s) {
  const RateCoefficients r = kwh96_rate_coefficients(T);
  const double per_electron =
      r.excitation_HI * s.HI + r.excitation_HeII * s.HeII + r.ionisation_HI * s.HI +
      r.ionisation_HeI * s.HeI + r.ionisation_HeII * s.HeII + r.recombination_HII * s.HII +
      (r.recombination_HeII + r.dielectronic_HeII) * s.HeII + r.recombination_HeIII * s.HeIII +
      r.free_free * (s.HII + s.HeII + 4.0 * s.HeIII);
  return s.e * per_electron;
}

double photo_heating_rate(double n_H, const PhotoRates& photo, const IonisationState& s) {
  n_H = std::max(n_H, kMinimumDensity);
  return (s.HI * photo.heat_HI + s.HeI * photo.heat_HeI + s.HeII * photo.heat_HeII) / n_H;
}

double net_cooling_rate(double n_H, double T, double redshift, const PhotoRates& photo,
                        const IonisationState& s) {
  n_H = std::max(n_H, kMinimumDensity);
  const double lambda =
      atomic_cooling_rate(T, s) + s.e * compton_cooling_per_electron(T, redshift) / n_H;
  return lambda - photo_heating_rate(n_H, photo, s);
}

double mean_molecular_weight(const IonisationState& s) {
  const double hydrogen = s.HI + s.HII, helium = s.HeI + s.HeII + s.HeIII;
  return (hydrogen + 4.0 * helium) / (hydrogen + helium + s.e);
}

}  // namespace virial::cooling
