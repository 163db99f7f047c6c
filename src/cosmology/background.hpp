#pragma once
//! The Friedmann background of a matter + curvature + Lambda universe (no
//! radiation) and the integrals of comoving leapfrog integration (Springel
//! 2005, MNRAS 364, 1105, sec. 3 and 4; docs/physics.md §22):
//!   H(a) = H0 sqrt(Omega_m a^-3 + Omega_k a^-2 + Omega_Lambda),
//!   t(a) = int_0^a da / (a H),
//!   drift  int dt / a^2,   gravity kick  int dt / a,
//!   hydro kick  int dt / a^(3 (gamma - 1)),
//! each between two scale factors, computed in ln a by Gauss-Legendre
//! quadrature on pieces of at most 1/64 in ln a (relative error < 1e-14).
#include <string>

#include "cosmology/cosmology_params.hpp"

namespace virial::cosmology {

class Background {
 public:
  //! The background of `p` with H0 = hubble0 in code units (100 h km/s/Mpc;
  //! UnitSystem::hubble_100() for lengths in units of L/h). Throws InputError
  //! when H0 <= 0.
  Background(const CosmologyParams& p, double hubble0);

  //! Checks that the universe expands from a_begin to a_end (E^2(a) > 0 on
  //! the way: a closed universe may recollapse first) and a_begin < a_end;
  //! throws InputError naming the keys.
  void check_range(double a_begin, double a_end) const;

  //! E(a) = H(a) / H0 (CosmologyParams::e_of_a).
  double e_of_a(double a) const { return p_.e_of_a(a); }
  //! H(a) [1/T].
  double hubble(double a) const { return hubble0_ * e_of_a(a); }
  //! H0 [1/T].
  double hubble0() const { return hubble0_; }
  //! Cosmic time since a = 0 [T].
  double cosmic_time(double a) const;
  //! int_{a0}^{a1} dt / a^2 [T] (the drift of comoving x with p = a^2 dx/dt).
  double drift_factor(double a0, double a1) const { return integral(a0, a1, 2.0); }
  //! int_{a0}^{a1} dt / a [T] (the kick of p by the comoving gravity).
  double gravity_kick_factor(double a0, double a1) const { return integral(a0, a1, 1.0); }
  //! int_{a0}^{a1} dt / a^(3 (gamma - 1)) [T] (the kick of p by the comoving SPH force).
  double hydro_kick_factor(double a0, double a1, double gamma) const {
    return integral(a0, a1, 3.0 * (gamma - 1.0));
  }
  //! int_{a0}^{a1} dt / a^n [T] for any n (negative when a1 < a0).
  double integral(double a0, double a1, double n) const;
  //! Critical density today 3 H0^2 / (8 pi G) [M/L^3].
  double critical_density(double G) const;
  const CosmologyParams& params() const { return p_; }

 private:
  CosmologyParams p_;
  double hubble0_;
};

}  // namespace virial::cosmology
