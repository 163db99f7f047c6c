// The solver in code units (cooling/cooling_solver.hpp): the per-redshift
// object of the step loops against the solver's own calls, the floor of
// photo-ionised and of neutral gas, and the primordial function's shortcuts
// for gas at the floor (its energy without a radiation field, the table's
// reach below the floor).
#include <gtest/gtest.h>

#include <cmath>

#include "cooling/cooling_solver.hpp"
#include "cooling/primordial.hpp"

namespace virial::cooling {
namespace {

const UnitSystem kUnits{3.085678e21, 1.989e43, 1e5};  // kpc, 1e10 Msun, km/s
constexpr double kGamma = 5.0 / 3.0;

double code_density(const CodeUnits& cu, double n_H) {
  return n_H * kProtonMass_cgs / kHydrogenMassFraction / cu.density_in_g_per_cm3;
}
double code_energy(const CodeUnits& cu, double T, double mu) {
  return energy_of_temperature(T, kGamma, mu) / cu.energy_in_erg_per_g;
}

TEST(CoolingSolver, AtRedshiftAnswersAsTheSolverAtThatRedshift) {
  // Primordial with the background at z = 3 (two tables blended) and z = 7
  // (before it), koyama-inutsuka: cooled and cooling_time of the
  // per-redshift object equal the solver's bit for bit, over gas from 100 K
  // to 1e7 K at n_H = 1e-4 .. 10, steps of 1 kyr .. 1 Gyr, static and
  // expanding (dlnrho/dt = -3 H at z = 3).
  for (const char* function : {"primordial", "koyama-inutsuka"}) {
    CoolingParams p;
    p.enabled = true;
    p.function = function;
    const CodeUnits cu(kUnits, 0.7);
    const auto solver = make_cooling_solver(p, kGamma, cu);
    const double gyr = 3.15576e16 / cu.time_in_s;
    for (const double z : {3.0, 7.0}) {
      const auto at = solver->at(z);
      for (const double n_H : {1e-4, 1e-2, 1.0, 10.0})
        for (const double T : {1e2, 1e4, 1e5, 1e7})
          for (const double dt : {1e-6, 1e-3, 1.0})
            for (const double dlnrho_dt : {0.0, -0.1 / gyr}) {
              const double rho = code_density(cu, n_H), u = code_energy(cu, T, 0.6);
              EXPECT_EQ(at->cooled(rho, u, dt * gyr, dlnrho_dt),
                        solver->cooled(rho, u, dt * gyr, z, dlnrho_dt))
                  << function << " z " << z << " n_H " << n_H << " T " << T << " dt " << dt;
              EXPECT_EQ(at->cooling_time(rho, u), solver->cooling_time(rho, u, z));
            }
    }
  }
}

TEST(CoolingSolver, PhotoIonisedAndNeutralGasStopAtTheFloor) {
  // A floor of 2e4 K at n_H = 1 with the background at z = 3 (dense gas
  // that cools there; its equilibrium at 2e4 K is partly ionised, mu
  // between 0.59 and 1.22) and of 1.2e4 K without it (nearly neutral):
  // from 1e6 K, after 1 Gyr both hold the floor's energy of the direct
  // evaluation (measured: equal to round-off, bound 1e-14) and their cooling
  // time is infinite. A floor known only above the neutral gas's energy
  // (the bound with mu = 1.22) lets the ionised gas cool through it.
  for (const bool uv : {true, false}) {
    CoolingParams p;
    p.enabled = true;
    p.uv_background = uv;
    p.temperature_floor = uv ? 2e4 : 1.2e4;
    const CodeUnits cu(kUnits, 0.7);
    const auto solver = make_cooling_solver(p, kGamma, cu);
    const double rho = code_density(cu, 1.0), gyr = 3.15576e16 / cu.time_in_s;
    const double u = solver->cooled(rho, code_energy(cu, 1e6, 0.6), gyr, 3.0);
    const double u_floor = Primordial(p, kGamma).exact_at(3.0).energy(rho * cu.density_in_g_per_cm3,
                                                                      p.temperature_floor);
    EXPECT_NEAR(u * cu.energy_in_erg_per_g / u_floor, 1.0, 1e-14) << "uv " << uv;
    EXPECT_TRUE(std::isinf(solver->cooling_time(rho, u, 3.0))) << "uv " << uv;
  }
}

TEST(PrimordialFloor, EnergyWithoutRadiationIsTheDirectOneAtAnyDensity) {
  // Without photo-ionisation (no background, or above its start at z = 7)
  // the floor's energy is computed once and returned for every density: the
  // direct evaluation's bit for bit at n_H = 1e-8 .. 1e4; with the
  // background on (z = 3) each density solves its own (photo-ionised gas at
  // 10 K: n_H = 1e-6 is ionised, mu 0.61; n_H = 1e4 neutral, 1.22).
  for (const bool uv : {false, true}) {
    CoolingParams p;
    p.enabled = true;
    p.uv_background = uv;
    const Primordial f(p, kGamma);
    for (const double z : {7.0, 3.0}) {
      const auto at = f.at(z);
      const PrimordialExact exact = f.exact_at(z);
      for (double lg_n = -8; lg_n <= 4; lg_n += 1) {
        const double rho = std::pow(10.0, lg_n) * kProtonMass_cgs / kHydrogenMassFraction;
        EXPECT_EQ(at.energy(rho, p.temperature_floor), exact.energy(rho, p.temperature_floor))
            << "uv " << uv << " z " << z << " n_H 1e" << lg_n;
      }
    }
  }
}

TEST(PrimordialTable, CoversNeutralGasAtTheDefaultFloor) {
  // Neutral gas at the default 10 K floor (mu = 1.22) interpolates (the
  // table starts at 8 K): T within 1e-12 of 10 K (mu is constant there),
  // at n_H = 1e-7 .. 1e3. A table from 10 K would leave it to the direct
  // evaluation (no node below its cell).
  CoolingParams p;
  p.enabled = true;
  p.uv_background = false;
  const PrimordialTable table(Primordial(p, kGamma).exact_at(0.0));
  const double u = energy_of_temperature(10.0, kGamma, mean_molecular_weight(Ionisation::Neutral));
  for (double lg_n = -7; lg_n <= 3; lg_n += 1) {
    PrimordialTable::Gas g{};
    ASSERT_TRUE(table.lookup(std::pow(10.0, lg_n), u, g)) << "n_H 1e" << lg_n;
    EXPECT_NEAR(g.T / 10.0, 1.0, 1e-12);
  }
}

}  // namespace
}  // namespace virial::cooling
