//! The hydro solvers of every kernel, EOS and viscosity in 1D (sph/hydro_scheme.hpp);
//! one file per dimension so that the three compile in parallel.
#include "sph/hydro_scheme.hpp"

namespace virial::sph {

template class HydroSolver<1>;
template std::unique_ptr<HydroSolver<1>> make_hydro_solver<1>(const HydroParams&);

}  // namespace virial::sph
