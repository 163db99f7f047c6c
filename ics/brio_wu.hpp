#pragma once
//! Brio & Wu (1988, J. Comput. Phys. 75, 400) MHD shock tube in code units
//! (mu_0 = 1, P_mag = |B|^2 / 2): gamma = 2, at rest, B_x = 0.75 everywhere,
//!   left  (rho, P, B_y) = (1, 1, 1),
//!   right (rho, P, B_y) = (0.125, 0.1, -1),
//! in the periodic tube of the Sod problem (ics/two_state_tube.hpp): length
//! 2 along x, left state in [0, 1), right in [1, 2), equal particle masses.
//! B_y changes sign at both interfaces, x = 1 and the wrapped x = 0 = 2: the
//! field is periodic (B_y = +1 on one side of each, -1 on the other), so the
//! tube carries two mirror-image Riemann problems. Their fast waves meet
//! half-way, at x = 1.5 after t = 0.5 / 3.68 = 0.136 (fast speed of the
//! right state along x) and at x = 0.5 after 0.5 / 1.79 = 0.28 (left state):
//! compare with the standard solution at its time t = 0.1 (x0 = 0.5 of the
//! unit domain is x = 1 here, after x + 0.5).
//! 1D (1.5D MHD: B_y and v_y out of the line) or 3D; 2D lattices cannot
//! make the density ratio 8 with equal masses (two_state_tube refuses it).
#include <cstddef>
#include <cstdint>

#include "ics/initial_conditions.hpp"

namespace virial::ics {

//! Options of the Brio-Wu problem (defaults: `virial ic brio-wu --help`).
struct BrioWuOptions {
  // 25 137 particles in a tube 0.123 wide: the light gas's h (quintic
  // spline, 110 neighbours) stays below half the width (Sod's 0.1 caps it).
  std::size_t n = 25000;   //!< total count; the nearest the layout allows is used
  double gamma = 2;        //!< adiabatic index (u = P / ((gamma - 1) rho))
  double width = 0.125;    //!< target tube width w [L] (adjusted to the lattices; 3D)
  double n_ngb = 0;        //!< neighbours for h; 0 = default_n_ngb(Dim)
  bool glass = false;      //!< glasses instead of lattices
  std::uint64_t seed = 1;  //!< seed of the glasses
};

//! The states of Brio & Wu (1988), code units (mu_0 = 1).
inline constexpr double kBrioWuRhoLeft = 1.0, kBrioWuPLeft = 1.0, kBrioWuByLeft = 1.0;
inline constexpr double kBrioWuRhoRight = 0.125, kBrioWuPRight = 0.1, kBrioWuByRight = -1.0;
inline constexpr double kBrioWuBx = 0.75;

//! The Brio-Wu tube (store holds FieldGroup::Magnetic, B = (0.75, B_y, 0),
//! and in 1D OutOfPlane, at rest); IDs 1..N, left particles first.
template <int Dim>
InitialConditions<Dim> brio_wu(const BrioWuOptions& opt);

}  // namespace virial::ics
