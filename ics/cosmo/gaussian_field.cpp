//! Seeded Gaussian modes (docs/physics.md §19.3).
#include "ics/cosmo/gaussian_field.hpp"

#include <cmath>

#include "ics/lattice.hpp"

namespace virial::ics::cosmo {

std::uint64_t plane_seed(std::uint64_t seed, int plane) {
  // SplitMix64 (Steele, Lea & Flood 2014) of the seed, then of the plane.
  auto mix = [](std::uint64_t z) {
    z += 0x9e3779b97f4a7c15ULL;
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
    return z ^ (z >> 31);
  };
  return mix(mix(seed) ^ static_cast<std::uint64_t>(plane));
}

void enforce_hermitian(Grid& g) {
  const int n = g.n();
  for (int kx = 0; kx < n; ++kx)
    for (int ky = 0; ky < n; ++ky) {
      const int px = (n - kx) % n, py = (n - ky) % n;
      if (px == kx && py == ky) {
        g.mode(kx, ky, 0).imag(0.0);
      } else if (kx > px || (kx == px && ky > py)) {
        g.mode(kx, ky, 0) = std::conj(g.mode(px, py, 0));
      }
    }
}

Grid gaussian_modes(int n, double box_mpc, const PowerSpectrum& p, double scale,
                    std::uint64_t seed) {
  Grid g(n);
  const double pi = 3.14159265358979323846;
  const double kf = 2.0 * pi / box_mpc, volume = box_mpc * box_mpc * box_mpc;
#pragma omp parallel for schedule(static)
  for (int kx = 0; kx < n; ++kx) {
    Uniform01 uniform(plane_seed(seed, kx));
    const int mx = g.freq(kx);
    for (int ky = 0; ky < n; ++ky) {
      const int my = g.freq(ky);
      for (int kz = 0; kz < g.nzc(); ++kz) {
        // Both numbers are drawn for every mode, so the sequence is fixed.
        const double u1 = 1.0 - uniform(), u2 = uniform();  // u1 in (0, 1]
        std::complex<double> delta = 0.0;
        if (!g.has_nyquist(kx, ky, kz) && (mx != 0 || my != 0 || kz != 0)) {
          const double k = kf * std::sqrt(double(mx) * mx + double(my) * my + double(kz) * kz);
          // |delta|^2 exponential with mean P / V: Re and Im Gaussian, variance P / (2 V).
          const double amplitude = scale * std::sqrt(-std::log(u1) * p(k) / volume);
          delta = std::polar(amplitude, 2.0 * pi * u2);
        }
        g.mode(kx, ky, kz) = delta;
      }
    }
  }
  enforce_hermitian(g);
  return g;
}

}  // namespace virial::ics::cosmo
