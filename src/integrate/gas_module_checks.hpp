#pragma once
//! The prerequisites every gas-physics module with cgs rates shares (cooling,
//! star formation): physical units, three dimensions, hydro on. Each module's
//! setup calls it with its key and says why it needs them.
#include <string>

#include "core/errors.hpp"

namespace virial::integrate {

//! Throws InputError naming `key` (e.g. "cooling.enabled") when the run has no
//! physical units, is not 3D or has no hydro; `why_units` and `why_3d` end the
//! messages (what the module's rates are in), `why_hydro` says what it does
//! to the gas.
inline void require_physical_3d_gas(const std::string& key, bool has_units, int dim,
                                    bool hydro_enabled, const std::string& why_units,
                                    const std::string& why_3d, const std::string& why_hydro) {
  if (!has_units)
    throw InputError(key +
                     " = true needs physical units, and this run is in code units: give "
                     "[units] length_in_cm, mass_in_g and velocity_in_cm_per_s, or an IC file "
                     "whose /Units are physical (" +
                     why_units + ")");
  if (dim != 3)
    throw InputError(key + " = true needs a 3D IC file (this one has Dimension = " +
                     std::to_string(dim) + ")" + why_3d);
  if (!hydro_enabled)
    throw InputError(key + " = true needs hydro.enabled = true (" + why_hydro + ")");
}

}  // namespace virial::integrate
