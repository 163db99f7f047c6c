// `virial ic disk`: the Hernquist Jeans dispersion, the isothermal layer and
// the vertical Jeans equation against their closed forms, and the generated
// galaxy against its model: component masses, the exponential surface
// density, the circular velocity of the particles' own field, the gas
// heights against the hydrostatic solution.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

#include "ics/disk_field.hpp"
#include "ics/disk_galaxy.hpp"
#include "ics/disk_galaxy_model.hpp"
#include "ics/disk_vertical.hpp"
#include "ics/hernquist.hpp"

using namespace virial;
using namespace virial::ics;

namespace {

constexpr double kPi = std::numbers::pi;

//! The quadratic z grid of the disc tables, to Z.
std::vector<double> z_grid(double Z, int n = 1024) {
  std::vector<double> z(n + 1);
  for (int k = 0; k <= n; ++k) z[k] = Z * std::pow(static_cast<double>(k) / n, 2);
  return z;
}

//! A small galaxy shared by the tests (built once).
const DiskGalaxyIc& small_galaxy() {
  static const DiskGalaxyIc g = [] {
    DiskGalaxyOptions o;
    o.n_halo = 100000;  // in antipodal pairs: the halo's shot noise in v_c is that of 50000
    o.n_disk = 20000;
    o.n_gas = 10000;
    o.bulge_fraction = 0.01;
    o.n_bulge = 2000;
    return disk_galaxy(o);
  }();
  return g;
}

//! Index range [first, end) of GADGET type t in the store.
std::pair<std::size_t, std::size_t> range_of(const DiskGalaxyIc& g, int t) {
  std::size_t first = 0;
  for (int k = 0; k < t; ++k) first += g.count[k];
  return {first, first + g.count[t]};
}

}  // namespace

TEST(DiskGalaxy, JeansDispersionOfAHernquistSphereIsHernquistsEq10) {
  // Numerical Jeans integral of the sphere in its own potential (truncated
  // at 1e5 a, where sigma^2 ~ 1e-5 of its peak) against the closed form.
  // Measured: largest relative difference 5.1e-5 (at 10 a) over 0.01 a .. 10 a;
  // margin 1e-3.
  const Hernquist h{2.0, 1.5};
  const double G = 1.0;
  const JeansDispersion s([&](double r) { return h.density(r); },
                          [&](double r) { return h.mass_within(r); }, G, 1e-4, 1.5e5, 4000);
  for (double x : {0.01, 0.1, 0.3, 1.0, 3.0, 10.0}) {
    const double r = x * h.scale;
    EXPECT_NEAR(s(r) / h.isotropic_dispersion2(r, G), 1.0, 1e-3) << "r/a = " << x;
  }
}

TEST(DiskGalaxy, SelfGravitatingIsothermalLayerIsSpitzersSheet) {
  // No external field: rho = rho0 sech^2(z / z_g), z_g = c^2 / (pi G Sigma),
  // rho0 = Sigma / (2 z_g) (Spitzer 1942). Measured: |d ln rho| <= 5.0e-5 for
  // z < 5 z_g; margin 1e-3.
  const double G = 1.0, sigma = 2.0, c2 = 0.5, zg = c2 / (kPi * G * sigma);
  const std::vector<double> z = z_grid(40 * zg);
  const IsothermalLayer L = isothermal_layer(z, sigma, c2, G, [](double) { return 0.0; });
  for (std::size_t k = 0; k < z.size(); ++k) {
    if (z[k] > 5 * zg) break;
    const double ch = std::cosh(z[k] / zg);
    EXPECT_NEAR(L.ln_rho[k], std::log(sigma / (2 * zg) / (ch * ch)), 1e-3) << "z = " << z[k];
  }
}

TEST(DiskGalaxy, LightLayerInAHarmonicFieldIsGaussian) {
  // g_ext = nu^2 z and a negligible own mass: rho ~ exp(-z^2 / (2 c^2 / nu^2)).
  // Measured: |d ln rho| <= 3.8e-6 for z < 4 sigma; margin 1e-4.
  const double G = 1.0, nu2 = 4.0, c2 = 1.0, sigma = 1e-9, h = std::sqrt(c2 / nu2);
  const std::vector<double> z = z_grid(15 * h);
  const IsothermalLayer L = isothermal_layer(z, sigma, c2, G, [&](double x) { return nu2 * x; });
  const double ln_rho0 = std::log(sigma / (2 * h * std::sqrt(kPi / 2)));
  for (std::size_t k = 0; k < z.size() && z[k] < 4 * h; ++k)
    EXPECT_NEAR(L.ln_rho[k], ln_rho0 - z[k] * z[k] / (2 * h * h), 1e-4) << "z = " << z[k];
}

