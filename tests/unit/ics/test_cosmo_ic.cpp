// `ics::cosmo::cosmo`: the measured power spectrum of the particles, masses,
// velocities, the gas, reproducibility for any thread count (docs/physics.md §19).
#include <gtest/gtest.h>
#include <omp.h>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <set>

#include "../../power_estimator.hpp"
#include "core/errors.hpp"
#include "ics/cosmo/cosmo_ic.hpp"
#include "ics/cosmo/fft3d.hpp"
#include "ics/cosmo/gaussian_field.hpp"
#include "ics/cosmo/lpt.hpp"
#include "ics/cosmo/power_spectrum.hpp"

using namespace virial;
using namespace virial::ics::cosmo;

namespace {

using virial::test::lattice_power;
using virial::test::measured_power;

//! H0 = 100 km/s/Mpc in km/s per kpc/h.
constexpr double kH0 = 0.1;
//! Critical density today 3 H0^2 / (8 pi G) [h^2 g/cm^3] (PDG).
constexpr double kRhoCritPdg = 1.87834e-29;

}  // namespace

TEST(CosmoIc, MeasuredPowerMatchesTheRequestedOne) {
  // 64^3 dark matter in 200 Mpc/h at z = 9 (2LPT): P(k) of the particles on a
  // 4x finer CIC mesh (less aliasing of the displaced lattice's images;
  // measured on a 64^3 mesh the ratios are 0.98-1.05, on 256^3 0.96-1.03),
  // deconvolved, averaged in 5 bins between 0.1 and 0.5 k_Nyquist, against
  // P(k) D(a)^2 / D(1)^2 averaged over the same modes.
  ics::cosmo::CosmoOptions o;
  o.grid = 64;
  o.box = 200;
  o.z_start = 9;
  o.seed = 3;
  const CosmoIc c = cosmo(o);
  const double a = c.a;
  const double d1 = growth_factor(c.cosmology, a) / growth_factor(c.cosmology, 1.0);
  PowerSpectrum p = PowerSpectrum::eisenstein_hu(c.cosmology, o.n_s);
  p.normalise(0.8);
  const double k_nyq_cells = o.grid / 2.0;  // in units of k_f
  std::vector<double> edges;
  for (int b = 0; b <= 5; ++b) edges.push_back(k_nyq_cells * (0.1 + 0.08 * b));
  const auto measured =
      measured_power(c.ic.store, ParticleType::Collisionless, 1000 * o.box, 4 * o.grid, edges);
  // The expected mean over the same modes (bins are wide: P varies across them).
  const int m = o.grid;
  std::vector<double> expect(5, 0.0), n(5, 0.0);
  for (int x = -m / 2; x < m / 2; ++x)
    for (int y = -m / 2; y < m / 2; ++y)
      for (int z = -m / 2; z < m / 2; ++z) {
        const double kk = std::sqrt(double(x) * x + double(y) * y + double(z) * z);
        for (int b = 0; b < 5; ++b)
          if (kk >= edges[b] && kk < edges[b + 1]) {
            expect[b] += p(kk * 2 * M_PI / o.box) * d1 * d1;
            n[b] += 1;
          }
      }
  for (int b = 0; b < 5; ++b) {
    expect[b] /= n[b];
    // Measured ratios 0.97-1.04 (seed 3); cosmic variance of the lowest bin
    // (~300 independent modes) is 6 %, so 10 % is a 1.7 sigma margin there.
    std::printf("P(k) bin %d [%.1f, %.1f) k_f: measured / requested %.4f\n", b, edges[b],
                edges[b + 1], measured[b] / expect[b]);
    EXPECT_NEAR(measured[b] / expect[b], 1.0, 0.10)
        << "bin " << b << " k/k_f in [" << edges[b] << ", " << edges[b + 1] << ")";
  }
}

