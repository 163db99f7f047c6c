#pragma once
//! Uniform gas at rest in a periodic box: a cubic lattice or a relaxed glass.
#include <cstddef>
#include <cstdint>

#include "ics/initial_conditions.hpp"

namespace virial::ics {

//! Options of the uniform problem (defaults: `virial ic uniform --help`).
struct UniformOptions {
  std::size_t n = 4096;    //!< total count; a lattice takes the nearest k^Dim
  double box = 1.0;        //!< box side [L]
  double rho = 1.0;        //!< density [M/L^Dim]
  double u = 1.0;          //!< specific internal energy [L^2/T^2]
  double gamma = 5.0 / 3;  //!< adiabatic index (for the entropy field)
  double n_ngb = 0;        //!< neighbours for h and the glass check; 0 = default_n_ngb(Dim)
  bool glass = false;      //!< glass instead of lattice (exactly n particles)
  std::uint64_t seed = 1;  //!< seed of the glass's random start
};

//! Uniform periodic gas, equal masses rho L^Dim / N, IDs 1..N, v = 0.
template <int Dim>
InitialConditions<Dim> uniform(const UniformOptions& opt);

//! Rejects non-positive sizes, densities, energies, n_ngb < 0, gamma <= 1.
void validate(const UniformOptions& opt);

}  // namespace virial::ics