TEST(DiskGalaxy, VerticalJeansOfAnIsolatedSheetIsPiGSigmaZ0) {
  // rho ~ sech^2(z / z0) in its own field 2 pi G Sigma tanh(z / z0):
  // sigma_z^2 = pi G Sigma z0 at every height (Spitzer 1942). Measured:
  // relative error <= 1.4e-5 for z < 4 z0; margin 1e-4.
  const double G = 1.0, sigma = 3.0, z0 = 0.7;
  const std::vector<double> z = z_grid(40 * z0, 4096);
  std::vector<double> rho(z.size()), g(z.size());
  for (std::size_t k = 0; k < z.size(); ++k) {
    const double ch = std::cosh(z[k] / z0);
    rho[k] = sigma / (2 * z0) / (ch * ch);
    g[k] = 2 * kPi * G * sigma * std::tanh(z[k] / z0);
  }
  const std::vector<double> p = vertical_pressure(z, rho, g);
  for (std::size_t k = 0; k < z.size() && z[k] < 4 * z0; k += 16)
    EXPECT_NEAR(p[k] / rho[k] / (kPi * G * sigma * z0), 1.0, 1e-4) << "z = " << z[k];
}

TEST(DiskGalaxy, StructureFollowsSdh05AndMoMaoWhite) {
  // M200 = V200^3 / (10 G H0), R200 = V200 / (10 H0), a of SDH05 eq. 2;
  // R_d solves MMW98 eq. 28-29: recompute J_d from the returned R_d
  // (measured: 7e-10 relative; margin 1e-5).
  DiskGalaxyOptions o;
  const DiskGalaxyStructure s = disk_structure(o);
  const double G = 4.30219e-6, H0 = 0.07;  // kpc (km/s)^2 / Msun, km/s/kpc
  EXPECT_NEAR(s.G / G, 1.0, 1e-5);
  EXPECT_NEAR(s.m200 / (160.0 * 160 * 160 / (10 * G * H0)), 1.0, 1e-4);
  EXPECT_NEAR(s.r200, 160.0 / 0.7, 1e-3);
  const double c = 9, rs = s.r200 / c;
  EXPECT_NEAR(s.halo_scale, rs * std::sqrt(2 * (std::log(1 + c) - c / (1 + c))), 1e-9);
  EXPECT_NEAR(s.halo_mass, (1 - 0.041) * s.m200, 1e-3);
  // J_d = M_d R_d int u^2 e^-u v_c(u R_d) du = m_d lambda sqrt(2 / f_c) M200
  // R200 V200, v_c with the disc taken as thin (as MMW98 do).
  DiskGalaxyStructure thin = s;
  thin.scale_height = 0;
  const GalaxyPotential pot(thin);
  double I = 0;
  const int n = 20000;
  for (int i = 1; i < n; ++i) {
    const double u = 40.0 * i / n;
    I += u * u * std::exp(-u) * std::sqrt(pot.vc2(u * s.scale_length, 0)) * 40.0 / n;
  }
  const double Jd = 0.041 * s.m200 * s.scale_length * I;
  const double target = 0.041 * 0.033 * std::sqrt(2 / nfw_energy_factor(9)) * s.m200 * s.r200 * 160;
  EXPECT_NEAR(Jd / target, 1.0, 1e-5);
  // The flat-curve estimate R_d = lambda R200 / sqrt(2 f_c) (MMW98 eq. 12
  // with j_d = m_d) is 20 % larger: the curve rises above V200 inside R_d.
  // Measured: 3.92 vs 4.85 kpc (ratio 0.809); margin 0.25.
  EXPECT_NEAR(s.scale_length / (0.033 * s.r200 / std::sqrt(2 * nfw_energy_factor(9))), 0.8, 0.05);
}