TEST(CosmoIc, MassesVelocitiesAndGas) {
  ics::cosmo::CosmoOptions o;
  o.grid = 16;
  o.box = 20;
  o.omega_b = 0.05;
  o.lpt = 1;
  o.z_start = 30;
  const CosmoIc c = cosmo(o);
  const auto& s = c.ic.store;
  ASSERT_EQ(s.size(), 2u * 16 * 16 * 16);
  EXPECT_EQ(s.count(ParticleType::Gas), 16u * 16 * 16);
  double m_tot = 0, m_gas = 0;
  std::set<std::uint64_t> ids;
  for (std::size_t i = 0; i < s.size(); ++i) {
    m_tot += s.mass[i];
    if (s.type[i] == ParticleType::Gas) m_gas += s.mass[i];
    ids.insert(s.id[i]);
    for (int d = 0; d < 3; ++d) {
      EXPECT_GE(s.pos[i][d], 0.0);
      EXPECT_LT(s.pos[i][d], 20000.0);
    }
  }
  EXPECT_EQ(ids.size(), s.size());
  // Omega_m rho_crit L^3 with rho_crit = 1.87834e-29 h^2 g/cm^3 (PDG, 5
  // digits) = 2.77454e-8 (1.989e43 g / h) per (kpc/h)^3: measured relative
  // difference 6e-7, tolerance 3e-5 (the PDG value's last digit).
  const double rho_crit = kRhoCritPdg * std::pow(3.085678e21, 3) / 1.989e43;
  const double expect = 0.3 * rho_crit * std::pow(20000.0, 3);
  EXPECT_NEAR(m_tot / expect, 1.0, 3e-5);
  EXPECT_NEAR(m_gas / m_tot, 0.05 / 0.3, 1e-12);
  // Zel'dovich: v = sqrt(a) H(a) f(a) (x - q), with q the cell centre (dark
  // matter) or the cell corner (gas), checked for every particle; H(a) from
  // H0 = 100 km/s/Mpc = 0.1 km/s per kpc/h and E(a) of flat Omega_m = 0.3.
  const double a = c.a;
  const double vfac =
      std::sqrt(a) * kH0 * std::sqrt(0.3 / (a * a * a) + 0.7) * growth_rate(c.cosmology, a);
  const double cell = 20000.0 / 16;
  double err = 0, vmax = 0;
  for (std::size_t i = 0; i < s.size(); ++i) {
    const bool gas = s.type[i] == ParticleType::Gas;
    const std::size_t p = gas ? i : i - 4096;
    const int q[3] = {int(p / 256), int(p / 16 % 16), int(p % 16)};
    for (int d = 0; d < 3; ++d) {
      double dx = s.pos[i][d] - (q[d] + (gas ? 0.0 : 0.5)) * cell;
      dx -= 20000.0 * std::round(dx / 20000.0);
      err = std::max(err, std::abs(s.vel[i][d] - vfac * dx));
      vmax = std::max(vmax, std::abs(s.vel[i][d]));
    }
  }
  EXPECT_GT(vmax, 1.0);         // km/s: measured ~ 40
  EXPECT_LT(err, 1e-9 * vmax);  // measured 1e-14 relative
  // Gas: T = 2.7255 (1 + z) above decoupling (z = 30 is below 1 + z_dec = 160
  // (Omega_b h^2 / 0.022)^0.4 = 186: T = 2.7255 31^2 / 186).
  EXPECT_GT(s.u[0], 0.0);
  EXPECT_NEAR(s.rho[0] / (0.05 * rho_crit), 1.0, 3e-5);
}

