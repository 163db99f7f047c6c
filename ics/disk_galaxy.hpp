#pragma once
//! `virial ic disk`: an isolated disc galaxy built as Springel, Di Matteo &
//! Hernquist (2005, MNRAS 361, 776, sec. 2.3) and Springel & White (1999)
//! do (docs/physics.md §13.9): a Hernquist dark halo matched to an NFW halo
//! of V200 and concentration c, an exponential stellar disc with a sech^2
//! vertical profile, an isothermal exponential gas disc in vertical
//! hydrostatic equilibrium and an optional Hernquist bulge, all in
//! equilibrium in the total potential. Physical units: kpc, Msun, km/s
//! (kDiskGalaxyUnits). GADGET's particle types: gas 0, halo 1, stellar disc
//! 2, bulge 3.
#include <array>
#include <cstddef>
#include <cstdint>

#include "core/primordial_gas.hpp"
#include "core/units.hpp"
#include "ics/initial_conditions.hpp"

namespace virial::ics {

//! Length 1 kpc, mass 1 Msun (1.989e33 g, as GADGET writes /Units), velocity
//! 1 km/s: time 0.9778 Gyr and G = 4.302e-6.
inline constexpr UnitSystem kDiskGalaxyUnits{3.085678e21, 1.989e33, 1e5};

//! Options of the disc galaxy (defaults: `virial ic disk --help`); the
//! defaults are the Milky-Way-like model of Springel, Di Matteo & Hernquist
//! (2005) with a gas fraction of 0.1.
struct DiskGalaxyOptions {
  std::size_t n = 100000;  //!< total count of the components whose count is not given
  std::uint64_t seed = 1;
  int n_halo = 0, n_disk = 0, n_gas = 0, n_bulge = 0;  //!< counts; 0: a share of n
  double v200 = 160;                                   //!< circular velocity at R200 [km/s]
  double concentration = 9;                            //!< NFW concentration c = R200 / r_s
  double hubble = 0.7;            //!< h: H0 = 0.1 h km/s/kpc sets R200 = V200 / (10 H0)
  double spin = 0.033;            //!< halo spin parameter lambda (sets R_d)
  double disk_fraction = 0.041;   //!< m_d: disc (stars + gas) mass / M200
  double bulge_fraction = 0;      //!< m_b: bulge mass / M200
  double gas_fraction = 0.1;      //!< f_gas: gas / disc mass
  double disk_spin_fraction = 0;  //!< j_d: disc / halo angular momentum; 0 = m_d
  double scale_length = 0;        //!< R_d [kpc]; 0 = from lambda (Mo, Mao & White 1998)
  double disk_height = 0.2;       //!< z0 / R_d of the stellar disc's sech^2(z / z0)
  double bulge_scale = 0.2;       //!< bulge scale radius b / R_d
  double radial_dispersion = 1;   //!< f = sigma_R^2 / sigma_z^2 of the stellar disc
  double temperature = 1e4;       //!< gas temperature [K] (isothermal)
  double mu = mean_molecular_weight(Ionisation::Neutral);  //!< mean molecular weight of the gas
  double gamma = 5.0 / 3.0;  //!< adiabatic index (u = k T / ((gamma - 1) mu m_p))
  double n_ngb = 50;         //!< neighbours for the smoothing-length estimate
  double halo_cut = 5;       //!< halo and bulge truncation radius [R200]
  double disk_cut = 10;      //!< disc truncation radius [R_d]
  double softening = 0.1;    //!< suggested softening [kpc], stored in the header
};

//! The derived structure (all in kpc, Msun, km/s).
struct DiskGalaxyStructure {
  double G = 0;                        //!< Newton's constant in kDiskGalaxyUnits
  double m200 = 0, r200 = 0;           //!< M200 = V200^3 / (10 G H0), R200 = V200 / (10 H0)
  double halo_mass = 0;                //!< Hernquist total mass (1 - m_d - m_b) M200
  double halo_scale = 0;               //!< a = (R200 / c) sqrt(2 [ln(1 + c) - c / (1 + c)])
  double star_mass = 0, gas_mass = 0;  //!< (1 - f_gas) m_d M200 and f_gas m_d M200
  double bulge_mass = 0, bulge_scale = 0;
  double scale_length = 0, scale_height = 0;  //!< R_d and z0
  double cut_radius = 0;                      //!< halo and bulge truncation [kpc]
  double disk_cut = 0;                        //!< disc truncation [kpc]
  double sound_speed2 = 0;                    //!< isothermal c_s^2 = k T / (mu m_p)
};

//! The particles and what they were made from. The store holds, in this
//! order, gas, halo, stellar disc and bulge (IDs 1..N in the same order);
//! `count[t]` is the number of GADGET type t (0 gas, 1 halo, 2 disc, 3 bulge).
struct DiskGalaxyIc {
  InitialConditions<3> ic;
  std::array<std::size_t, 4> count{};
  DiskGalaxyStructure structure;
};

//! Builds the galaxy; throws InputError naming the option for bad options.
DiskGalaxyIc disk_galaxy(const DiskGalaxyOptions& opt);

}  // namespace virial::ics