TEST(DiskGalaxy, ComponentMassesAreExact) {
  // Each component carries its profile's mass inside its cut: halo and
  // bulge M (x / (1 + x))^2 at the halo cut, discs M (1 - 11 e^-10) at 10 R_d.
  const DiskGalaxyIc& g = small_galaxy();
  const DiskGalaxyStructure& s = g.structure;
  const double disk = 1 - 11 * std::exp(-10.0);
  const auto hern = [&](double M, double a) {
    const double x = s.cut_radius / a;
    return M * x * x / ((1 + x) * (1 + x));
  };
  const double expected[4] = {0.1 * 0.041 * s.m200 * disk,
                              hern((1 - 0.041 - 0.01) * s.m200, s.halo_scale),
                              0.9 * 0.041 * s.m200 * disk, hern(0.01 * s.m200, s.bulge_scale)};
  for (int t = 0; t < 4; ++t) {
    const auto [a, b] = range_of(g, t);
    double m = 0;
    for (std::size_t i = a; i < b; ++i) {
      m += g.ic.store.mass[i];
      ASSERT_EQ(g.ic.store.type[i], t == 0 ? ParticleType::Gas : ParticleType::Collisionless);
      ASSERT_EQ(g.ic.store.id[i], i + 1);
    }
    EXPECT_NEAR(m / expected[t], 1.0, 1e-12) << "type " << t;
  }
  EXPECT_EQ(g.count[0], 10000u);
  EXPECT_EQ(g.count[3], 2000u);
}

TEST(DiskGalaxy, SharedCountsGiveEqualParticleMasses) {
  DiskGalaxyOptions o;
  o.n = 30000;
  o.n_gas = 1000;
  const DiskGalaxyIc g = disk_galaxy(o);
  EXPECT_EQ(g.count[0], 1000u);
  EXPECT_EQ(g.count[3], 0u);
  const auto [h0, h1] = range_of(g, 1);
  const auto [d0, d1] = range_of(g, 2);
  EXPECT_EQ(g.count[1] + g.count[2], 29000u);
  EXPECT_NEAR(g.ic.store.mass[h0] / g.ic.store.mass[d0], 1.0, 1e-3);  // rounding of the counts
}

TEST(DiskGalaxy, StellarSurfaceDensityIsExponential) {
  // Sigma(R) in annuli of 0.5 R_d out to 6 R_d against M_* e^(-R/R_d) /
  // (2 pi R_d^2), each within 4 Poisson sigmas, chi^2 within 4 sigma of its
  // mean (12 + 4 sqrt(24) = 31.6). Measured: chi^2 = 6.5 (stars), 25.8 (gas;
  // seeds 2-6 give 8-17), largest deviation 1.3 (stars), 2.7 (gas) sigma.
  const DiskGalaxyIc& g = small_galaxy();
  const DiskGalaxyStructure& s = g.structure;
  for (int t : {0, 2}) {
    const auto [a, b] = range_of(g, t);
    const double M = t == 0 ? s.gas_mass : s.star_mass, Rd = s.scale_length;
    const int bins = 12;
    std::vector<double> mass(bins, 0.0);
    // The discs are centred on the origin (positions are not recentred).
    for (std::size_t i = a; i < b; ++i) {
      const double R = std::hypot(g.ic.store.pos[i][0], g.ic.store.pos[i][1]);
      const int k = static_cast<int>(R / (0.5 * Rd));
      if (k < bins) mass[k] += g.ic.store.mass[i];
    }
    const double m = g.ic.store.mass[a];
    double chi2 = 0;
    for (int k = 0; k < bins; ++k) {
      const double x0 = 0.5 * k, x1 = x0 + 0.5;
      const double expected = M * ((1 + x0) * std::exp(-x0) - (1 + x1) * std::exp(-x1));
      const double noise = std::sqrt(expected * m);
      EXPECT_LT(std::abs(mass[k] - expected), 4 * noise) << "type " << t << " annulus " << k;
      chi2 += std::pow((mass[k] - expected) / noise, 2);
    }
    EXPECT_LT(chi2, bins + 4 * std::sqrt(2.0 * bins)) << "type " << t;
  }
}