TEST(CosmoIc, SecondOrderDisplacementsAndVelocities) {
  // 2LPT at z = 5 (second order large enough to see): for every dark-matter
  // particle x - q = psi1 + c2 psi2 and v = vfac (f1 psi1 + f2 c2 psi2)
  // (GADGET velocities, vfac = sqrt(a) H(a) with H0 = 0.1 km/s per kpc/h),
  // against the two fields of the same linear field made here.
  ics::cosmo::CosmoOptions o;
  o.grid = 16;
  o.box = 20;
  o.z_start = 5;
  o.seed = 4;
  o.lpt = 2;
  const CosmoIc c = cosmo(o);
  const Cosmology& cos = c.cosmology;
  const double a = c.a, L = 20000.0, cell = L / 16;
  PowerSpectrum p = PowerSpectrum::eisenstein_hu(cos, o.n_s);
  p.normalise(0.8);
  const double d1 = growth_factor(cos, a) / growth_factor(cos, 1.0);
  const Fft3d fft(16);
  const Lpt lpt(gaussian_modes(16, o.box, p, d1, o.seed), L, true, fft);
  const double c2 = second_order_growth(cos, a, 1.0);
  const double f1 = growth_rate(cos, a), f2 = second_order_rate(cos, a);
  const double vfac = std::sqrt(a) * kH0 * std::sqrt(0.3 / (a * a * a) + 0.7);
  const auto& s = c.ic.store;
  double err_x = 0, err_v = 0, vmax = 0, second = 0;
  for (int d = 0; d < 3; ++d) {
    const Grid psi1 = lpt.first_order(d, 0.5), psi2 = lpt.second_order(d, 0.5);
    for (std::size_t i = 0; i < s.size(); ++i) {
      const int q[3] = {int(i / 256), int(i / 16 % 16), int(i % 16)};
      const double p1 = psi1.real(q[0], q[1], q[2]), p2 = c2 * psi2.real(q[0], q[1], q[2]);
      double dx = s.pos[i][d] - (q[d] + 0.5) * cell;
      dx -= L * std::round(dx / L);
      err_x = std::max(err_x, std::abs(dx - (p1 + p2)));
      err_v = std::max(err_v, std::abs(s.vel[i][d] - vfac * (f1 * p1 + f2 * p2)));
      vmax = std::max(vmax, std::abs(s.vel[i][d]));
      second = std::max(second, std::abs(vfac * (f2 - f1) * p2));
    }
  }
  std::printf(
      "2LPT: max |v| %.3f km/s, max |(f2 - f1) c2 psi2| vfac %.3e km/s, errors x %.2e "
      "kpc/h, v %.2e km/s\n",
      vmax, second, err_x, err_v);
  // Measured: max |v| 584 km/s; the f2 - f1 part of the second order 74 km/s
  // (a rate f1 for both orders fails by 1e11 times the tolerance); errors
  // 1.8e-12 kpc/h and 1.5e-13 km/s.
  EXPECT_GT(second, 1e-3 * vmax);
  EXPECT_LT(err_x, 1e-9 * cell);
  EXPECT_LT(err_v, 1e-9 * vmax);
}

TEST(CosmoIc, OddGridKeepsItsTopModes) {
  // --grid 33 has no Nyquist frequency: its modes reach |m| = 16 on every
  // axis. P(k) of the Zel'dovich particles (from their displacements, which
  // has no assignment window or aliasing) in the top bin [15.5, 16.5) k_f,
  // where every mode has |m_d| <= 16, against P(k) D^2 averaged over the
  // same modes, for 3 seeds (~5e3 independent modes: 1.4 % cosmic variance).
  // Zeroing the |m_d| = 16 modes (the even grids' Nyquist test on an odd
  // grid) takes 9 % of the modes away.
  ics::cosmo::CosmoOptions o;
  o.grid = 33;
  o.box = 300;
  o.z_start = 49;
  o.lpt = 1;
  const std::vector<double> edges{15.5, 16.5};
  double measured = 0, expected = 0;
  for (std::uint64_t seed : {1, 2, 3}) {
    o.seed = seed;
    const CosmoIc c = cosmo(o);
    measured += lattice_power(c.ic.store, ParticleType::Collisionless, 1000 * o.box, 33, edges)[0];
    PowerSpectrum p = PowerSpectrum::eisenstein_hu(c.cosmology, o.n_s);
    p.normalise(0.8);
    const double d1 = growth_factor(c.cosmology, c.a) / growth_factor(c.cosmology, 1.0);
    double sum = 0, n = 0;
    for (int x = -16; x <= 16; ++x)
      for (int y = -16; y <= 16; ++y)
        for (int z = -16; z <= 16; ++z) {
          const double kk = std::sqrt(double(x) * x + double(y) * y + double(z) * z);
          if (kk >= edges[0] && kk < edges[1]) sum += p(kk * 2 * M_PI / o.box) * d1 * d1, ++n;
        }
    expected += sum / n;
  }
  std::printf("--grid 33: P(k) in [15.5, 16.5) k_f measured / requested %.4f\n",
              measured / expected);
  // Measured 0.9855; with the |m_d| = 16 modes zeroed 0.8970. Tolerance 5 %.
  EXPECT_NEAR(measured / expected, 1.0, 0.05);
}

