#pragma once
//! GADGET's cosmological units: lengths in kpc/h, masses in 1e10 Msun/h,
//! velocities in km/s (Msun = 1.989e33 g, as GADGET-2 and N-GenIC write
//! /Units). With lengths and masses per h, H0 = 100 km/s/Mpc is
//! UnitSystem::hubble_100() = 0.1 and G = 43021.9 in these units for every h.
#include "core/units.hpp"

namespace virial {

//! kpc/h, 1e10 Msun/h, km/s: what `virial ic cosmo` writes and `virial fof`
//! assumes for a file without /Units.
inline UnitSystem gadget_units() {
  return UnitSystem{3.085678e21, 1.989e43, 1e5};
}

}  // namespace virial