TEST(DiskGalaxy, ParticlesCircularVelocityIsTheModels) {
  // R dPhi/dR in the midplane from the particles' own field (direct sum,
  // Plummer softening 0.05 kpc, 16 azimuths) against the model's v_c^2 at
  // R = 1 .. 5 R_d (the stellar layer's thickness included: the thin-disc
  // formula alone is 4.8 % too fast at 1 R_d). Measured: v_c(particles) /
  // v_c(model) - 1 = +0.0014, -0.0126, -0.0011, -0.0017 at 1, 2, 3, 5 R_d
  // (the softening and the halo's shot noise); margin 0.03.
  const DiskGalaxyIc& g = small_galaxy();
  const DiskGalaxyStructure& s = g.structure;
  const GalaxyPotential pot(s);
  const auto& st = g.ic.store;
  const double eps2 = 0.05 * 0.05;
  for (double x : {1.0, 2.0, 3.0, 5.0}) {
    const double R = x * s.scale_length;
    double vc2 = 0;
    const int azimuths = 16;
    for (int k = 0; k < azimuths; ++k) {
      const double phi = 2 * kPi * (k + 0.5) / azimuths;
      const Vec<3> e(std::cos(phi), std::sin(phi), 0.0), p = R * e;
      double f = 0;
      for (std::size_t i = 0; i < st.size(); ++i) {
        const Vec<3> d = st.pos[i] - p;
        const double r2 = d.squaredNorm() + eps2;
        f += st.mass[i] * d.dot(e) / (r2 * std::sqrt(r2));
      }
      vc2 -= s.G * f * R / azimuths;  // a . e_R < 0: the pull is inwards
    }
    EXPECT_NEAR(std::sqrt(vc2 / pot.vc2(R, 0)), 1.0, 0.03) << "R = " << x << " R_d";
  }
}

TEST(DiskGalaxy, StellarVerticalFieldIsTheParticles) {
  // F_z of the sech^2 exponential layer (Hankel transform) against the
  // direct sum over 100000 sampled disc particles (softening 0.01 kpc, 8
  // azimuths) at z = z0, 2 z0 and R = 0.5, 1, 2 R_d; the plane-parallel
  // field is 24 - 35 % too strong at 0.5 R_d. Measured: particles / model =
  // 0.979, 1.002, 0.998, 0.995, 0.979, 1.022 (shot noise ~2 %); margin 0.05.
  DiskGalaxyOptions o;
  o.n_halo = 1;
  o.n_gas = 1;
  o.n_disk = 100000;
  const DiskGalaxyIc g = disk_galaxy(o);
  const DiskGalaxyStructure& s = g.structure;
  const double Rd = s.scale_length, z0 = s.scale_height;
  const StellarDiskField field(Rd, z0, s.star_mass / (2 * kPi * Rd * Rd), s.G, s.disk_cut, 30.0);
  const auto [a, b] = range_of(g, 2);
  for (double x : {0.5, 1.0, 2.0})
    for (double h : {1.0, 2.0}) {
      const double R = x * Rd, z = h * z0;
      double F = 0;
      for (int k = 0; k < 8; ++k) {
        const double phi = 2 * kPi * (k + 0.5) / 8;
        const Vec<3> p(R * std::cos(phi), R * std::sin(phi), z);
        for (std::size_t i = a; i < b; ++i) {
          const Vec<3> d = g.ic.store.pos[i] - p;
          const double r2 = d.squaredNorm() + 1e-4;
          F -= s.G * g.ic.store.mass[i] * d[2] / (r2 * std::sqrt(r2)) / 8;
        }
      }
      EXPECT_NEAR(F / field(R, z), 1.0, 0.05) << "R = " << x << " R_d, z = " << h << " z0";
      if (x == 0.5) {
        EXPECT_GT(field.slab(R, z) / field(R, z), 1.2);
      }
    }
}

TEST(DiskGalaxy, StellarDispersionsFollowTheEpicyclicRatio) {
  // Stars in 2.5 .. 3.5 R_d: sigma_phi^2 / sigma_R^2 against kappa^2 /
  // (4 Omega^2) = 1/2 + R dv_c^2/dR / (4 v_c^2) from central differences of
  // the model's v_c^2 here, and sigma_R^2 / sigma_z^2 against f = 1 (v_phi
  // about the tabulated mean). Measured: 0.5037 vs 0.5023 (+0.3 %), 1.0034
  // (2963 stars); margins 10 % (the noise of the variances is ~4 %).
  const DiskGalaxyIc& g = small_galaxy();
  const DiskGalaxyStructure& s = g.structure;
  const GalaxyPotential pot(s);
  const DiskTables tables(pot, 1.0);
  const auto [a, b] = range_of(g, 2);
  double sR = 0, sphi = 0, sz = 0, ratio = 0, n = 0;
  for (std::size_t i = a; i < b; ++i) {
    const Vec<3>& x = g.ic.store.pos[i];
    const Vec<3>& v = g.ic.store.vel[i];
    const double R = std::hypot(x[0], x[1]);
    if (R < 2.5 * s.scale_length || R > 3.5 * s.scale_length) continue;
    const double vR = (x[0] * v[0] + x[1] * v[1]) / R, vphi = (x[0] * v[1] - x[1] * v[0]) / R;
    const double dv = vphi - tables.star_mean_vphi(R, x[2]);
    sR += vR * vR, sphi += dv * dv, sz += v[2] * v[2], n += 1;
    const double d = 1e-3 * R, v2 = pot.vc2(R, 0);
    ratio += 0.5 + R * (pot.vc2(R + d, 0) - pot.vc2(R - d, 0)) / (2 * d) / (4 * v2);
  }
  EXPECT_GT(n, 2000);
  EXPECT_NEAR(sphi / sR / (ratio / n), 1.0, 0.1);
  EXPECT_NEAR(sR / sz, 1.0, 0.1);
}

