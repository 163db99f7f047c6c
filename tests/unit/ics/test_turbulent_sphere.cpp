// Turbulent sphere: the velocity field's spectrum slope and projections,
// zero net momentum, the virial ratio, thread-count independence.
#include <gtest/gtest.h>
#include <omp.h>

#include <cmath>
#include <cstdio>
#include <vector>

#include "core/errors.hpp"
#include "ics/turbulent_field.hpp"
#include "ics/turbulent_sphere.hpp"

using namespace virial;
using namespace virial::ics;

namespace {

// Least-squares slope of log sum_c |v_c,m|^2 against log |m| over the modes
// with 2 <= |m| <= n/4 of the real-space field transformed forward again
// (each mode's power is a gamma variate times the spectrum, so its log has a
// constant offset and the slope is unbiased, unlike shell means of a steep
// spectrum).
double measured_slope(int n, double p, TurbulenceMode mode) {
  auto v = turbulent_velocity_grid(n, p, mode, 7);
  const cosmo::Fft3d fft(n);
  for (auto& g : v) fft.forward(g);
  double sx = 0, sy = 0, sxx = 0, sxy = 0, k = 0;
  for (int kx = 0; kx < n; ++kx)
    for (int ky = 0; ky < n; ++ky)
      for (int kz = 1; kz < n / 2; ++kz) {  // kz > 0: each pair of modes once
        const double m = std::sqrt(double(v[0].freq(kx)) * v[0].freq(kx) +
                                   double(v[0].freq(ky)) * v[0].freq(ky) + double(kz) * kz);
        if (m < 2 || m > n / 4) continue;
        double p2 = 0;
        for (const auto& g : v) p2 += std::norm(g.mode(kx, ky, kz));
        const double x = std::log(m), y = std::log(p2);
        sx += x, sy += y, sxx += x * x, sxy += x * y, k += 1;
      }
  return (k * sxy - sx * sy) / (k * sxx - sx * sx);
}

// Unsoftened E_pot = -sum_{i<j} m_i m_j / r_ij (G = 1).
double potential_energy(const ParticleStore<3>& s) {
  const auto n = static_cast<std::ptrdiff_t>(s.size());
  double e = 0;
#pragma omp parallel for reduction(+ : e) schedule(dynamic, 64)
  for (std::ptrdiff_t i = 0; i < n; ++i)
    for (std::ptrdiff_t j = i + 1; j < n; ++j)
      e -= s.mass[i] * s.mass[j] / (s.pos[i] - s.pos[j]).norm();
  return e;
}

}  // namespace

TEST(TurbulentField, SpectrumSlope) {
  // Measured on a 64^3 grid, seed 7 (per-mode fit, 2 <= |m| <= 16): p = 4:
  // mixed -3.983, solenoidal -3.954, compressive -4.012; p = 2: -1.983. The
  // issue asks for 0.2; 0.1 still fails a field of the wrong exponent (an
  // amplitude ~ k^-p instead of k^-p/2 gives -8).
  EXPECT_NEAR(measured_slope(64, 4, TurbulenceMode::Mixed), -4, 0.1);
  EXPECT_NEAR(measured_slope(64, 4, TurbulenceMode::Solenoidal), -4, 0.1);
  EXPECT_NEAR(measured_slope(64, 4, TurbulenceMode::Compressive), -4, 0.1);
  EXPECT_NEAR(measured_slope(64, 2, TurbulenceMode::Mixed), -2, 0.1);
}

TEST(TurbulentField, Projections) {
  // Solenoidal: m . v_m = 0 to round-off; compressive: m x v_m = 0; mixed has
  // about 1/3 of its power in m . v_m (measured 0.3332 for a white field on 32^3).
  const int n = 32;
  for (auto mode :
       {TurbulenceMode::Solenoidal, TurbulenceMode::Compressive, TurbulenceMode::Mixed}) {
    const auto v = turbulent_velocity_modes(n, 0, mode, 3);  // white: many modes weigh alike
    double total = 0, longitudinal = 0, transverse = 0;
    for (int kx = 0; kx < n; ++kx)
      for (int ky = 0; ky < n; ++ky)
        for (int kz = 0; kz <= n / 2; ++kz) {
          const double m[3] = {double(v[0].freq(kx)), double(v[0].freq(ky)), double(kz)};
          const double m2 = m[0] * m[0] + m[1] * m[1] + m[2] * m[2];
          if (m2 == 0) continue;
          std::complex<double> dot = 0, a[3];
          for (int c = 0; c < 3; ++c) {
            a[c] = v[c].mode(kx, ky, kz);
            dot += m[c] * a[c];
            total += std::norm(a[c]);
          }
          longitudinal += std::norm(dot) / m2;
          transverse += std::norm(a[1] * m[2] - a[2] * m[1]) +
                        std::norm(a[2] * m[0] - a[0] * m[2]) + std::norm(a[0] * m[1] - a[1] * m[0]);
        }
    if (mode == TurbulenceMode::Solenoidal) {
      EXPECT_LT(longitudinal / total, 1e-28);
    } else if (mode == TurbulenceMode::Compressive) {
      EXPECT_LT(transverse / total, 1e-26);
    } else {
      EXPECT_NEAR(longitudinal / total, 1.0 / 3, 0.02);
    }
  }
}

