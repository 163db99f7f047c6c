// The sub-cycled energy update (cooling/energy_integrator.hpp) against exact
// solutions of du/dt = f(u) over steps of many cooling times.
#include <gtest/gtest.h>

#include <cmath>

#include "cooling/energy_integrator.hpp"

namespace virial::cooling {
namespace {

TEST(EnergyIntegrator, ConstantRateIsExactAndStopsAtTheFloor) {
  // du/dt = -C: u0 - C t to round-off (every Runge-Kutta stage is exact),
  // then the floor (measured: 0 and exactly the floor).
  auto f = [](double) { return -2.0; };
  EXPECT_NEAR(integrate_energy(f, 10.0, 3.0, 1e-3).u, 4.0, 1e-12);
  EXPECT_EQ(integrate_energy(f, 10.0, 30.0, 0.5).u, 0.5);
}

TEST(EnergyIntegrator, SquareRootLawOverManyCoolingTimes) {
  // Lambda ~ T^1/2: du/dt = -C sqrt(u), sqrt(u) = sqrt(u0) - C t / 2; from u0
  // = 1 with C = 1 the gas reaches u = 0.01 at t = 1.8, about 18 times its
  // final cooling time u / |du/dt| = 0.1. Measured relative error 1.7e-7 at
  // the end in 21 sub-steps (tolerance 1e-7 per sub-step); bound 1e-6. A
  // single backward-Euler step of the same length ends 19.8 times too high,
  // the failure of one implicit solve per step.
  auto f = [](double u) { return -std::sqrt(u); };
  const double t = 1.8, exact = std::pow(1.0 - 0.5 * t, 2);
  const EnergyStep r = integrate_energy(f, 1.0, t, 1e-12);
  EXPECT_NEAR(r.u / exact - 1, 0.0, 1e-6);
  EXPECT_FALSE(r.implicit);
  EXPECT_GT(backward_euler(f, 1.0, t, 1e-12) / exact, 10.0);
}

TEST(EnergyIntegrator, RelaxationToEquilibriumInAStepOfThousandsOfTimes) {
  // du/dt = (u_eq - u) / tau from u0 = 10 u_eq over 1e4 tau: u_eq (1 + 9
  // e^-t/tau), i.e. u_eq; after the sub-step budget the backward-Euler
  // finish keeps it there; and over 3 tau: measured relative error 3.5e-8
  // against u_eq (1 + 9 e^-3), bound 5e-7.
  auto f = [](double u) { return (1.0 - u) / 1e-3; };
  const EnergyStep stiff = integrate_energy(f, 10.0, 10.0, 1e-6);
  EXPECT_NEAR(stiff.u, 1.0, 1e-9);
  EXPECT_TRUE(stiff.implicit);  // the explicit sub-steps alone would need ~3000
  const double exact = 1.0 + 9.0 * std::exp(-3.0);
  EXPECT_NEAR(integrate_energy(f, 10.0, 3e-3, 1e-6).u / exact - 1, 0.0, 5e-7);
}

TEST(EnergyIntegrator, AShortStepTakesOneHeunStep) {
  // du/dt = -sqrt(u) from u = 1 over 0.5 % of the cooling time: one Heun
  // step (two evaluations), measured relative error 7.9e-9 against (1 - t /
  // 2)^2 (bound 2e-8); the Euler step alone would be 6.3e-6 off. A steep rate
  // (u^-20) over 0.9 % of its cooling time fails the Heun test (its Euler
  // difference is 9e-4) and takes the Runge-Kutta sub-steps.
  int calls = 0;
  auto f = [&](double u) { return ++calls, -std::sqrt(u); };
  const double t = 0.005, exact = std::pow(1.0 - 0.5 * t, 2);
  const EnergyStep r = integrate_energy(f, 1.0, t, 1e-12);
  EXPECT_EQ(r.substeps, 1);
  EXPECT_EQ(calls, 2);
  EXPECT_NEAR(r.u / exact - 1, 0.0, 2e-8);
  int steep_calls = 0;
  auto steep = [&](double u) { return ++steep_calls, -1e-3 * std::pow(u, -20.0); };
  integrate_energy(steep, 1.0, 9.0, 1e-12);
  EXPECT_GT(steep_calls, 2);
}

TEST(EnergyIntegrator, HeatingFromBelowTheFloorStartsAtTheFloor) {
  auto f = [](double) { return 1.0; };
  EXPECT_NEAR(integrate_energy(f, 0.1, 2.0, 1.0).u, 3.0, 1e-12);
}

TEST(EnergyIntegrator, ABoundedFloorIsSolvedOnlyForGasThatReachesItsBound) {
  // The floor 0.5 below the bound 0.6: gas cooling from 10 at du/dt = -2
  // over 3 (to 4) never asks for it (measured: 0 solves, the FixedFloor's
  // u bit for bit); over 30 it reaches the floor: one solve, and the
  // FixedFloor's answer exactly.
  auto f = [](double) { return -2.0; };
  int solves = 0;
  auto floor = [&] {
    ++solves;
    return 0.5;
  };
  const BoundedFloor short_step(0.6, floor);
  EXPECT_EQ(integrate_energy_above(f, 10.0, 3.0, short_step).u,
            integrate_energy(f, 10.0, 3.0, 0.5).u);
  EXPECT_EQ(solves, 0);
  const BoundedFloor long_step(0.6, floor);
  const EnergyStep r = integrate_energy_above(f, 10.0, 30.0, long_step);
  EXPECT_EQ(r.u, 0.5);
  EXPECT_EQ(solves, 1);
  EXPECT_EQ(r.substeps, integrate_energy(f, 10.0, 30.0, 0.5).substeps);
}

}  // namespace
}  // namespace virial::cooling
