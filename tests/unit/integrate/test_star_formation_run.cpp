// Star formation in a Simulation (integrate/star_formation_hooks.cpp): a
// uniform periodic box of gas at rest, n_H = 1 cm^-3 (8 times the
// springel-hernquist threshold), with primordial cooling. The run's rate
// against SH03's model written out here, its pressure against P_eff, the
// stellar mass against the integral of the rates, and the conservation of
// mass and momentum; the checks that refuse a run.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <unordered_map>
#include <vector>

#include "cooling/cooling_solver.hpp"
#include "core/errors.hpp"
#include "input_error.hpp"
#include "integrate/simulation.hpp"

namespace virial::integrate {
namespace {

constexpr double kGamma = 5.0 / 3.0;
constexpr double kMp = 1.67262192e-24, kKb = 1.380649e-16, kX = 0.76;
// pc, solar mass, km/s: time unit 0.978 Myr.
const UnitSystem kUnits{3.085678e18, 1.98841e33, 1e5};
const double kRhoUnit = kUnits.mass_in_g / std::pow(kUnits.length_in_cm, 3);
const double kEnergyUnit = 1e10;
const double kGyr = 3.15576e16;
constexpr int kSide = 8;
constexpr double kSpacing = 100;  // pc

//! kSide^3 gas particles kSpacing apart at n_H and 1e4 K (neutral), at rest.
ParticleStore<3> box_of(double n_H) {
  ParticleStore<3> s;
  s.resize(kSide * kSide * kSide, true);
  const double rho = n_H * kMp / kX / kRhoUnit;
  const double u = kKb * 1e4 / ((kGamma - 1) * 1.22 * kMp) / kEnergyUnit;
  std::size_t i = 0;
  for (int a = 0; a < kSide; ++a)
    for (int b = 0; b < kSide; ++b)
      for (int c = 0; c < kSide; ++c, ++i) {
        s.pos[i] = Vec<3>((a + 0.5) * kSpacing, (b + 0.5) * kSpacing, (c + 0.5) * kSpacing);
        s.vel[i].setZero();
        s.mass[i] = rho * kSpacing * kSpacing * kSpacing;
        s.id[i] = i + 1;
        s.type[i] = ParticleType::Gas;
        s.u[i] = u;
      }
  return s;
}

SimulationParams sf_params() {
  SimulationParams p;
  p.gravity.enabled = false;
  p.hydro.gamma = kGamma;
  p.time.block_steps = false;
  p.time.dt_max = 5;  // ~5 Myr
  p.units = kUnits;
  p.cooling.enabled = true;
  p.cooling.uv_background = false;
  p.star_formation.enabled = true;
  return p;
}

using test::input_error_of;

const Box<3> kBox = Box<3>::cubic(kSide * kSpacing);

TEST(StarFormationRun, SpringelHernquistWithoutCoolingNamesTheKeys) {
  SimulationParams p = sf_params();
  p.cooling.enabled = false;
  const std::string m = input_error_of([&] { Simulation<3> sim(p, box_of(1), kBox, 0.0); });
  EXPECT_NE(m.find("cooling.enabled"), std::string::npos) << m;
  EXPECT_NE(m.find("star_formation.model"), std::string::npos) << m;
  p = sf_params();
  p.units.reset();
  p.cooling.enabled = false;
  p.star_formation.model = "schmidt";
  const std::string u = input_error_of([&] { Simulation<3> sim(p, box_of(1), kBox, 0.0); });
  EXPECT_NE(u.find("physical units"), std::string::npos) << u;
}

TEST(StarFormationRun, UniformBoxFormsStarsAtTheModelsRateWithItsEffectivePressure) {
  // After 60 time units (59 Myr, about 200 Courant steps) every gas
  // particle's rate against SH03 written out here for its SPH density (n_H
  // 0.94-0.96: stars hold about 6 % of the mass), with the cooling solver's
  // net heating of the hot phase: x = 0.839, t_* = 0.78 Gyr. Each particle's
  // pressure against P_eff at its density: the gas keeps P_eff up to the
  // switches' residual viscous and conductive heating between relaxations
  // (the relaxation time is 7 Myr), which the stochastic conversions of
  // neighbours into stars stir. Measured at the default SPH: rate / model - 1
  // at most 2e-15 (bound 1e-9; the rate without its (1 - beta): 0.11);
  // |P / P_eff - 1| median 2.2e-4, largest 3.6e-3 (bounds 1e-3 and 1e-2;
  // round-off changes of the SPH sums move one particle's figure by a
  // factor 3, the median from 2.0e-4 to 2.2e-4 and the largest from 3.6e-3
  // to 4.5e-3; without the relaxation, cooled gas: -0.94).
  SimulationParams p = sf_params();
  Simulation<3> sim(p, box_of(1), kBox, 0.0);
  sim.start();
  while (sim.time() < 60) sim.step(std::min(sim.timestep(), 60 - sim.time()));
  const auto& s = sim.store();
  // The model written out, in cgs.
  const auto cool = cooling::make_cooling_solver(p.cooling, kGamma, cooling::CodeUnits(kUnits, 1));
  const double rho_th = sim.star_formation()->threshold_density() * kRhoUnit;
  const double u_sn = kKb * 1e8 / ((kGamma - 1) * (4 / (3 + 5 * kX)) * kMp);
  const double u_c = kKb * 1e3 / ((kGamma - 1) * (4 / (1 + 3 * kX)) * kMp);
  double worst_rate = 0.0, worst_p = 0.0;
  std::vector<double> dp;
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (s.type[i] != ParticleType::Gas) continue;
    const double rho = s.rho[i] * kRhoUnit;
    const double A = 1000 * std::pow(rho / rho_th, -0.8);
    const double u_h = u_sn / (1 + A) + u_c;
    const double t_star = 2.1 * kGyr * std::sqrt(rho_th / rho);
    const double lambda =
        -cool->net_heating(s.rho[i], u_h / kEnergyUnit, 0.0) * kEnergyUnit / kUnits.time_in_s();
    const double y = t_star * lambda / (0.1 * u_sn - 0.9 * u_c);
    const double x = 1 + 1 / (2 * y) - std::sqrt(1 / y + 1 / (4 * y * y));
    const double rate = 0.9 * x / t_star * s.mass[i] * kUnits.mass_in_g * 3.15576e7 / 1.98841e33;
    const double P_eff = (kGamma - 1) * rho * ((1 - x) * u_h + x * u_c);
    const double P =
        s.pressure[i] * kUnits.mass_in_g / kUnits.length_in_cm / std::pow(kUnits.time_in_s(), 2);
    if (dp.empty())
      std::printf("first gas particle: n_H = %.4f, x = %.4f, t_* = %.3f Gyr\n", kX * rho / kMp, x,
                  t_star / kGyr);
    worst_rate = std::max(worst_rate, std::abs(s.sfr[i] / rate - 1));
    worst_p = std::max(worst_p, std::abs(P / P_eff - 1));
    dp.push_back(std::abs(P / P_eff - 1));
  }
  ASSERT_FALSE(dp.empty());
  std::nth_element(dp.begin(), dp.begin() + dp.size() / 2, dp.end());
  const double median_p = dp[dp.size() / 2];
  std::printf(
      "%zu gas particles: SFR / model - 1 at most %.1e; |P/P_eff - 1| median %.2e, "
      "largest %.2e\n",
      dp.size(), worst_rate, median_p, worst_p);
  EXPECT_LT(worst_rate, 1e-9);
  EXPECT_LT(median_p, 1e-3);
  EXPECT_LT(worst_p, 1e-2);
}

TEST(StarFormationRun, SchmidtBoxFormsStarsAtEfficiencyOverFreeFallTime) {
  // The schmidt law without cooling (neutral gas at 1e4 K, below the
  // 15000 K threshold) at n_H = 1: each gas particle's rate is eps_ff m /
  // t_ff of its SPH density, t_ff = sqrt(3 pi / (32 G rho)) written out
  // here (43 Myr). Measured after 10 steps, over the gas particles that
  // have formed no star (497 of 512): max |rate / (eps_ff m / t_ff) - 1|
  // = 4.4e-16 (bound 1e-12; t_ff without its 3 pi / 32: 0.46); at
  // temperature_threshold = 5000 K no gas forms stars.
  SimulationParams p = sf_params();
  p.cooling.enabled = false;
  p.star_formation.model = "schmidt";
  Simulation<3> sim(p, box_of(1), kBox, 0.0);
  sim.start();
  for (int k = 0; k < 10; ++k) sim.step(std::min(sim.timestep(), 5.0));
  const auto& s = sim.store();
  double worst = 0;
  std::size_t checked = 0;
  for (std::size_t i = 0; i < s.size(); ++i) {
    // The gas that has formed no star: its rate is of the mass it has now.
    if (s.type[i] != ParticleType::Gas || s.mass[i] != s.initial_mass[i]) continue;
    ++checked;
    const double rho = s.rho[i] * kRhoUnit;
    const double t_ff = std::sqrt(3 * M_PI / (32 * 6.6743e-8 * rho));
    const double rate = 0.05 * s.mass[i] * kUnits.mass_in_g / t_ff * 3.15576e7 / 1.98841e33;
    worst = std::max(worst, std::abs(s.sfr[i] / rate - 1));
  }
  std::printf("schmidt: max |rate / (eps m / t_ff) - 1| = %.1e over %zu gas particles, %zu stars\n",
              worst, checked, s.count(ParticleType::Star));
  EXPECT_GT(checked, 400u);
  EXPECT_LT(worst, 1e-12);
  p.star_formation.temperature_threshold = 5000;
  Simulation<3> hot(p, box_of(1), kBox, 0.0);
  hot.start();
  hot.step(std::min(hot.timestep(), 5.0));
  for (std::size_t i = 0; i < hot.store().size(); ++i) EXPECT_EQ(hot.store().sfr[i], 0.0);
}

TEST(StarFormationRun, StellarMassIsTheIntegralOfTheRatesWithinPoissonNoise) {
  // 512 gas particles, 2 generations, t_0^* = 0.1 Gyr with n_H,th = 0.13
  // (t_* = 36 Myr), 20 time units (20 Myr, about 70 steps): each step's
  // expected new stellar mass is sum p_i m_moved,i over the gas at the draw
  // (the rates the run reports, of the gas and of the particles that just
  // became stars whole), its variance sum m_moved^2 p (1 - p). Measured:
  // 189 stars, M_stars = 3.073e6 Msun against 3.219e6 +- 0.228e6 (-0.64
  // sigma; bound 4 sigma; p without its m / m_*: -6.8 sigma). Mass and
  // momentum to round-off: |dM| / M = 2.6e-15 (bound 1e-13), |p| / sum m |v|
  // = 1.6e-16 (bound 1e-12; the stars' next kick without the last SPH
  // forces: 7e-4).
  SimulationParams p = sf_params();
  p.star_formation.t_star_gyr = 0.1;
  p.star_formation.density_threshold = 0.13;
  Simulation<3> sim(p, box_of(1), kBox, 0.0);
  sim.start();
  const double M0 = sim.conserved().mass;
  const double msun_yr = kUnits.mass_in_g / 1.98841e33 * 3.15576e7 / kUnits.time_in_s();
  const double m_star = sim.store().mass[0] / 2;  // every gas particle starts alike
  double expected = 0, variance = 0;
  while (sim.time() < 20) {
    // Each gas particle's mass at the draw, by ID (the step reorders the store).
    std::unordered_map<std::uint64_t, double> m_draw;
    for (std::size_t i = 0; i < sim.store().size(); ++i)
      if (sim.store().type[i] == ParticleType::Gas) m_draw[sim.store().id[i]] = sim.store().mass[i];
    const double dt = std::min(sim.timestep(), 20 - sim.time());
    sim.step(dt);
    const auto& s = sim.store();
    for (std::size_t i = 0; i < s.size(); ++i) {
      const bool born_whole =
          s.type[i] == ParticleType::Star && s.formation_time[i] == sim.time() && s.sfr[i] > 0;
      if (s.type[i] != ParticleType::Gas && !born_whole) continue;
      const double m = m_draw.at(s.id[i]);
      const double rate = s.sfr[i] / msun_yr / m;  // rho_dot_* / rho per code time
      const double q = std::min(1.0, m / m_star * -std::expm1(-rate * dt));
      const double moved = m > 1.5 * m_star ? m_star : m;
      expected += q * moved;
      variance += moved * moved * q * (1 - q);
    }
  }
  const Conserved c = sim.conserved();
  const std::size_t n_stars = sim.store().count(ParticleType::Star);
  const double sigma = std::sqrt(variance);
  const double p_abs = std::sqrt(c.p[0] * c.p[0] + c.p[1] * c.p[1] + c.p[2] * c.p[2]);
  double p_scale = 0;  // sum m |v|: the momenta that cancel
  for (std::size_t i = 0; i < sim.store().size(); ++i)
    p_scale += sim.store().mass[i] * sim.store().vel[i].norm();
  std::printf(
      "%zu stars: M_stars = %.6e, expected %.6e +- %.3e (%.2f sigma); |dM|/M = %.1e, "
      "|p| / sum m |v| = %.1e\n",
      n_stars, c.M_stars, expected, sigma, (c.M_stars - expected) / sigma,
      std::abs(c.mass - M0) / M0, p_abs / p_scale);
  EXPECT_GT(n_stars, 100u);
  EXPECT_LT(std::abs(c.M_stars - expected), 4 * sigma);
  EXPECT_LT(std::abs(c.mass - M0) / M0, 1e-13);
  EXPECT_LT(p_abs, 1e-12 * p_scale);
  // Every ID once, the spawned stars' above 2^56.
  std::vector<std::uint64_t> ids(sim.store().id);
  std::sort(ids.begin(), ids.end());
  EXPECT_EQ(std::adjacent_find(ids.begin(), ids.end()), ids.end());
}

//! The comoving box of the star-formation tests (flat LCDM 0.3 / 0.7, h =
//! 0.7, kpc/h, 1e10 Msun/h, km/s): box_of(1) at physical n_H = 1 and a0 =
//! 0.5, 100 physical pc apart, with t_0^* = 0.1 Gyr and n_H,th = 0.13.
struct ComovingBox {
  static constexpr double h = 0.7, a0 = 0.5, a1 = 0.501;
  const UnitSystem u{3.085678e21, 1.989e43, 1e5};
  SimulationParams p;
  ParticleStore<3> s;
  double spacing = 0.1 * h / a0;  // comoving kpc/h
  ComovingBox() {
    p.cosmology.enabled = true;
    p.cosmology.h = h;
    p.hubble0 = u.hubble_100();
    p.gravity.G = u.gravitational_constant();
    p.gravity.softening = 0.01;
    p.gravity.periodic_method = "ewald";
    p.hydro.gamma = kGamma;
    p.units = u;
    p.cooling.enabled = true;
    p.cooling.uv_background = false;
    p.star_formation.enabled = true;
    p.star_formation.t_star_gyr = 0.1;
    p.star_formation.density_threshold = 0.13;
    const cooling::CodeUnits cu(u, h);
    s = box_of(1);
    const double rho_c = a0 * a0 * a0 * kMp / kX / cu.density_in_g_per_cm3;
    for (std::size_t i = 0; i < s.size(); ++i) {
      s.pos[i] *= spacing / kSpacing;
      s.mass[i] = rho_c * spacing * spacing * spacing;
      s.u[i] *= kEnergyUnit / cu.energy_in_erg_per_g;
    }
  }
  Box<3> box() const { return Box<3>::cubic(kSide * spacing); }
};

TEST(StarFormationRun, ComovingRunsFormStarsAtThePhysicalDensityAndRecordA) {
  // A comoving run (flat LCDM 0.3 / 0.7, h = 0.7, kpc/h, 1e10 Msun/h,
  // km/s) of the box at physical n_H = 1 from a = 0.5 to 0.501 (16 Myr) in
  // the time bins, with t_0^* = 0.1 Gyr and n_H,th = 0.13: a gas
  // particle's rate is SH03's at its physical density rho_c / a^3 (written
  // out here with the same cooling at z), and the stars' formation times
  // are scale factors within the run. Measured: rate / model - 1 = 0 at
  // n_H = 0.8555 (bound 1e-9); 153 stars formed at a = 0.500062 .. 0.501.
  // The comoving density in place of the physical one (8 times lower, below
  // the threshold): no star forms.
  ComovingBox c;
  const UnitSystem& u = c.u;
  const double h = c.h, a0 = c.a0, a1 = c.a1;
  const SimulationParams& p = c.p;
  const cooling::CodeUnits cu(u, h);
  Simulation<3> sim(p, c.s, c.box(), std::log(a0));
  sim.start();
  while (!sim.step_bins(std::log(a1)).synchronised) {
  }
  const auto& st = sim.store();
  const double a = std::exp(sim.time());
  // A gas particle that has formed no star (its rate is of the mass it has).
  std::size_t i = 0;
  while (i < st.size() && (st.type[i] != ParticleType::Gas || st.mass[i] != st.initial_mass[i]))
    ++i;
  ASSERT_LT(i, st.size()) << "no gas particle has been through a star-formation pass";
  const auto cool = cooling::make_cooling_solver(p.cooling, kGamma, cu);
  const double rho = st.rho[i] / (a * a * a) * cu.density_in_g_per_cm3;  // physical
  const double rho_th = 0.13 * kMp / kX;
  const double u_sn = kKb * 1e8 / ((kGamma - 1) * (4 / (3 + 5 * kX)) * kMp);
  const double u_c = kKb * 1e3 / ((kGamma - 1) * (4 / (1 + 3 * kX)) * kMp);
  const double A = 1000 * std::pow(rho / rho_th, -0.8);
  const double u_h = u_sn / (1 + A) + u_c;
  const double t_star = 0.1 * kGyr * std::sqrt(rho_th / rho);
  const double lambda =
      -cool->net_heating(rho / cu.density_in_g_per_cm3, u_h / cu.energy_in_erg_per_g, 1 / a - 1) *
      cu.energy_in_erg_per_g / cu.time_in_s;
  const double y = t_star * lambda / (0.1 * u_sn - 0.9 * u_c);
  const double x = 1 + 1 / (2 * y) - std::sqrt(1 / y + 1 / (4 * y * y));
  const double rate = 0.9 * x / t_star * st.mass[i] * (u.mass_in_g / h) * 3.15576e7 / 1.98841e33;
  std::size_t n_stars = 0;
  double first = 1, last = 0;
  for (std::size_t k = 0; k < st.size(); ++k) {
    if (st.type[k] != ParticleType::Star) continue;
    ++n_stars;
    first = std::min(first, st.formation_time[k]);
    last = std::max(last, st.formation_time[k]);
  }
  std::printf(
      "a = %.6f, n_H = %.4f: rate / model - 1 = %.1e; %zu stars formed at a = %.6f .. %.6f\n", a,
      kX * rho / kMp, st.sfr[i] / rate - 1, n_stars, first, last);
  EXPECT_NEAR(st.sfr[i] / rate, 1.0, 1e-9);
  EXPECT_GT(n_stars, 10u);
  EXPECT_GT(first, a0);
  EXPECT_LE(last, a1 * (1 + 1e-12));
}

TEST(StarFormationRun, ComovingGasBelowTheOverdensityThresholdFormsNoStars) {
  // The comoving box with Omega_b = 0.045: the mean baryon density at a =
  // 0.5 is n_H = 1.5e-6, so the box at n_H = 1 is 6.6e5 times the mean
  // (written out: Omega_b 3 H0^2 / (8 pi G) (1 + z)^3). With
  // overdensity_threshold at half that the gas forms stars (its rate
  // nonzero); at twice that none, and its rate is 0. Mutation: the
  // comoving mean without its (1 + z)^3 (8 times lower) lets the second
  // form stars.
  const double G_cgs = 6.6743e-8;
  ComovingBox c;
  c.p.cosmology.omega_b = 0.045;
  const double H0 = 100 * c.h * 1e5 / 3.085678e24;  // 1/s
  const double rho_mean = 0.045 * 3 * H0 * H0 / (8 * M_PI * G_cgs) / std::pow(c.a0, 3);
  const double delta = kMp / kX / rho_mean;  // the box's overdensity
  std::printf("mean baryons n_H = %.3e, overdensity %.3e\n", kX * rho_mean / kMp, delta);
  for (const double f : {0.5, 2.0}) {
    c.p.star_formation.overdensity_threshold = f * delta;
    Simulation<3> sim(c.p, c.s, c.box(), std::log(c.a0));
    sim.start();
    for (int k = 0; k < 5; ++k) sim.step_bins(std::log(c.a1));
    double sfr = 0;
    for (std::size_t i = 0; i < sim.store().size(); ++i) sfr += sim.store().sfr[i];
    std::printf("threshold %.1f x overdensity: total SFR %.3e Msun/yr\n", f, sfr);
    if (f < 1)
      EXPECT_GT(sfr, 0.0);
    else
      EXPECT_EQ(sfr, 0.0);
  }
}

}  // namespace
}  // namespace virial::integrate
