#pragma once
//! The astronomical units star formation states its parameters and rates in.
#include "core/primordial_gas.hpp"

namespace virial::star_formation {

//! The Julian year [s] and a gigayear of them.
inline constexpr double kSecondsPerYear = 3.15576e7;
inline constexpr double kSecondsPerGyr = 1e9 * kSecondsPerYear;
//! The solar mass [g] (IAU 2015 nominal G M_sun over CODATA 2018 G).
inline constexpr double kSolarMass_cgs = 1.98841e33;

//! The density [g/cm^3] of gas with n_H hydrogen nuclei per cm^3: n_H m_p / X
//! (the inverse of hydrogen_number_density).
constexpr double density_of_hydrogen_number(double n_H) {
  return n_H * kProtonMass_cgs / kHydrogenMassFraction;
}

}  // namespace virial::star_formation
