#pragma once
//! Physical dimensions of fields, as exponents of length, mass and time
//! (SWIFT's "U_L/U_M/U_t exponent" snapshot attributes), and the constants
//! of a unit system (docs/physics.md §21).

namespace virial {

//! Newton's constant [cm^3 g^-1 s^-2] (CODATA 2018).
inline constexpr double kNewtonG_cgs = 6.6743e-8;
//! 100 km/s/Mpc [1/s] (Mpc = 3.085678e24 cm): H0 / h.
inline constexpr double kHubble100_cgs = 1e7 / 3.085678e24;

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
  //! True when every factor is 1 (code units, no physical scale).
  bool is_code_units() const {
    return length_in_cm == 1.0 && mass_in_g == 1.0 && velocity_in_cm_per_s == 1.0;
  }
  //! Newton's G in these units: G_cgs M / (L V^2). The same for lengths and
  //! masses in units of L/h and M/h (GADGET's cosmological units).
  double gravitational_constant() const {
    return kNewtonG_cgs * mass_in_g / (length_in_cm * velocity_in_cm_per_s * velocity_in_cm_per_s);
  }
  //! 100 km/s/Mpc in these units (1 / time unit), i.e. H0 for lengths in
  //! units of L/h: 0.1 for kpc and km/s.
  double hubble_100() const { return kHubble100_cgs * time_in_s(); }
};

}  // namespace virial
