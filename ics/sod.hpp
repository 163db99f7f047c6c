#pragma once
//! Sod (1978, J. Comput. Phys. 27, 1) shock tube, gamma 1.4, left (rho, P) =
//! (1, 1), right (0.125, 0.1), at rest, with equal particle masses, in a
//! periodic tube of length 2 along x:
//!   x in [0, 1): left state; x in [1, 2): right state.
//! The main interface is x = 1 (the standard problem's x0 = 0.5 after shifting
//! x by -0.5); the wrapped interface at x = 0 = 2 is 1 away, beyond the reach
//! of both waves until t = 0.2 (rarefaction head c_L = 1.183, shock 1.752).
//! 1D: two lattices with spacing a and 8a. 3D: tube [0,2) x [0,w)^2, lattices
//! with spacing a and 2a, w = 2 k a (both tile the tube periodically), or two
//! periodic glasses with the same counts (--glass).
#include <cstddef>
#include <cstdint>

#include "ics/initial_conditions.hpp"

namespace virial::ics {

//! Options of the Sod problem (defaults: `virial ic sod --help`).
struct SodOptions {
  std::size_t n = 20000;  //!< total count; the nearest the layout allows is used
  double gamma = 1.4;     //!< adiabatic index (u = P / ((gamma - 1) rho))
  double width =
      0.1;  //!< 3D: target tube width w [L] (adjusted to the lattices, >= 5 right spacings)
  double n_ngb = 0;        //!< neighbours for h (and the glass check); 0 = default_n_ngb(Dim)
  bool glass = false;      //!< 3D: glasses instead of lattices
  std::uint64_t seed = 1;  //!< seed of the glasses
};

//! The two states (left, right): densities [M/L^Dim] and pressures.
inline constexpr double kSodRhoLeft = 1.0, kSodPLeft = 1.0;
inline constexpr double kSodRhoRight = 0.125, kSodPRight = 0.1;

//! Sod tube for Dim = 1 or 3 (Dim = 2 throws InputError: the density ratio 8
//! is not a square); IDs 1..N, left particles first.
template <int Dim>
InitialConditions<Dim> sod(const SodOptions& opt);

}  // namespace virial::ics
