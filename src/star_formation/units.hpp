#pragma once
//! The astronomical units star formation states its parameters and rates in.
#include "core/astronomical_units.hpp"
#include "core/primordial_gas.hpp"

namespace virial::star_formation {

//! The density [g/cm^3] of gas with n_H hydrogen nuclei per cm^3: n_H m_p / X
//! (the inverse of hydrogen_number_density).
constexpr double density_of_hydrogen_number(double n_H) {
  return n_H * kProtonMass_cgs / kHydrogenMassFraction;
}

}  // namespace virial::star_formation
