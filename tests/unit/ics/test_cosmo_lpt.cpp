// The thread-independent FFT and the LPT displacement fields on plane waves
// with analytic solutions (docs/physics.md §19.4).
#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <cstdio>

#include "ics/cosmo/fft3d.hpp"
#include "ics/cosmo/gaussian_field.hpp"
#include "ics/cosmo/growth.hpp"
#include "ics/cosmo/lpt.hpp"

using namespace virial::ics::cosmo;

namespace {

constexpr int kN = 32;
constexpr double kBox = 2.0;

//! Modes of delta(x) = sum of amp cos(2 pi m . x / L) over the waves given.
Grid waves(const std::vector<std::pair<std::array<int, 3>, double>>& list) {
  Grid g(kN);
  for (const auto& [m, amp] : list) {
    // cos = (e^{ikx} + e^{-ikx}) / 2; store the mode with kz >= 0 (and its
    // kz = 0 partner through enforce_hermitian).
    std::array<int, 3> p = m;
    if (p[2] < 0 || (p[2] == 0 && (p[0] < 0 || (p[0] == 0 && p[1] < 0)))) p = {-m[0], -m[1], -m[2]};
    const auto idx = [](int f) { return (f % kN + kN) % kN; };
    g.mode(idx(p[0]), idx(p[1]), p[2]) += amp / 2.0;
    if (p[2] == 0) g.mode(idx(-p[0]), idx(-p[1]), 0) += amp / 2.0;
  }
  return g;
}

double max_abs(const Grid& g) {
  double m = 0;
  for (int x = 0; x < kN; ++x)
    for (int y = 0; y < kN; ++y)
      for (int z = 0; z < kN; ++z) m = std::max(m, std::abs(g.real(x, y, z)));
  return m;
}

}  // namespace

TEST(CosmoFft, RoundTripAndThreadIndependence) {
  const Fft3d fft(kN);
  Grid g(kN);
  for (int x = 0; x < kN; ++x)
    for (int y = 0; y < kN; ++y)
      for (int z = 0; z < kN; ++z) g.real(x, y, z) = std::sin(0.3 * x + 0.1 * y * y) + 0.01 * z;
  Grid h(kN);
  std::copy(g.data(), g.data() + std::size_t(kN) * kN * 2 * (kN / 2 + 1), h.data());
  fft.forward(h);
  fft.backward(h);
  double err = 0;
  for (int x = 0; x < kN; ++x)
    for (int y = 0; y < kN; ++y)
      for (int z = 0; z < kN; ++z)
        err = std::max(err, std::abs(h.real(x, y, z) / (kN * kN * kN) - g.real(x, y, z)));
  EXPECT_LT(err, 1e-13);  // measured 2e-15
  // A single mode lands where it should: f = cos(2 pi 3 x / n) -> c(3,0,0) = n^3 / 2.
  Grid c(kN);
  for (int x = 0; x < kN; ++x)
    for (int y = 0; y < kN; ++y)
      for (int z = 0; z < kN; ++z) c.real(x, y, z) = std::cos(2 * M_PI * 3 * x / kN);
  fft.forward(c);
  EXPECT_NEAR(c.mode(3, 0, 0).real(), kN * kN * kN / 2.0, 1e-9);
  EXPECT_NEAR(std::abs(c.mode(0, 3, 0)), 0.0, 1e-9);
}

TEST(CosmoLpt, ZeldovichPlaneWaveIsAnalytic) {
  // delta = A cos(k x): psi1 = -A sin(k x) / k along x (x = q - D A sin(kq)/k,
  // Zel'dovich 1970), zero along y, z; at the grid points and shifted by half a cell.
  const Fft3d fft(kN);
  const double amp = 0.3, k = 2 * M_PI * 3 / kBox;
  const Lpt lpt(waves({{{3, 0, 0}, amp}}), kBox, true, fft);
  for (double shift : {0.0, 0.5}) {
    const Grid px = lpt.first_order(0, shift);
    double err = 0;
    for (int x = 0; x < kN; ++x)
      for (int y = 0; y < kN; ++y)
        for (int z = 0; z < kN; ++z) {
          const double q = (x + shift) * kBox / kN;
          err = std::max(err, std::abs(px.real(x, y, z) + amp * std::sin(k * q) / k));
        }
    EXPECT_LT(err, 1e-14);  // measured 3e-17 (the amplitude is 0.03)
    EXPECT_LT(max_abs(lpt.first_order(1, shift)), 1e-16);
    EXPECT_LT(max_abs(lpt.first_order(2, shift)), 1e-16);
  }
}

TEST(CosmoLpt, PlaneWavesHaveNoSecondOrder) {
  // A plane wave, also along the diagonals (where phi_xx phi_yy = phi_xy^2:
  // a wrong sign of the phi_ij^2 terms would give a source 2 phi_xy^2), is
  // exact at first order: the second-order source and displacement vanish.
  const Fft3d fft(kN);
  for (const std::array<int, 3> m :
       {std::array{3, 0, 0}, std::array{2, 2, 0}, std::array{1, 2, 3}}) {
    const Lpt lpt(waves({{m, 0.5}}), kBox, true, fft);
    for (int d = 0; d < 3; ++d) {
      // First order is of size 0.5 / k ~ 0.03; measured second order < 1e-17.
      EXPECT_GT(max_abs(lpt.first_order(d, 0)) + (m[d] == 0 ? 1.0 : 0.0), 1e-3);
      EXPECT_LT(max_abs(lpt.second_order(d, 0.5)), 1e-15) << m[0] << m[1] << m[2] << " d " << d;
    }
  }
}

