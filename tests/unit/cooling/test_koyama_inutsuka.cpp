// The Koyama & Inutsuka (2002) function as corrected by Vazquez-Semadeni et
// al. (2007), and its solver in code units (cooling/cooling_solver.hpp).
#include <gtest/gtest.h>

#include <cmath>

#include "cooling/cooling_solver.hpp"
#include "cooling/koyama_inutsuka.hpp"

namespace virial::cooling {
namespace {

// Lambda / Gamma by hand from VS07 eq. (4): 1e7 exp(-1.184e5 / (T + 1000)) +
// 1.4e-2 sqrt(T) exp(-92 / T), evaluated in Python.
TEST(KoyamaInutsuka, LambdaOverGammaOfVazquezSemadeni2007) {
  const double T[] = {10, 100, 1000, 5000, 1e4};
  const double want[] = {4.473205005167031e-06, 0.055792665751831984, 0.4038061633383369,
                         0.9988115068217349, 212.93673696066156};
  for (int k = 0; k < 5; ++k)
    EXPECT_NEAR(KoyamaInutsuka::lambda_over_gamma(T[k]) / want[k], 1.0, 1e-14) << T[k];
}

TEST(KoyamaInutsuka, NetRatePerHydrogenNucleus) {
  // rho du/dt = n_H Gamma (1 - n_H Lambda/Gamma) with n_H = X rho / m_p and
  // T from mu = 1.22: at n_H = 1, T = 1000 K it heats by 2e-26 (1 - 0.4038).
  const CoolingParams p;
  const KoyamaInutsuka ki(p, 5.0 / 3.0);
  const double m_p = 1.67262192e-24, k_B = 1.380649e-16, X = 0.76;
  const double mu = 1.0 / (X + (1 - X) / 4);
  const double rho = m_p / X;  // n_H = 1
  const double u = k_B * 1000 / ((2.0 / 3.0) * mu * m_p);
  EXPECT_NEAR(ki.temperature(rho, u) / 1000, 1.0, 1e-14);
  const double want = 2e-26 * (1 - 0.4038061633383369) / rho;
  EXPECT_NEAR(ki.net_heating(rho, u) / want, 1.0, 1e-12);
  const GasState s = ki.state(rho, u);
  EXPECT_DOUBLE_EQ(s.mu, mu);
  EXPECT_EQ(s.electron_abundance, 0.0);
  EXPECT_EQ(s.neutral_hydrogen, 1.0);
}

TEST(KoyamaInutsuka, SolverInCodeUnitsReachesTheEquilibriumTemperature) {
  // Units pc, Msun, km/s. n_H = 10 from 5000 K over 50 Myr (hundreds of
  // cooling times): T_eq solves n_H Lambda/Gamma(T) = 1, 160.526 K
  // (bisection in Python). Measured |T / T_eq - 1| = 2e-9.
  CoolingParams p;
  p.enabled = true;
  p.function = "koyama-inutsuka";
  const UnitSystem units{3.085678e18, 1.989e33, 1e5};
  const CodeUnits cu(units, 1.0);
  const auto solver = make_cooling_solver(p, 5.0 / 3.0, cu);
  const double m_p = 1.67262192e-24, k_B = 1.380649e-16, X = 0.76;
  const double mu = 1.0 / (X + (1 - X) / 4);
  const double rho = 10 * m_p / X / cu.density_in_g_per_cm3;
  const double u = k_B * 5000 / ((2.0 / 3.0) * mu * m_p) / cu.energy_in_erg_per_g;
  const double myr = 3.15576e13 / cu.time_in_s;
  const double u_end = solver->cooled(rho, u, 50 * myr, 0);
  EXPECT_NEAR(solver->state(rho, u_end, 0).temperature / 160.52611612610758, 1.0, 1e-6);
  // The cooling time at the start: u / |du/dt| in code time.
  const double rate =
      std::abs(KoyamaInutsuka(p, 5.0 / 3.0)
                   .net_heating(rho * cu.density_in_g_per_cm3, u * cu.energy_in_erg_per_g));
  EXPECT_NEAR(solver->cooling_time(rho, u, 0) / (u * cu.energy_in_erg_per_g / rate / cu.time_in_s),
              1.0, 1e-14);
}

TEST(KoyamaInutsuka, TheFloorHoldsAndEndsTheCoolingTime) {
  // n_H = 100 cools towards 41.8 K; a floor of 100 K stops it there.
  CoolingParams p;
  p.enabled = true;
  p.function = "koyama-inutsuka";
  p.temperature_floor = 100;
  const CodeUnits cu(UnitSystem{3.085678e18, 1.989e33, 1e5}, 1.0);
  const auto solver = make_cooling_solver(p, 5.0 / 3.0, cu);
  const double rho = 100 * 1.67262192e-24 / 0.76 / cu.density_in_g_per_cm3;
  const double u5000 = 1.380649e-16 * 5000 / ((2.0 / 3.0) * 1.2195121951219512 * 1.67262192e-24) /
                       cu.energy_in_erg_per_g;
  const double u = solver->cooled(rho, u5000, 1e3, 0);
  EXPECT_NEAR(solver->state(rho, u, 0).temperature, 100.0, 1e-9);
  EXPECT_TRUE(std::isinf(solver->cooling_time(rho, u, 0)));
}

TEST(CodeUnits, CosmologicalUnitsArePerH) {
  // kpc/h, 1e10 Msun/h, km/s with h = 0.7: rho [g/cm^3] = M h^2 / L^3, t [s] = (L / V) / h.
  const UnitSystem u{3.085678e21, 1.989e43, 1e5};
  const CodeUnits c(u, 0.7);
  EXPECT_NEAR(c.density_in_g_per_cm3 / (1.989e43 * 0.49 / std::pow(3.085678e21, 3)), 1, 1e-14);
  EXPECT_NEAR(c.time_in_s / (3.085678e16 / 0.7), 1, 1e-14);
  EXPECT_EQ(c.energy_in_erg_per_g, 1e10);
}

}  // namespace
}  // namespace virial::cooling
