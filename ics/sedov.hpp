#pragma once
//! Sedov-Taylor point explosion (Sedov 1959; Taylor 1950) in 3D: uniform gas
//! of density rho in the periodic box [0, L)^3 (lattice or glass), background
//! pressure P_bg (negligible, default 1e-6), and energy E added as internal
//! energy to the particles around the box centre with cubic-spline weights
//! W(|x_i - c|, h_E), h_E the support radius of N_ngb neighbours at rho (so
//! the blast starts resolved over the ~N_ngb nearest particles). Total
//! thermal energy: E + P_bg L^3 / (gamma - 1), to round-off.
#include <cstddef>
#include <cstdint>

#include "ics/initial_conditions.hpp"

namespace virial::ics {

//! Options of the Sedov problem (defaults: `virial ic sedov --help`).
struct SedovOptions {
  std::size_t n = 32768;       //!< total count; a lattice takes the nearest k^3
  double box = 1.0;            //!< box side L [L]
  double rho = 1.0;            //!< background density [M/L^3]
  double energy = 1.0;         //!< blast energy E [M L^2/T^2]
  double p_background = 1e-6;  //!< background pressure [M/(L T^2)]
  double gamma = 5.0 / 3;      //!< adiabatic index
  double n_ngb = 50;           //!< neighbours for h and the energy deposit
  bool glass = false;          //!< glass instead of lattice (exactly n particles)
  std::uint64_t seed = 1;      //!< seed of the glass
};

//! The Sedov set-up; IDs 1..N.
InitialConditions<3> sedov(const SedovOptions& opt);

}  // namespace virial::ics
