#pragma once
//! The physics the sink tests share (docs/physics.md §24): G, the gravity
//! softening (the tree's spline of gravity/softening.hpp, so that a sink and
//! its gas are bound in the potential that moves them), the source of the
//! gas's thermal energy and the SPH kernel's gradient (the creation test's
//! div a). Filled once per pass by integrate/sink_hooks.cpp from the
//! Simulation's solvers.
#include "gravity/softening.hpp"

namespace virial::sinks {

//! Where the thermal energy of a member comes from.
enum class ThermalEnergy {
  //! u, evolved with the entropy (adiabatic gas).
  Evolved,
  //! 3/2 P / rho: the thermal energy of gas at the temperature kT / (mu m_H) =
  //! P / rho with three degrees of freedom. For isothermal and barotropic gas
  //! the store's u = P / ((gamma - 1) rho) is a bookkeeping value of the
  //! high-density gamma (sph/eos.hpp), 5/3 too large for gamma = 1.4; BBP95's
  //! alpha <= 1/2 is the Jeans criterion with E_therm = 3/2 M c_s^2 (a
  //! uniform sphere has alpha = 5 R c_s^2 / (2 G M)); Phantom's creation
  //! test uses 3/2 P / rho for isothermal gas too.
  FromPressure
};

//! dW/dr(r, h) of the run's SPH kernel, support radius h [1/L^4].
using KernelGradient = double (*)(double r, double h);

struct Physics {
  double G = 1;
  //! Plummer-equivalent softening eps; the spline reaches h_s = 2.8 eps.
  double softening = 0;
  ThermalEnergy thermal = ThermalEnergy::Evolved;
  //! The hydro kernel's gradient (HydroSolver::kernel_gradient); required by
  //! the creation test (sinks/creation.hpp), not by accretion.
  KernelGradient kernel_gradient = nullptr;

  //! Spline support radius h_s = 2.8 eps.
  double spline_radius() const { return gravity::spline_radius(softening); }
  //! The pair potential per G m_a m_b at distance r: w(r / h_s) / h_s, which
  //! is -1 / r beyond h_s (gravity/softening.hpp).
  double pair_potential(double r) const { return gravity::softened_potential(r, spline_radius()); }
  //! Squared specific angular momentum of a circular orbit of radius r about
  //! mass M in that potential: v_c^2 r^2 = G M g(r) r^4, G M r beyond h_s.
  double circular_j2(double M, double r) const {
    return G * M * gravity::softened_force_factor(r, spline_radius()) * r * r * r * r;
  }
};

}  // namespace virial::sinks
