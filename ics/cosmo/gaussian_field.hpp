#pragma once
//! A Gaussian random density field in a periodic box (docs/physics.md
//! §19.3): independent complex modes delta_k with <|delta_k|^2> = P(k) / V,
//! Hermitian (delta_-k = conj delta_k) so that delta(x) is real, the k = 0
//! and the Nyquist modes (any |m| = n/2, on even grids only) zero. The random numbers are drawn
//! per x-plane of k space from a generator seeded with (seed, plane), modes
//! in a fixed order inside the plane, so the field is the same for a seed
//! whatever the thread count (the idea of N-GenIC's per-column seeds;
//! Springel 2005).
#include <cstdint>

#include "ics/cosmo/fft3d.hpp"
#include "ics/cosmo/power_spectrum.hpp"

namespace virial::ics::cosmo {

//! The modes delta_k of an n^3 grid over a box of side box_mpc [Mpc/h] for
//! the spectrum p times scale^2 (scale: e.g. the growth factor D(a)/D(1)),
//! with delta(x) = sum_k delta_k exp(i k x) (Fft3d::backward).
Grid gaussian_modes(int n, double box_mpc, const PowerSpectrum& p, double scale,
                    std::uint64_t seed);

//! The seed of plane `plane` for the run seed `seed` (SplitMix64 of both).
std::uint64_t plane_seed(std::uint64_t seed, int plane);

//! Makes g Hermitian in its kz = 0 plane: the mode of every (kx, ky) that
//! comes second in (kx, ky) order is set to the conjugate of its partner
//! (-kx, -ky); the self-conjugate modes get a zero imaginary part.
void enforce_hermitian(Grid& g);

}  // namespace virial::ics::cosmo