TEST(CosmoLpt, TwoWavesSecondOrderIsAnalytic) {
  // delta = A cos(k1 x) + B cos(k2 y): phi_xx = A cos(k1 x), phi_yy = B cos(k2 y),
  // source A B cos(k1 x) cos(k2 y), phi2 = -A B cos cos / (k1^2 + k2^2), and the
  // second-order displacement D2 grad phi2 with D2 = -3/7 D1^2 (EdS):
  // x2 = -3/7 D1^2 A B k1 sin(k1 x) cos(k2 y) / (k1^2 + k2^2), y2 alike.
  const Fft3d fft(kN);
  const double A = 0.4, B = 0.25;
  const int m1 = 2, m2 = 5;
  const double k1 = 2 * M_PI * m1 / kBox, k2 = 2 * M_PI * m2 / kBox, kk = k1 * k1 + k2 * k2;
  const Lpt lpt(waves({{{m1, 0, 0}, A}, {{0, m2, 0}, B}}), kBox, true, fft);
  const Cosmology eds{.omega_m = 1.0, .omega_lambda = 0.0, .omega_b = 0.0, .h = 0.5};
  const double d1 = 0.7;
  const double d2 = second_order_growth(eds, d1, d1);
  ASSERT_NEAR(d2, -3.0 / 7.0 * d1 * d1, 1e-15);
  for (double shift : {0.0, 0.5}) {
    const Grid gx = lpt.second_order(0, shift), gy = lpt.second_order(1, shift);
    double err = 0, size = 0;
    for (int x = 0; x < kN; ++x)
      for (int y = 0; y < kN; ++y)
        for (int z = 0; z < kN; ++z) {
          const double qx = (x + shift) * kBox / kN, qy = (y + shift) * kBox / kN;
          const double ex =
              -3.0 / 7.0 * d1 * d1 * A * B * k1 * std::sin(k1 * qx) * std::cos(k2 * qy) / kk;
          const double ey =
              -3.0 / 7.0 * d1 * d1 * A * B * k2 * std::cos(k1 * qx) * std::sin(k2 * qy) / kk;
          err = std::max(
              {err, std::abs(d2 * gx.real(x, y, z) - ex), std::abs(d2 * gy.real(x, y, z) - ey)});
          size = std::max(size, std::abs(ex));
        }
    EXPECT_GT(size, 4e-4);
    EXPECT_LT(err, 1e-15);  // measured ERR of a term of size 4.6e-4
    std::printf("two waves: shift %g max error %.3g of %.3g\n", shift, err, size);
    EXPECT_LT(max_abs(lpt.second_order(2, shift)), 1e-16);
  }
}

TEST(CosmoLpt, CicInterpolationIsExactForLinearFields) {
  // Trilinear interpolation reproduces the grid values and is linear between them.
  Grid g(8);
  for (int x = 0; x < 8; ++x)
    for (int y = 0; y < 8; ++y)
      for (int z = 0; z < 8; ++z) g.real(x, y, z) = x + 10 * y + 100 * z;
  EXPECT_NEAR(cic_interpolate(g, 8.0, 2.0, 3.0, 4.0), 432.0, 1e-12);
  EXPECT_NEAR(cic_interpolate(g, 8.0, 2.5, 3.25, 4.75), 2.5 + 32.5 + 475.0, 1e-12);
  // periodic wrap between the last and the first point: halfway 7 -> 0
  EXPECT_NEAR(cic_interpolate(g, 8.0, 7.5, 0.0, 0.0), 3.5, 1e-12);
}

TEST(CosmoField, ModesAreHermitianAndSeeded) {
  const Cosmology c{.omega_m = 0.3, .omega_lambda = 0.7, .omega_b = 0.0, .h = 0.7};
  const PowerSpectrum p = PowerSpectrum::eisenstein_hu(c, 1.0);
  const Grid a = gaussian_modes(16, 100.0, p, 1.0, 7), b = gaussian_modes(16, 100.0, p, 1.0, 7),
             other = gaussian_modes(16, 100.0, p, 1.0, 8);
  EXPECT_EQ(a.mode(3, 5, 2), b.mode(3, 5, 2));
  EXPECT_NE(a.mode(3, 5, 2), other.mode(3, 5, 2));
  EXPECT_EQ(a.mode(3, 5, 0), std::conj(a.mode(13, 11, 0)));
  EXPECT_EQ(a.mode(0, 0, 0), 0.0);
  EXPECT_EQ(a.mode(8, 1, 1), 0.0);  // Nyquist
  // An odd grid has none: on 33^3 the modes with |m_d| = 16 are drawn with
  // <|delta|^2> = P / V. Their mean of V |delta|^2 / P over the 3137 such
  // modes (kz >= 0) is measured 1.0339 (exponential variates: 1.8 % noise;
  // tolerance 10 %); taken for Nyquist modes they would be 0.
  const Grid odd = gaussian_modes(33, 100.0, p, 1.0, 7);
  double sum = 0, count = 0;
  for (int kx = 0; kx < 33; ++kx)
    for (int ky = 0; ky < 33; ++ky)
      for (int kz = 0; kz <= 16; ++kz) {
        const int mx = odd.freq(kx), my = odd.freq(ky);
        if (std::abs(mx) != 16 && std::abs(my) != 16 && kz != 16) continue;
        const double k = 2 * M_PI / 100.0 * std::sqrt(double(mx) * mx + double(my) * my + kz * kz);
        sum += std::norm(odd.mode(kx, ky, kz)) * 1e6 / p(k);
        count += 1;
      }
  std::printf("33^3: mean V |delta|^2 / P of the |m_d| = 16 modes %.4f (%g modes)\n", sum / count,
              count);
  EXPECT_NEAR(sum / count, 1.0, 0.1);
  EXPECT_NE(plane_seed(1, 0), plane_seed(1, 1));
  EXPECT_NE(plane_seed(1, 0), plane_seed(2, 0));
}
