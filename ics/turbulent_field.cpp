//! Gaussian random velocity fields (ics/turbulent_field.hpp; docs/physics.md §23.1).
#include "ics/turbulent_field.hpp"

#include <cmath>
#include <complex>
#include <numbers>

#include "core/errors.hpp"
#include "ics/cosmo/gaussian_field.hpp"
#include "ics/lattice.hpp"

namespace virial::ics {

TurbulenceMode turbulence_mode(const std::string& name, const std::string& option) {
  if (name == "mixed") return TurbulenceMode::Mixed;
  if (name == "solenoidal") return TurbulenceMode::Solenoidal;
  if (name == "compressive") return TurbulenceMode::Compressive;
  throw InputError(option + " '" + name +
                   "' is not allowed (allowed: mixed, solenoidal, compressive)");
}

std::array<cosmo::Grid, 3> turbulent_velocity_modes(int n, double power_index, TurbulenceMode mode,
                                                    std::uint64_t seed) {
  std::array<cosmo::Grid, 3> v{cosmo::Grid(n), cosmo::Grid(n), cosmo::Grid(n)};
  for (int c = 0; c < 3; ++c) {
    cosmo::Grid& g = v[c];
#pragma omp parallel for schedule(static)
    for (int kx = 0; kx < n; ++kx) {
      Uniform01 uniform(cosmo::plane_seed(seed, c * n + kx));
      const int mx = g.freq(kx);
      for (int ky = 0; ky < n; ++ky) {
        const int my = g.freq(ky);
        for (int kz = 0; kz < g.nzc(); ++kz) {
          // Both numbers are drawn for every mode, so the sequence is fixed.
          const double u1 = 1.0 - uniform(), u2 = uniform();
          std::complex<double> a = 0.0;
          if (!g.has_nyquist(kx, ky, kz) && (mx != 0 || my != 0 || kz != 0)) {
            const double m2 = double(mx) * mx + double(my) * my + double(kz) * kz;
            // Each component gets a third of |m|^-p; |a|^2 exponential (Gaussian Re, Im).
            const double power = std::pow(m2, -0.5 * power_index) / 3.0;
            a = std::polar(std::sqrt(-std::log(u1) * power), 2.0 * std::numbers::pi * u2);
          }
          g.mode(kx, ky, kz) = a;
        }
      }
    }
    cosmo::enforce_hermitian(g);
  }
  if (mode == TurbulenceMode::Mixed) return v;
    // The projections are real and even in m, so they keep the modes Hermitian.
    // Each keeps a fraction of the power independent of |m| (2/3 or 1/3 on average).
#pragma omp parallel for schedule(static)
  for (int kx = 0; kx < n; ++kx)
    for (int ky = 0; ky < n; ++ky)
      for (int kz = 0; kz < v[0].nzc(); ++kz) {
        const double m[3] = {double(v[0].freq(kx)), double(v[0].freq(ky)), double(kz)};
        const double m2 = m[0] * m[0] + m[1] * m[1] + m[2] * m[2];
        if (m2 == 0) continue;
        std::complex<double> dot = 0.0;
        for (int c = 0; c < 3; ++c) dot += m[c] * v[c].mode(kx, ky, kz);
        for (int c = 0; c < 3; ++c) {
          const std::complex<double> longitudinal = m[c] * dot / m2;
          auto& a = v[c].mode(kx, ky, kz);
          a = mode == TurbulenceMode::Solenoidal ? a - longitudinal : longitudinal;
        }
      }
  return v;
}

std::array<cosmo::Grid, 3> turbulent_velocity_grid(int n, double power_index, TurbulenceMode mode,
                                                   std::uint64_t seed) {
  auto v = turbulent_velocity_modes(n, power_index, mode, seed);
  const cosmo::Fft3d fft(n);
  for (auto& g : v) fft.backward(g);
  return v;
}

}  // namespace virial::ics
