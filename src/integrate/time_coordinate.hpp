#pragma once
//! The integration variable of a run and its drift and kick factors between
//! two values of it (docs/physics.md §22). Newtonian runs: the time t, every
//! factor is the interval itself (the callers keep the plain leapfrog's
//! arithmetic for them). Comoving runs (Springel 2005, MNRAS
//! 364, 1105, sec. 3-4): the variable is tau = ln a, the velocity variable is
//! p = a^2 dx/dt (x comoving), and over [tau0, tau1]
//!   x += p int dt / a^2,  p += g int dt / a,  p += f_sph int dt / a^(3 (gamma_c - 1)),
//!   A += (dA/dt)_c int dt / a^2,
//! with g the comoving gravity (-grad_x phi, phi from comoving positions with
//! the mean density removed), f_sph the SPH force of comoving density,
//! pressure P_c (the equation of state on rho_c, index gamma_c: sph/eos.hpp)
//! and smoothing lengths, and (dA/dt)_c the entropy rate of the same
//! comoving quantities (its viscosity with fac_mu: sph/forces.hpp).
#include <cmath>
#include <optional>

#include "cosmology/background.hpp"

namespace virial::integrate {

//! The longest step in ln a of comoving runs when time.dt_max = 0 (GADGET-2's
//! usual MaxSizeTimestep): for the particles and for TreePM's PM step.
inline constexpr double kDefaultMaxStepLnA = 0.025;

//! Drift and kick factors of one interval of the integration variable [T].
struct StepFactors {
  double drift = 0;         //!< multiplies the velocity variable in x += v * drift
  double kick_grav = 0;     //!< multiplies the gravity acceleration in v += g * kick_grav
  double kick_hydro = 0;    //!< multiplies the SPH acceleration
  double kick_entropy = 0;  //!< multiplies dA/dt
};

class TimeCoordinate {
 public:
  //! Newtonian: the variable is the time.
  TimeCoordinate() = default;
  //! Comoving: the variable is ln a in `bg`, gas whose equation of state has
  //! the comoving index `gamma` (sph/eos.hpp: hydro.gamma for adiabatic gas, 1
  //! for isothermal).
  TimeCoordinate(const cosmology::Background& bg, double gamma) : bg_(bg), gamma_(gamma) {}

  //! True for a comoving run.
  bool comoving() const { return bg_.has_value(); }
  //! The background (comoving runs only).
  const cosmology::Background& background() const { return *bg_; }
  //! Scale factor at variable tau (1 for Newtonian runs).
  double scale_factor(double tau) const { return comoving() ? std::exp(tau) : 1.0; }
  //! The factors of [tau0, tau1] (Newtonian: tau1 - tau0 each; may be negative).
  StepFactors factors(double tau0, double tau1) const {
    if (!comoving()) return {tau1 - tau0, tau1 - tau0, tau1 - tau0, tau1 - tau0};
    const double a0 = std::exp(tau0), a1 = std::exp(tau1);
    const double drift = bg_->drift_factor(a0, a1);
    return {drift, bg_->gravity_kick_factor(a0, a1), bg_->hydro_kick_factor(a0, a1, gamma_), drift};
  }
  //! GADGET-2's fac_mu = a^(3 (gamma_c - 1) / 2) / a at tau (sph::ComovingViscosity; 1 for
  //! Newtonian runs and for gamma_c = 5/3).
  double viscosity_velocity_factor(double tau) const {
    return comoving() ? std::pow(std::exp(tau), 1.5 * (gamma_ - 1) - 1) : 1.0;
  }
  //! int dt / a^((3 gamma_c - 1) / 2) over [tau0, tau1] [T]: the time over
  //! which rates of comoving h, speeds on the comoving sound speed's scale
  //! and u (a^((3 gamma_c - 1) / 2) times the physical rates) advance a
  //! per-particle switch as the physical rates over the step (the conduction's
  //! alpha_u; the drift factor for gamma_c = 5/3). Newtonian: tau1 - tau0.
  double switch_factor(double tau0, double tau1) const {
    if (!comoving()) return tau1 - tau0;
    return bg_->integral(std::exp(tau0), std::exp(tau1), 0.5 * (3 * gamma_ - 1));
  }
  //! A step of physical (cosmic) time dt at tau in the variable: H(a) dt for comoving runs.
  double variable_step(double dt, double tau) const {
    return comoving() ? bg_->hubble(std::exp(tau)) * dt : dt;
  }
  //! The simulated time at tau: cosmic time since a = 0 for comoving runs.
  double time(double tau) const { return comoving() ? bg_->cosmic_time(std::exp(tau)) : tau; }
  //! The comoving index gamma_c of the gas's equation of state.
  double gamma() const { return gamma_; }

 private:
  std::optional<cosmology::Background> bg_;
  double gamma_ = 5.0 / 3.0;
};

}  // namespace virial::integrate
