#pragma once
//! The snapshot datasets of runs with cooling (docs/interface.md "Cooling"):
//! Temperature [K], ElectronAbundance (n_e / n_H), NeutralHydrogenAbundance
//! (n_HI / n_H) and, with metals, Metallicity, from the cooling function's
//! state of each gas particle.
#include <span>
#include <vector>

#include "cooling/cooling_solver.hpp"
#include "io/snapshot.hpp"

namespace virial::driver {

//! The datasets of gas with (comoving, at scale factor a; a = 1 otherwise)
//! densities rho and physical specific energies u, in code units.
std::vector<io::DerivedGasField> cooling_fields(const cooling::CoolingSolver& solver, double a,
                                                std::span<const double> rho,
                                                std::span<const double> u);

}  // namespace virial::driver
