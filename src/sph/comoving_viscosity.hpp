#pragma once
//! The comoving terms of the viscosity (docs/physics.md §22; Springel 2005,
//! MNRAS 364, 1105, sec. 3-4, GADGET-2's fac_mu) and of its time-dependent
//! switch (docs/physics.md §6.1, following SWIFT's SPHENIX in cosmological
//! runs, Borrow et al. 2022, MNRAS 511, 2367).
//!
//! With the velocity variable p = a^2 dx/dt the pair's approach speed w =
//! (p_ij + hubble_flow x_ij) . x_ij / |x_ij| is a times the physical one, and
//! the comoving sound speed is a^(3 (gamma_c - 1) / 2) times the physical: mu
//! = velocity_factor w, with velocity_factor = a^(3 (gamma_c - 1) / 2) / a,
//! puts w on the sound speed's scale in the signal velocity, Pi_ij and the
//! Balsara switch's c / h term.
//!
//! The switch works in physical quantities: the physical velocity divergence
//! with the Hubble flow, div_x p / a^2 + Dim H, physical h = a h_c, and
//! physical speeds c_c / (a velocity_factor).
//! Newtonian runs: {0, 1, 1}, the plain equations.
namespace virial::sph {

struct ComovingViscosity {
  double hubble_flow = 0;      //!< a^2 H: the Hubble flow across a pair [1/T]
  double velocity_factor = 1;  //!< fac_mu = a^(3 (gamma_c - 1) / 2 - 1)
  double scale_factor = 1;     //!< a

  //! True for a comoving run (a Hubble flow or a != 1).
  bool comoving() const { return hubble_flow != 0 || scale_factor != 1; }
  //! The physical div v [1/T] from the divergence div_p of the velocity
  //! variable (in a comoving run: div_x p / a^2 + Dim H; else div_p itself).
  template <int Dim>
  double physical_div_v(double div_p) const {
    if (!comoving()) return div_p;
    return (div_p + Dim * hubble_flow) / (scale_factor * scale_factor);
  }
  //! The divergence on the velocity variable's scale with the Hubble flow,
  //! div_p + Dim a^2 H = a^2 times the physical div v (the switch's limiter
  //! compares it with the shear of p, which the isotropic Hubble flow lacks).
  template <int Dim>
  double div_v_with_hubble_flow(double div_p) const {
    return comoving() ? div_p + Dim * hubble_flow : div_p;
  }
  //! A comoving length [L] in physical units.
  double physical_length(double h) const { return comoving() ? scale_factor * h : h; }
  //! A speed on the comoving sound speed's scale (c_c, v_sig) in physical units.
  double physical_speed(double v) const {
    return comoving() ? v / (scale_factor * velocity_factor) : v;
  }
};

}  // namespace virial::sph
