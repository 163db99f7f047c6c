//! Linear growth in a comoving run: the power spectrum of a dark-matter box
//! from `virial ic cosmo` (z = 49) grows as D(a)^2 at low k up to z = 9
//! (flat LCDM, Omega_m = 0.3; D from the integral form, docs/physics.md
//! §19.1), within 10 % (docs/physics.md §22).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <vector>

#include "ics/cosmo/fft3d.hpp"
#include "ics/cosmo/growth.hpp"
#include "io/snapshot.hpp"
#include "run_util.hpp"

namespace virial::validation {
namespace {

using ics::cosmo::Fft3d;
using ics::cosmo::Grid;

// The estimator of tests/unit/ics/test_cosmo_ic.cpp.
//! Shell-binned P(k) [(Mpc/h)^3] of the particles of type t, by CIC
//! assignment to an m^3 mesh, FFT, and division by the CIC window
//! prod sinc^2(pi m_d / m). Bins [edges[b], edges[b+1]) in units of k_f.
std::vector<double> measured_power(const ParticleStore<3>& s, ParticleType t, double box_kpc, int m,
                                   const std::vector<double>& edges) {
  Grid rho(m);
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
  Fft3d(m).forward(rho);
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

TEST(LinearGrowth, LowKPowerGrowsAsDSquared) {
  const std::string dir = fresh_dir("linear_growth");
  ASSERT_EQ(virial("ic cosmo --grid 32 --box 200 --z-start 49 --omega-m 0.3 --omega-lambda 0.7 "
                   "--h 0.7 --seed 5 -o " +
                   dir + "/ic.h5"),
            0);
  std::ofstream(dir + "/params.toml")
      << "[ic]\nfile = \"ic.h5\"\n[time]\nz_end = 9.0\n[output]\ndir = \"" << dir
      << "/out\"\n[hydro]\nenabled = false\n[gravity]\nsoftening = 300.0\n"
      << "[cosmology]\nenabled = true\nomega_m = 0.3\nomega_lambda = 0.7\nh = 0.7\n";
  ASSERT_EQ(virial("run " + dir + "/params.toml --threads 1"), 0);
  const auto s0 = io::read_particles<3>(dir + "/out/snapshot_0000.h5");
  const auto s1 = io::read_particles<3>(dir + "/out/snapshot_0001.h5");
  EXPECT_NEAR(s0.meta.time, 0.02, 1e-12);
  EXPECT_DOUBLE_EQ(s1.meta.time, 0.1);
  const std::vector<double> edges{1, 2, 3, 4};  // k_f = 2 pi / L; k_Nyquist = 16 k_f
  const double L = s0.box.size[0];
  const auto p0 = measured_power(s0.store, ParticleType::Collisionless, L, 64, edges);
  const auto p1 = measured_power(s1.store, ParticleType::Collisionless, L, 64, edges);
  ics::cosmo::Cosmology c;
  c.omega_m = 0.3, c.omega_lambda = 0.7, c.h = 0.7;
  const double expected = std::pow(
      ics::cosmo::growth_factor(c, s1.meta.time) / ics::cosmo::growth_factor(c, s0.meta.time), 2);
  for (std::size_t b = 0; b < p0.size(); ++b) {
    const double ratio = p1[b] / p0[b] / expected;
    std::printf("k in [%g, %g) k_f: P(z = 9) / P(z = 49) / (D9 / D49)^2 = %.4f\n", edges[b],
                edges[b + 1], ratio);
    EXPECT_NEAR(ratio, 1.0, 0.10);  // measured: see the print
  }
}

}  // namespace
}  // namespace virial::validation
