#pragma once
//! The shell-binned power spectrum estimators shared by the cosmological IC
//! tests (tests/unit/ics/test_cosmo_ic.cpp) and the linear-growth validation
//! (tests/validation/linear_growth.cpp): of the particles' density (CIC) and
//! of the divergence of their displacements from a grid.
#include <cmath>
#include <complex>
#include <cstddef>
#include <vector>

#include "core/particle_store.hpp"
#include "ics/cosmo/fft3d.hpp"

namespace virial::test {

//! Shell-binned P(k) [(Mpc/h)^3] of the particles of type t, by CIC
//! assignment to an m^3 mesh, FFT, and division by the CIC window
//! prod sinc^2(pi m_d / m). Bins [edges[b], edges[b+1]) in units of k_f.
inline std::vector<double> measured_power(const ParticleStore<3>& s, ParticleType t, double box_kpc,
                                          int m, const std::vector<double>& edges) {
  ics::cosmo::Grid rho(m);
  std::size_t count = 0;
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (s.type[i] != t) continue;
    ++count;
    double u[3];
    int i0[3];
    for (int d = 0; d < 3; ++d) {
      u[d] = s.pos[i][d] / box_kpc * m;
      i0[d] = static_cast<int>(std::floor(u[d]));
      u[d] -= i0[d];
    }
    for (int c = 0; c < 8; ++c) {
      const int ix = (i0[0] + (c & 1)) % m, iy = (i0[1] + ((c >> 1) & 1)) % m,
                iz = (i0[2] + ((c >> 2) & 1)) % m;
      rho.real(ix, iy, iz) +=
          (c & 1 ? u[0] : 1 - u[0]) * (c & 2 ? u[1] : 1 - u[1]) * (c & 4 ? u[2] : 1 - u[2]);
    }
  }
  const double mean = double(count) / (double(m) * m * m);
  for (int x = 0; x < m; ++x)
    for (int y = 0; y < m; ++y)
      for (int z = 0; z < m; ++z) rho.real(x, y, z) = rho.real(x, y, z) / mean - 1.0;
  ics::cosmo::Fft3d(m).forward(rho);
  std::vector<double> sum(edges.size() - 1, 0.0), n(edges.size() - 1, 0.0);
  const double volume = std::pow(box_kpc / 1000.0, 3), norm = 1.0 / (double(m) * m * m);
  const auto sinc = [](double x) { return x == 0 ? 1.0 : std::sin(x) / x; };
  for (int kx = 0; kx < m; ++kx)
    for (int ky = 0; ky < m; ++ky)
      for (int kz = 0; kz <= m / 2; ++kz) {
        const int mx = rho.freq(kx), my = rho.freq(ky);
        const double kk = std::sqrt(double(mx) * mx + double(my) * my + double(kz) * kz);
        double w = 1;
        for (int f : {mx, my, kz}) w *= std::pow(sinc(M_PI * f / m), 2);
        for (std::size_t b = 0; b + 1 < edges.size(); ++b)
          if (kk >= edges[b] && kk < edges[b + 1]) {
            const double weight = (kz == 0 || 2 * kz == m) ? 1.0 : 2.0;  // both halves
            sum[b] += weight * volume * std::norm(rho.mode(kx, ky, kz) * norm / w);
            n[b] += weight;
          }
      }
  for (std::size_t b = 0; b < sum.size(); ++b) sum[b] /= n[b];
  return sum;
}

//! Shell-binned P(k) [(Mpc/h)^3] of the linear density delta = -div psi of
//! the particles of type t displaced from the n^3 grid points (i + 1/2) L / n
//! (in grid order, x slowest; psi = x - q by minimum image): the discrete
//! Fourier transform of psi on the grid itself, delta_k = -i k . psi_k. No
//! mass assignment, so no window and no aliased images: for Zel'dovich
//! displacements it is the P(k) of the linear field the particles carry,
//! every mode up to the grid's own (k_d in (-n/2, n/2] k_f). Bins in units
//! of k_f, as measured_power.
inline std::vector<double> lattice_power(const ParticleStore<3>& s, ParticleType t, double box_kpc,
                                         int n, const std::vector<double>& edges) {
  std::vector<ics::cosmo::Grid> psi;
  for (int d = 0; d < 3; ++d) psi.emplace_back(n);
  const double cell = box_kpc / n;
  std::size_t p = 0;
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (s.type[i] != t) continue;
    const int q[3] = {int(p / (std::size_t(n) * n)), int(p / n % n), int(p % n)};
    for (int d = 0; d < 3; ++d) {
      double dx = s.pos[i][d] - (q[d] + 0.5) * cell;
      dx -= box_kpc * std::round(dx / box_kpc);
      psi[d].real(q[0], q[1], q[2]) = dx / 1000.0;  // Mpc/h
    }
    ++p;
  }
  const ics::cosmo::Fft3d fft(n);
  for (auto& g : psi) fft.forward(g);
  const double box = box_kpc / 1000.0, volume = box * box * box;
  const double kf = 2.0 * M_PI / box, norm = 1.0 / (double(n) * n * n);
  std::vector<double> sum(edges.size() - 1, 0.0), count(edges.size() - 1, 0.0);
  for (int kx = 0; kx < n; ++kx)
    for (int ky = 0; ky < n; ++ky)
      for (int kz = 0; kz < psi[0].nzc(); ++kz) {
        const int m[3] = {psi[0].freq(kx), psi[0].freq(ky), kz};
        const double kk =
            std::sqrt(double(m[0]) * m[0] + double(m[1]) * m[1] + double(m[2]) * m[2]);
        std::complex<double> div = 0.0;
        for (int d = 0; d < 3; ++d) div += kf * m[d] * psi[d].mode(kx, ky, kz) * norm;
        for (std::size_t b = 0; b + 1 < edges.size(); ++b)
          if (kk >= edges[b] && kk < edges[b + 1]) {
            const double weight = (kz == 0 || 2 * kz == n) ? 1.0 : 2.0;  // both halves
            sum[b] += weight * volume * std::norm(div);
            count[b] += weight;
          }
      }
  for (std::size_t b = 0; b < sum.size(); ++b) sum[b] /= count[b];
  return sum;
}

}  // namespace virial::test
