#pragma once
//! Physical dimensions of fields, as exponents of length, mass and time
//! (SWIFT's "U_L/U_M/U_t exponent" snapshot attributes).

namespace virial {

//! Exponents of length, mass and time of a quantity in code units.
struct Dimensions {
  double length = 0.0;
  double mass = 0.0;
  double time = 0.0;
};

//! Conversion from code units to cgs, written to a snapshot's /Units group.
//! The default is G = 1 code units with unit cgs factors (dimensionless runs).
struct UnitSystem {
  double length_in_cm = 1.0;
  double mass_in_g = 1.0;
  double velocity_in_cm_per_s = 1.0;

  //! Time unit in seconds, derived from length and velocity.
  double time_in_s() const { return length_in_cm / velocity_in_cm_per_s; }
  //! cgs value of one code unit of a quantity with the given dimensions.
  double to_cgs(const Dimensions& d) const;
};

}  // namespace virial
