#pragma once
//! Gaussian random velocity fields for turbulent clouds (docs/physics.md
//! §23.1; e.g. Bate, Bonnell & Bromm 2003, sec. 2): the three components on
//! an n^3 periodic grid, independent complex modes with <|v_k|^2> summed over
//! the components proportional to k^-p (the 3D power spectrum; p = 4 gives
//! the energy spectrum E(k) ~ k^-2 of supersonic turbulence), the k = 0 and
//! Nyquist modes (even grids only: Grid::has_nyquist) zero, optionally
//! projected onto the divergence-free (solenoidal) or curl-free
//! (compressive) part. Random numbers are drawn per
//! component and x-plane of k space (ics/cosmo/gaussian_field.hpp), so the
//! field is the same for a seed whatever the thread count.
#include <array>
#include <cstdint>
#include <string>

#include "ics/cosmo/fft3d.hpp"

namespace virial::ics {

//! Which part of the random field is kept.
enum class TurbulenceMode {
  Mixed,        //!< no projection: on average 2/3 solenoidal, 1/3 compressive power
  Solenoidal,   //!< v_k - k (k . v_k) / k^2: div v = 0
  Compressive,  //!< k (k . v_k) / k^2: curl v = 0
};

//! The mode named `name` (mixed | solenoidal | compressive); InputError naming
//! `option` otherwise.
TurbulenceMode turbulence_mode(const std::string& name, const std::string& option);

//! The modes v_k of the three components on an n^3 grid (integer wave
//! vectors m, |m| the wave number in units of the fundamental), before the
//! transform to real space. Unnormalised: <sum_c |v_c,k|^2> = |m|^-p.
std::array<cosmo::Grid, 3> turbulent_velocity_modes(int n, double power_index, TurbulenceMode mode,
                                                    std::uint64_t seed);

//! The same field in real space (Fft3d::backward of each component).
std::array<cosmo::Grid, 3> turbulent_velocity_grid(int n, double power_index, TurbulenceMode mode,
                                                   std::uint64_t seed);

}  // namespace virial::ics
