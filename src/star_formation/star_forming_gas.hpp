#pragma once
//! What a star-formation law says of one gas particle, and the gas physics
//! it may ask for, in cgs.
#include <functional>

namespace virial::star_formation {

//! The law's verdict on gas of one density and specific energy (cgs).
struct StarFormingGas {
  //! rho_dot_* / rho [1/s]: the fraction of the gas turned into stars per
  //! unit time (0: the gas forms no stars).
  double specific_rate = 0;
  //! The effective multiphase model holds this gas: its specific energy
  //! relaxes to u_eff over relax_time, in place of the ordinary cooling.
  bool multiphase = false;
  double u_eff = 0;          //!< [erg/g]
  double relax_time = 0;     //!< [s]
  double cold_fraction = 0;  //!< x = rho_c / rho of the multiphase model
};

//! The gas physics a law may use, of physical gas in cgs: the net heating
//! rate du/dt [erg g^-1 s^-1] (< 0 cools) and the temperature [K], each of
//! density rho [g/cm^3] and specific energy u [erg/g].
struct GasRates {
  std::function<double(double rho, double u)> net_heating;
  std::function<double(double rho, double u)> temperature;
};

}  // namespace virial::star_formation