TEST(TurbulentField, OddGridKeepsItsTopModes) {
  // An odd grid has no Nyquist frequency: on 33^3 the modes with |m_d| = 16
  // on some axis are real waves and carry <sum_c |v_c|^2> = |m|^-p (white
  // field, p = 0: 1). Their mean over the 3137 such modes (kz >= 0) is
  // measured 1.0152 (gamma variates of mean 1: 1 % noise; tolerance 10 %);
  // zeroing them as Nyquist modes gives 0. On 32^3 they are Nyquist modes: 0.
  for (const int n : {33, 32}) {
    const auto v = turbulent_velocity_modes(n, 0, TurbulenceMode::Mixed, 5);
    double sum = 0, count = 0;
    for (int kx = 0; kx < n; ++kx)
      for (int ky = 0; ky < n; ++ky)
        for (int kz = 0; kz <= n / 2; ++kz) {
          const int mx = v[0].freq(kx), my = v[0].freq(ky);
          if (std::abs(mx) != 16 && std::abs(my) != 16 && kz != 16) continue;
          for (const auto& g : v) sum += std::norm(g.mode(kx, ky, kz));
          count += 1;
        }
    std::printf("%d^3: mean power of the |m_d| = 16 modes %.4f (%g modes)\n", n, sum / count,
                count);
    if (n == 33) {
      EXPECT_NEAR(sum / count, 1.0, 0.1);
    } else {
      EXPECT_EQ(sum, 0.0);
    }
  }
}

TEST(TurbulentSphere, MomentumAndVirialRatio) {
  TurbulentSphereOptions o;
  o.n = 4000;
  o.grid = 32;
  o.virial_ratio = 0.7;
  const auto ic = turbulent_sphere(o);
  const auto& s = ic.store;
  Vec<3> p = Vec<3>::Zero();
  double e_kin = 0, m_tot = 0, p_scale = 0;
  for (std::size_t i = 0; i < s.size(); ++i) {
    p += s.mass[i] * s.vel[i];
    p_scale += s.mass[i] * s.vel[i].norm();
    e_kin += 0.5 * s.mass[i] * s.vel[i].squaredNorm();
    m_tot += s.mass[i];
    EXPECT_LT(s.pos[i].norm(), 1.0);
  }
  EXPECT_NEAR(m_tot, 1.0, 1e-12);
  // Net momentum: round-off of the mean's subtraction (measured 3e-17 of sum m |v|).
  EXPECT_LT(p.norm() / p_scale, 1e-13);
  // Against the measured (unsoftened) E_pot of the particles: measured 0.7059
  // (E_pot -0.5950 for N = 4032, lattice surface); bound 3 %.
  const double ratio = 2 * e_kin / std::abs(potential_energy(s));
  EXPECT_NEAR(ratio, 0.7, 0.03 * 0.7);
}

TEST(TurbulentSphere, SameForAnyThreadCount) {
  TurbulentSphereOptions o;
  o.n = 2000;
  o.grid = 32;
  o.mode = "solenoidal";
  const int before = omp_get_max_threads();
  omp_set_num_threads(1);
  const auto a = turbulent_sphere(o);
  omp_set_num_threads(2);
  const auto b = turbulent_sphere(o);
  omp_set_num_threads(before);
  ASSERT_EQ(a.store.size(), b.store.size());
  for (std::size_t i = 0; i < a.store.size(); ++i) ASSERT_EQ(a.store.vel[i], b.store.vel[i]);
  o.seed = 2;
  const auto c = turbulent_sphere(o);
  EXPECT_NE(a.store.vel[0], c.store.vel[0]);
}

TEST(TurbulentSphere, BadInput) {
  TurbulentSphereOptions o;
  o.mode = "helical";
  try {
    turbulent_sphere(o);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("--mode"), std::string::npos);
  }
  o = {};
  o.grid = 7;
  EXPECT_THROW(turbulent_sphere(o), InputError);
  o = {};
  o.radius = 0;
  EXPECT_THROW(turbulent_sphere(o), InputError);
}