TEST(CosmoIc, ReproducibleForAnyThreadCount) {
  ics::cosmo::CosmoOptions o;
  o.grid = 32;
  o.box = 50;
  o.omega_b = 0.04;
  o.seed = 11;
  const int saved = omp_get_max_threads();
  omp_set_num_threads(1);
  const CosmoIc one = cosmo(o);
  omp_set_num_threads(2);
  const CosmoIc two = cosmo(o);
  omp_set_num_threads(saved);
  ASSERT_EQ(one.ic.store.size(), two.ic.store.size());
  const std::size_t n = one.ic.store.size();
  EXPECT_EQ(std::memcmp(one.ic.store.pos.data(), two.ic.store.pos.data(), n * sizeof(Vec<3>)), 0);
  EXPECT_EQ(std::memcmp(one.ic.store.vel.data(), two.ic.store.vel.data(), n * sizeof(Vec<3>)), 0);
  o.seed = 12;
  const CosmoIc other = cosmo(o);
  EXPECT_NE(std::memcmp(one.ic.store.pos.data(), other.ic.store.pos.data(), n * sizeof(Vec<3>)), 0);
}

TEST(CosmoIc, GlassStart) {
  // --glass: an 8^3 glass tile (grid 16 -> the whole box is one glass of 16^3) ...
  ics::cosmo::CosmoOptions o;
  o.grid = 16;
  o.box = 20;
  o.glass = true;
  const CosmoIc c = cosmo(o);
  EXPECT_EQ(c.ic.store.size(), 4096u);
  // The same field sampled on the glass (CIC) moves the particles about as
  // much as on the grid (measured ratio 0.953: CIC smooths the smallest scales).
  o.glass = false;
  const CosmoIc grid = cosmo(o);
  std::printf("glass / grid rms displacement %.4f\n", c.rms_displacement / grid.rms_displacement);
  EXPECT_NEAR(c.rms_displacement / grid.rms_displacement, 1.0, 0.15);
  o.glass = true;
  // ... and a grid without a tile divisor in [8, 32] is refused by name.
  o.grid = 37;
  EXPECT_THROW(validate(o), InputError);
}

TEST(CosmoIc, BadOptionsNameTheOption) {
  const auto message = [](auto change) {
    ics::cosmo::CosmoOptions o;
    o.grid = 8;
    o.box = 10;
    change(o);
    try {
      cosmo(o);
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(message([](auto& o) { o.grid = 1; }).find("--grid"), std::string::npos);
  EXPECT_NE(message([](auto& o) { o.box = -1; }).find("--box"), std::string::npos);
  EXPECT_NE(message([](auto& o) { o.sigma8 = 0.0; }).find("--sigma8"), std::string::npos);
  EXPECT_NE(message([](auto& o) { o.omega_b = 0.5; }).find("--omega-b"), std::string::npos);
  EXPECT_NE(message([](auto& o) { o.lpt = 3; }).find("--lpt"), std::string::npos);
  EXPECT_NE(message([](auto& o) { o.power = "/nonexistent/pk.txt"; }).find("--power"),
            std::string::npos);
  EXPECT_NE(message([](auto& o) { o.omega_lambda = 3.0; }).find("--omega-lambda"),
            std::string::npos);
}
