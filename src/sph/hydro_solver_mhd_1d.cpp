//! The magnetic hydro solvers (mhd::IdealMhd) of every kernel, EOS, viscosity
//! and conduction in 1D (sph/hydro_scheme.hpp), apart from the
//! non-magnetic ones so that the files compile in parallel.
#include "sph/hydro_scheme.hpp"

namespace virial::sph {

template std::unique_ptr<HydroSolver<1>> make_magnetic_hydro_solver<1>(const HydroParams&,
                                                                       const mhd::IdealMhd&);

}  // namespace virial::sph
