#pragma once
//! The result of every initial-condition generator, and the gas-field functions
//! they share. Conventions (docs/physics.md §13): h is the kernel support
//! radius, set from the intended density by c_D h^D rho = N_ngb m (c_D =
//! sph::kVolumeFactor, docs/physics.md §3); the entropic function
//! is A = (gamma - 1) u / rho^(gamma - 1) (GADGET-2, Springel 2005 eq. 3).
#include <cmath>
#include <cstddef>
#include <string>

#include "core/box.hpp"
#include "core/particle_store.hpp"
#include "sph/eos.hpp"
#include "sph/kernels.hpp"

namespace virial::ics {

//! Particles, domain and a suggested softening for one problem.
template <int Dim>
struct InitialConditions {
  ParticleStore<Dim> store;  //!< the particles (gas fields filled for gas)
  Box<Dim> box;              //!< open or periodic domain of the problem
  double softening = 0;      //!< suggested Plummer-equivalent softening [L]; 0 = none
  double gamma = 5.0 / 3.0;  //!< adiabatic index the gas fields were made with
  std::string description;   //!< one line: problem, N, layout, parameters
};

//! Kernel support radius h [L] with N_ngb neighbours of mass m at density rho:
//! c_D h^D rho = N_ngb m.
template <int Dim>
double support_radius(double mass, double rho, double n_ngb) {
  return std::pow(n_ngb * mass / (sph::kVolumeFactor<Dim> * rho), 1.0 / Dim);
}

//! Entropic function A = (gamma - 1) u / rho^(gamma - 1): the SPH module's one.
using sph::entropy_from_u;

//! Sets h (support radius for n_ngb), entropy and pressure (gamma - 1) rho u
//! of every gas particle from its mass, intended density rho and specific
//! energy u, already filled in.
template <int Dim>
void finish_gas_fields(ParticleStore<Dim>& s, double gamma, double n_ngb) {
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (s.type[i] != ParticleType::Gas) continue;
    s.h[i] = support_radius<Dim>(s.mass[i], s.rho[i], n_ngb);
    s.entropy[i] = entropy_from_u(s.u[i], s.rho[i], gamma);
    s.pressure[i] = (gamma - 1.0) * s.rho[i] * s.u[i];
  }
}

//! A store of n gas particles at rest with IDs 1..n (positions, masses, u, rho
//! still to be filled).
template <int Dim>
ParticleStore<Dim> make_gas_store(std::size_t n) {
  ParticleStore<Dim> s;
  s.resize(n, true);
  for (std::size_t i = 0; i < n; ++i) {
    s.vel[i].setZero();
    s.acc[i].setZero();
    s.acc_grav[i].setZero();
    s.id[i] = i + 1;
    s.type[i] = ParticleType::Gas;
  }
  return s;
}

//! The initial conditions of n gas particles at rest in an open box (the
//! isolated clouds and spheres: evrard, boss-bodenheimer, turbulent-sphere),
//! with the suggested softening and adiabatic index; positions, masses, u
//! and rho still to be filled.
template <int Dim>
InitialConditions<Dim> open_gas_ic(std::size_t n, double softening, double gamma) {
  InitialConditions<Dim> ic;
  ic.box = Box<Dim>::open();
  ic.softening = softening;
  ic.gamma = gamma;
  ic.store = make_gas_store<Dim>(n);
  return ic;
}

}  // namespace virial::ics
