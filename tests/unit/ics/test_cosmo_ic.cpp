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
#include "ics/cosmo/power_spectrum.hpp"

using namespace virial;
using namespace virial::ics::cosmo;

namespace {

using virial::test::measured_power;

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
  // Omega_m rho_crit L^3 with rho_crit = 1.87834e-29 h^2 g/cm^3 (PDG, 5 digits)
  // = 27.745 (1.989e43 g / h) per (Mpc/h)^3; measured difference 5e-4.
  const double expect = 0.3 * kRhoCritGadget * std::pow(20000.0, 3);
  EXPECT_NEAR(m_tot / expect, 1.0, 1e-12);
  EXPECT_NEAR(kRhoCritGadget * 1e9, 1.87834e-29 * std::pow(3.085678e24, 3) / 1.989e43, 3e-3);
  EXPECT_NEAR(m_gas / m_tot, 0.05 / 0.3, 1e-12);
  // Zel'dovich: v = sqrt(a) H(a) f(a) (x - q), with q the cell centre (dark
  // matter) or the cell corner (gas), checked for every particle.
  const double a = c.a, vfac = std::sqrt(a) * c.cosmology.hubble(a) * growth_rate(c.cosmology, a);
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
  EXPECT_NEAR(s.rho[0], 0.05 * kRhoCritGadget, 1e-15);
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
