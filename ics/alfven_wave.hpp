#pragma once
//! The circularly polarised Alfven wave (Toth 2000, J. Comput. Phys. 161,
//! 605; the SPMHD set-up of Price 2012, J. Comput. Phys. 231,
//! 759), an exact non-linear solution of ideal MHD: uniform
//! density and pressure, B = (B_par, A sin k(x - v_A t), A cos k(x - v_A t)),
//! v = -(0, B_y, B_z) / sqrt(mu_0 rho), travelling along +x at the Alfven speed
//! v_A = B_par / sqrt(mu_0 rho) with |B_perp| constant, so that the magnetic
//! pressure and the total pressure stay uniform. Code units (mu_0 = 1):
//! rho = 1, P = 0.1, B_par = 1, A = 0.1, gamma = 5/3, wavelength 1, period 1.
//! The wave runs along x of the periodic box [0, 1) x [0, w)^(Dim - 1), a
//! cubic lattice of spacing a = 1 / (spacings per wavelength), w = width a.
//! In 1D and 2D the components of v and B out of the run's dimensions are
//! the store's vel_out and b_field's (1.5D / 2.5D MHD).
#include <cstddef>
#include <cstdint>

#include "core/vec.hpp"
#include "ics/initial_conditions.hpp"

namespace virial::ics {

//! Options of the wave (defaults: `virial ic alfven-wave --help`).
struct AlfvenWaveOptions {
  //! Particles: width^(Dim - 1) per lattice layer, so n / width^(Dim - 1)
  //! (at least 4) spacings per wavelength along x (the 3D default: 32).
  std::size_t n = 2048;
  int width = 8;           //!< lattice spacings across the box (y and z; 2D: y)
  double amplitude = 0.1;  //!< A = |B_perp| (and |v_perp| sqrt(rho))
  double b_parallel = 1;   //!< B_par along x (v_A = B_par with rho = 1)
  double pressure = 0.1;   //!< P
  double gamma = 5.0 / 3.0;
  double n_ngb = 0;        //!< neighbours for the first-guess h; 0 = default_n_ngb(Dim)
  std::uint64_t seed = 1;  //!< unused: the lattice has no random part
};

//! The exact solution at (x, t): B and v (3 components).
struct AlfvenWaveState {
  Vec3 b;
  Vec3 v;
};
AlfvenWaveState alfven_wave_exact(const AlfvenWaveOptions& opt, double x, double t);

//! Lattice spacings per wavelength for `opt` in Dim dimensions.
int alfven_wave_spacings(const AlfvenWaveOptions& opt, int dim = 3);

//! The wave's ICs in Dim dimensions; IDs 1..N.
template <int Dim>
InitialConditions<Dim> alfven_wave(const AlfvenWaveOptions& opt);

}  // namespace virial::ics