TEST(DiskGalaxy, HaloDispersionIsTheJeansSolutionInTheTotalPotential) {
  // Halo particles at 5 .. 20 kpc: mean |v|^2 / 3 against the mean of the
  // isotropic Jeans sigma_r^2 in the potential of halo + bulge + discs at
  // their radii, times the variance a Gaussian keeps when redrawn above u =
  // 0.95 v_esc / sigma, P5(u) / P3(u) (P_k: the chi distribution's cumulative
  // with k degrees of freedom); and the halo-alone value (Hernquist 1990 eq.
  // 10), which the discs and the bulge (m_b = 0.01) raise by ~60 % here.
  // Measured: particles / model = 1.017 (9956 particles in pairs: noise
  // ~1.5 %), model / alone = 1.51; margins 4 % and > 1.3.
  const DiskGalaxyIc& g = small_galaxy();
  const DiskGalaxyStructure& s = g.structure;
  const GalaxyPotential pot(s);
  const Hernquist& h = pot.halo();
  const JeansDispersion total([&](double r) { return h.density(r); },
                              [&](double r) { return pot.spherical_mass_within(r); }, s.G, 1e-3,
                              s.cut_radius);
  const auto kept_variance = [](double u) {
    const double tail = std::sqrt(2 / kPi) * u * std::exp(-0.5 * u * u);
    const double p3 = std::erf(u / std::sqrt(2.0)) - tail;
    return (p3 - tail * u * u / 3) / p3;
  };
  const auto [a, b] = range_of(g, 1);
  double v2 = 0, model = 0, alone = 0, n = 0;
  for (std::size_t i = a; i < b; ++i) {
    const double r = g.ic.store.pos[i].norm();
    if (r < 5 || r > 20) continue;
    const double sigma2 = total(r);
    const double u = 0.95 * std::sqrt(2 * std::abs(pot.spherical_potential(r)) / sigma2);
    v2 += g.ic.store.vel[i].squaredNorm() / 3, model += sigma2 * kept_variance(u);
    alone += h.isotropic_dispersion2(r, s.G), n += 1;
  }
  EXPECT_GT(n, 5000);
  EXPECT_NEAR(v2 / model, 1.0, 0.04);
  EXPECT_GT(model / alone, 1.3);
}

TEST(DiskGalaxy, GasHeightsFollowTheHydrostaticSolution) {
  // Each gas particle's |z| mapped through the cumulative mass of the
  // isothermal layer solved afresh at its own radius (the halo's and bulge's
  // exact field, the stellar layer's StellarDiskField, the gas's own): uniform
  // on (0, 1) when the heights follow the hydrostatic profile.
  // Kolmogorov-Smirnov over the particles in 0.5 .. 3 R_d (first 600):
  // D < 1.63 / sqrt(n) (1 % level). Measured: D sqrt(n) = 1.22 (n = 600).
  const DiskGalaxyIc& g = small_galaxy();
  const DiskGalaxyStructure& s = g.structure;
  const GalaxyPotential pot(s);
  const auto [a, b] = range_of(g, 0);
  const double Rd = s.scale_length;
  const StellarDiskField stars(Rd, s.scale_height, s.star_mass / (2 * kPi * Rd * Rd), s.G,
                               s.disk_cut, 20 * s.scale_height);
  std::vector<double> F;
  for (std::size_t i = a; i < b && F.size() < 600; ++i) {
    const Vec<3>& x = g.ic.store.pos[i];
    const double R = std::hypot(x[0], x[1]);
    if (R < 0.5 * Rd || R > 3 * Rd) continue;
    const double sg = s.gas_mass / (2 * kPi * Rd * Rd) * std::exp(-R / Rd);
    const std::vector<double> z = z_grid(20 * s.scale_height, 2048);
    const IsothermalLayer L = isothermal_layer(z, sg, s.sound_speed2, s.G, [&](double h) {
      return pot.spherical_vertical_field(R, h) + stars(R, h);
    });
    const double h = std::abs(x[2]);
    const std::size_t k = std::upper_bound(z.begin(), z.end(), h) - z.begin();
    ASSERT_LT(k, z.size());
    const double w = (h - z[k - 1]) / (z[k] - z[k - 1]);
    F.push_back((1 - w) * L.mass_fraction[k - 1] + w * L.mass_fraction[k]);
  }
  std::sort(F.begin(), F.end());
  const double n = static_cast<double>(F.size());
  double D = 0;
  for (std::size_t i = 0; i < F.size(); ++i)
    D = std::max({D, std::abs(F[i] - i / n), std::abs(F[i] - (i + 1) / n)});
  EXPECT_GT(n, 500);
  EXPECT_LT(D * std::sqrt(n), 1.63);
}

