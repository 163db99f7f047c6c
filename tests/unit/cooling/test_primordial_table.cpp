// The primordial cooling function's table (cooling/primordial_table.hpp)
// against the direct evaluation it tabulates (cooling/primordial_exact.hpp)
// at random points between the nodes, and the cost of one rate evaluation
// by each.
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <random>
#include <vector>

#include "cooling/primordial.hpp"

namespace virial::cooling {
namespace {

// Rates below this [erg cm^3 s^-1] are compared absolutely: cooling times
// above 1e22 s at n_H <= 1e4 cm^-3 and T >= 10 K (neutral gas without a
// radiation field below ~5000 K, whose ionised fraction underflows).
constexpr double kNegligibleRate = 1e-35;

// Abundances compared relative to themselves or to 1e-6, the larger.
double relative(double got, double want) {
  return std::abs(got - want) / std::max(std::abs(want), 1e-6);
}

double mass_density(double n_H) {
  return n_H * kProtonMass_cgs / kHydrogenMassFraction;
}

struct Worst {
  double rate = 0, T = 0, e = 0, HI = 0;
  double at_n = 0, at_T = 0;
  double first_pass = 0, table = 0, direct = 0;  // seconds per rate evaluation
};

// The largest differences between table and direct evaluation over n
// random (log n_H, log u) in the table's range.
Worst compare(bool uv, double z, int n) {
  CoolingParams p;
  p.enabled = true;
  p.uv_background = uv;
  const double gamma = 5.0 / 3.0;
  const Primordial f(p, gamma);
  const auto table = f.at(z);
  const PrimordialExact exact = f.exact_at(z);
  const double lg_u_lo = std::log10(energy_of_temperature(
      PrimordialTable::kTemperatureMin, gamma, mean_molecular_weight(Ionisation::Neutral)));
  const double lg_u_hi = std::log10(energy_of_temperature(
      PrimordialTable::kTemperatureMax, gamma, mean_molecular_weight(Ionisation::FullyIonised)));
  std::mt19937_64 rng(2026);
  std::uniform_real_distribution<double> lg_n(PrimordialTable::kLogDensityMin,
                                              PrimordialTable::kLogDensityMax);
  std::uniform_real_distribution<double> lg_u(lg_u_lo, lg_u_hi);
  std::vector<double> n_Hs(n), us(n);
  for (int k = 0; k < n; ++k)
    n_Hs[k] = std::pow(10.0, lg_n(rng)), us[k] = std::pow(10.0, lg_u(rng));
  Worst w;
  // Timed: the first pass (which builds every row), then each path alone.
  using clock = std::chrono::steady_clock;
  auto seconds = [](clock::time_point t0) {
    return std::chrono::duration<double>(clock::now() - t0).count();
  };
  double sink = 0;
  auto t0 = clock::now();
  for (int k = 0; k < n; ++k) sink += table.net_heating(mass_density(n_Hs[k]), us[k]);
  w.first_pass = seconds(t0) / n;
  t0 = clock::now();
  for (int k = 0; k < n; ++k) sink += table.net_heating(mass_density(n_Hs[k]), us[k]);
  w.table = seconds(t0) / n;
  t0 = clock::now();
  for (int k = 0; k < n; ++k) sink += exact.net_heating(mass_density(n_Hs[k]), us[k]);
  w.direct = seconds(t0) / n;
  if (sink == 1.2345) std::printf(" ");
  for (int k = 0; k < n; ++k) {
    const double n_H = n_Hs[k], u = us[k];
    const double rho = mass_density(n_H);
    const EquilibriumGas g = exact.equilibrium(rho, u);
    // The rate against the sum of its terms' sizes (cooling and heating
    // cancel at the equilibrium temperature).
    const double gross = atomic_cooling_rate(g.T, g.state) +
                         photo_heating_rate(n_H, exact.photo(), g.state) +
                         std::abs(g.state.e * compton_cooling_per_electron(g.T, z) / n_H);
    const double scale = n_H * n_H * std::max(gross, kNegligibleRate) / rho;
    const double d_rate = std::abs(table.net_heating(rho, u) - exact.net_heating(rho, u)) / scale;
    const GasState s = table.state(rho, u);
    if (d_rate > w.rate) w.rate = d_rate, w.at_n = n_H, w.at_T = g.T;
    w.T = std::max(w.T, std::abs(s.temperature / g.T - 1));
    w.e = std::max(w.e, relative(s.electron_abundance, g.state.e));
    w.HI = std::max(w.HI, relative(s.neutral_hydrogen, g.state.HI));
  }
  std::printf(
      "uv %d z %.1f: rate %.2e (n_H %.3g, T %.3g), T %.2e, n_e/n_H %.2e, n_HI/n_H %.2e; "
      "us per rate: table %.3f (first pass %.3f), direct %.3f\n",
      uv, z, w.rate, w.at_n, w.at_T, w.T, w.e, w.HI, 1e6 * w.table, 1e6 * w.first_pass,
      1e6 * w.direct);
  return w;
}

TEST(PrimordialTable, AgreesWithTheDirectEvaluationBetweenNodes) {
  // 20000 random points in n_H = 1e-8 .. 1e4 cm^-3, 8 K .. 1e9 K each:
  // without the background (z = 3), with it between two of its rows
  // (z = 3, 0.37), at its lowest row (z = 0) and above its start (z = 7).
  // Measured max |d(du/dt)| / (|Lambda| + Gamma + |Compton|) = 2.3e-4 (z =
  // 0.37, n_H = 0.57, T = 1.46e4 K; 3.4e-5 .. 1.5e-4 at the other z),
  // |T / T_ref - 1| = 2.1e-5, n_e / n_H 1.4e-4, n_HI / n_H 1.8e-4 (relative,
  // or absolute against 1e-6); bounds 1e-3, 1e-4, 1e-3, 1e-3. Bilinear in
  // the same nodes: 3.8e-3 in the rate; off by one cell in u: above 0.1.
  // Down to 1 K the photo-ionised gas of the background's rows misses the
  // rate bound (2.1e-3 at 1 K, n_H = 6e-6): the table starts at 8 K.
  struct Case {
    bool uv;
    double z;
  };
  for (const Case c :
       {Case{false, 3.0}, Case{true, 3.0}, Case{true, 0.37}, Case{true, 0.0}, Case{true, 7.0}}) {
    const Worst w = compare(c.uv, c.z, 20000);
    EXPECT_LT(w.rate, 1e-3) << "uv " << c.uv << " z " << c.z;
    EXPECT_LT(w.T, 1e-4) << "uv " << c.uv << " z " << c.z;
    EXPECT_LT(w.e, 1e-3) << "uv " << c.uv << " z " << c.z;
    EXPECT_LT(w.HI, 1e-3) << "uv " << c.uv << " z " << c.z;
  }
}

}  // namespace
}  // namespace virial::cooling
