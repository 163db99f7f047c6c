// The "primordial" cooling function's direct evaluation (cooling/primordial_exact.hpp) on the rate
// library: its temperature of a specific energy against the library's own
// bracketing solve, and its rate against the library's net cooling.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <cstdio>

#include "cooling/primordial.hpp"

namespace virial::cooling {
namespace {

TEST(PrimordialFunction, TemperatureOfEnergyAgreesWithTheBracketingSolve) {
  // n_H = 1e-5 .. 100 cm^-3, T = 1e2 .. 1e8 K, without and with the UV
  // background at z = 3 (photo-ionised gas: mu changes slowly with T, the
  // secant steps' case). Measured max |T / T_ref - 1| = 1.2e-12 (0.73 us per
  // call against 2.8-8.5 us for the bracketing solve); bound 1e-10. Stopping
  // at the first step (the neutral mu's T): 1.07.
  CoolingParams p;
  p.enabled = true;
  double worst = 0, seconds = 0;
  int calls = 0;
  for (const bool uv : {false, true}) {
    p.uv_background = uv;
    const Primordial f(p, 5.0 / 3.0);
    const auto at = f.exact_at(3.0);
    const PhotoRates photo = uv ? UVBackground::published().at(3.0) : PhotoRates{};
    for (double lg_n = -5; lg_n <= 2; lg_n += 0.5) {
      const double n_H = std::pow(10.0, lg_n), rho = n_H * kProtonMass_cgs / kHydrogenMassFraction;
      for (double lg_T = 2; lg_T <= 8; lg_T += 0.05) {
        const IonisationState s = ionisation_equilibrium(n_H, std::pow(10.0, lg_T), photo);
        const double u =
            energy_of_temperature(std::pow(10.0, lg_T), 5.0 / 3.0, mean_molecular_weight(s));
        const auto t0 = std::chrono::steady_clock::now();
        const double T = at.temperature(rho, u);
        seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        ++calls;
        const double T_ref = equilibrium_at_energy(n_H, u, 5.0 / 3.0, photo).T;
        worst = std::max(worst, std::abs(T / T_ref - 1));
      }
    }
  }
  std::printf("max |T / T_ref - 1| = %.2e; %.2f us per T(u)\n", worst, 1e6 * seconds / calls);
  EXPECT_LT(worst, 1e-10);
}

TEST(PrimordialFunction, NetHeatingIsTheLibrarysNetCooling) {
  // rho du/dt = -n_H^2 (Lambda - Gamma) / n_H^2 at n_H = 0.1, 2e5 K, z = 3
  // with the background; the snapshot state is the equilibrium's.
  CoolingParams p;
  p.enabled = true;
  const Primordial f(p, 5.0 / 3.0);
  const PhotoRates photo = UVBackground::published().at(3.0);
  const double n_H = 0.1, rho = n_H * kProtonMass_cgs / kHydrogenMassFraction, T = 2e5;
  const IonisationState s = ionisation_equilibrium(n_H, T, photo);
  const double u = energy_of_temperature(T, 5.0 / 3.0, mean_molecular_weight(s));
  const double want = -n_H * n_H * net_cooling_rate(n_H, T, 3.0, photo, s) / rho;
  EXPECT_NEAR(f.exact_at(3.0).net_heating(rho, u) / want, 1.0, 1e-9);
  const GasState g = f.exact_at(3.0).state(rho, u);
  EXPECT_NEAR(g.temperature / T, 1.0, 1e-10);
  EXPECT_NEAR(g.electron_abundance / s.e, 1.0, 1e-9);
  EXPECT_NEAR(g.neutral_hydrogen / s.HI, 1.0, 1e-6);
}

}  // namespace
}  // namespace virial::cooling
