#include "cooling/kwh96_rates.hpp"

#include <algorithm>
#include <cmath>

namespace virial::cooling {

double free_free_gaunt_factor(double T) {
  const double d = 5.5 - std::log10(T);
  return 1.1 + 0.34 * std::exp(-d * d / 3.0);
}

RateCoefficients kwh96_rate_coefficients(double T) {
  T = T >= kMinimumRateTemperature ? T : kMinimumRateTemperature;  // also for T <= 0
  const double sqrt_T = std::sqrt(T);
  const double T3 = T / 1e3, T6 = T / 1e6;
  // The (1 + T_5^1/2)^-1 factor of every collisional term and the
  // T_3^-0.2 (1 + T_6^0.7)^-1 of the hydrogenic recombinations (KWH96 Table 1).
  const double collisional_factor = 1.0 / (1.0 + std::sqrt(T / 1e5));
  const double hydrogenic_recombination = std::pow(T3, -0.2) / (1.0 + std::pow(T6, 0.7));
  // Boltzmann factors of the thresholds [K]; std::exp underflows to 0 for
  // arguments below about -745, so cold gas gets exact zeros.
  const double boltzmann_HI_ion = std::exp(-157809.1 / T);
  const double boltzmann_HeI_ion = std::exp(-285335.4 / T);
  const double boltzmann_HeII_ion = std::exp(-631515.0 / T);
  const double boltzmann_HI_exc = std::exp(-118348.0 / T);
  const double boltzmann_HeII_exc = std::exp(-473638.0 / T);
  const double dielectronic_shape =
      std::pow(T, -1.5) * std::exp(-470000.0 / T) * (1.0 + 0.3 * std::exp(-94000.0 / T));

  RateCoefficients r;
  r.recomb_HII = 8.40e-11 / sqrt_T * hydrogenic_recombination;
  r.recomb_HeII = 1.50e-10 * std::pow(T, -0.6353);
  r.recomb_dielectronic_HeII = 1.9e-3 * dielectronic_shape;
  r.recomb_HeIII = 3.36e-10 / sqrt_T * hydrogenic_recombination;

  r.collis_ion_HI = 5.85e-11 * sqrt_T * boltzmann_HI_ion * collisional_factor;
  r.collis_ion_HeI = 2.38e-11 * sqrt_T * boltzmann_HeI_ion * collisional_factor;
  r.collis_ion_HeII = 5.68e-12 * sqrt_T * boltzmann_HeII_ion * collisional_factor;

  r.excitation_HI = 7.50e-19 * boltzmann_HI_exc * collisional_factor;
  r.excitation_HeII = 5.54e-17 * std::pow(T, -0.397) * boltzmann_HeII_exc * collisional_factor;

  r.ionisation_HI = 1.27e-21 * sqrt_T * boltzmann_HI_ion * collisional_factor;
  r.ionisation_HeI = 9.38e-22 * sqrt_T * boltzmann_HeI_ion * collisional_factor;
  r.ionisation_HeII = 4.95e-22 * sqrt_T * boltzmann_HeII_ion * collisional_factor;

  r.recombination_HII = 8.70e-27 * sqrt_T * hydrogenic_recombination;
  r.recombination_HeII = 1.55e-26 * std::pow(T, 0.3647);
  r.recombination_HeIII = 3.48e-26 * sqrt_T * hydrogenic_recombination;
  r.dielectronic_HeII = 1.24e-13 * dielectronic_shape;

  r.free_free = 1.42e-27 * free_free_gaunt_factor(T) * sqrt_T;
  return r;
}

}  // namespace virial::cooling