TEST(DiskGalaxy, GasRotationHasThePressureGradient) {
  // v_phi^2 - v_c^2(R, z) of the gas against c_s^2 R d ln rho / dR at its (R,
  // |z|), from isothermal layers solved here at R -+ 0.02 R_d, summed over
  // 200 particles in 0.5 .. 3 R_d (the term is ~0.3 % of v_c^2: -112
  // (km/s)^2 on average; the halo pairs leave the gas's bulk velocity at
  // ~0.01 km/s). Measured: ratio 1.0035; margin 10 %.
  const DiskGalaxyIc& g = small_galaxy();
  const DiskGalaxyStructure& s = g.structure;
  const GalaxyPotential pot(s);
  const double Rd = s.scale_length;
  const StellarDiskField stars(Rd, s.scale_height, s.star_mass / (2 * kPi * Rd * Rd), s.G,
                               s.disk_cut, 20 * s.scale_height);
  const std::vector<double> z = z_grid(20 * s.scale_height, 2048);
  const auto ln_rho = [&](double R, double h) {
    const double sg = s.gas_mass / (2 * kPi * Rd * Rd) * std::exp(-R / Rd);
    const IsothermalLayer L = isothermal_layer(z, sg, s.sound_speed2, s.G, [&](double y) {
      return pot.spherical_vertical_field(R, y) + stars(R, y);
    });
    const std::size_t k = std::upper_bound(z.begin(), z.end(), h) - z.begin();
    const double w = (h - z[k - 1]) / (z[k] - z[k - 1]);
    return (1 - w) * L.ln_rho[k - 1] + w * L.ln_rho[k];
  };
  const auto [a, b] = range_of(g, 0);
  double measured = 0, expected = 0;
  int n = 0;
  for (std::size_t i = a; i < b && n < 200; ++i) {
    const Vec<3>& x = g.ic.store.pos[i];
    const Vec<3>& v = g.ic.store.vel[i];
    const double R = std::hypot(x[0], x[1]), h = std::abs(x[2]);
    if (R < 0.5 * Rd || R > 3 * Rd) continue;
    const double vphi = (x[0] * v[1] - x[1] * v[0]) / R, d = 0.02 * Rd;
    measured += vphi * vphi - pot.vc2(R, h);
    expected += s.sound_speed2 * R * (ln_rho(R + d, h) - ln_rho(R - d, h)) / (2 * d);
    ++n;
  }
  EXPECT_NEAR(measured / expected, 1.0, 0.1);
}

TEST(DiskGalaxy, BadOptionsNameTheOption) {
  const auto message = [](auto change) {
    DiskGalaxyOptions o;
    o.n = 1000;
    change(o);
    try {
      disk_galaxy(o);
    } catch (const std::exception& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_NE(message([](auto& o) { o.disk_fraction = 1.2; }).find("--disk-fraction"),
            std::string::npos);
  EXPECT_NE(message([](auto& o) { o.gas_fraction = 0, o.n_gas = 10; }).find("--n-gas"),
            std::string::npos);
  EXPECT_NE(message([](auto& o) { o.halo_cut = 0.01; }).find("--halo-cut"), std::string::npos);
  EXPECT_NE(message([](auto& o) { o.n = 1, o.n_gas = 1; }).find("--n"), std::string::npos);
  EXPECT_NE(message([](auto& o) { o.concentration = 0.5; }).find("--concentration"),
            std::string::npos);
}
