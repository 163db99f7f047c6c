//! Viscous heating across a steady planar shock, through the production
//! kick-drift-kick step (Simulation<1>): two streams of gas (rho = 1, P = 0.1,
//! gamma = 5/3) collide at +-1 in the middle of a periodic tube, and two
//! shocks run out from the collision point, leaving the gas at rest behind
//! them. The Mach number is measured from the rate at which gas is swept up;
//! the post-shock density, pressure and entropy must follow the
//! Rankine-Hugoniot jump conditions for that Mach number (Landau & Lifshitz
//! 1987, sec. 89; Toro 2009, sec. 3.1.3):
//!   rho2/rho1 = (g+1) M^2 / ((g-1) M^2 + 2),
//!   P2/P1     = (2 g M^2 - (g-1)) / (g+1),
//!   A2/A1     = (P2/P1) / (rho2/rho1)^g.
//! Here M = 3.55 and A2/A1 = 2.19. The only source of entropy is the
//! artificial viscosity's dA/dt: with dA/dt = 0 the gas keeps A2/A1 = 1 and
//! the kinetic energy the viscosity removes is lost; with dA/dt of the wrong
//! sign A2/A1 < 1. Both fail the checks below by far (measured below).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "integrate/diagnostics.hpp"
#include "integrate/simulation.hpp"
#include "tests/validation/hydro_schemes.hpp"

namespace virial::integrate {
namespace {

constexpr double kGamma = 5.0 / 3.0;
constexpr double kRho1 = 1.0, kP1 = 0.1, kInflow = 1.0;
constexpr int kPerUnit = 400;  // particles per unit length upstream

//! Periodic tube [0, 3): the left half moves at +1, the right half at -1, so
//! the streams collide at x = 1.5 and separate at x = 0 = 3. The rarefaction
//! from there (head speed u + c1 = 1.41 towards the shocks, which move out
//! at D = 0.45) meets the shocks at t = 1.5 / 1.86 = 0.81, after the test.
constexpr double kLength = 3.0, kMid = 1.5;
ParticleStore<1> colliding_streams() {
  const int n = static_cast<int>(kLength * kPerUnit);
  ParticleStore<1> s;
  s.resize(n, true);
  for (int k = 0; k < n; ++k) {
    const double x = (k + 0.5) / kPerUnit;
    s.pos[k] = Vec<1>(x);
    s.vel[k] = Vec<1>(x < kMid ? kInflow : -kInflow);
    s.mass[k] = kRho1 / kPerUnit;
    s.id[k] = k + 1;
    s.type[k] = ParticleType::Gas;
    s.rho[k] = kRho1;
    s.u[k] = kP1 / (kRho1 * (kGamma - 1));
    s.h[k] = 0;  // the density solver finds it
  }
  return s;
}

//! Mean density, pressure, entropy and |v| of the gas with d_in < |x - 1.5| < d_out.
struct State {
  double rho = 0, P = 0, A = 0, v = 0;
  int count = 0;
};

State mean_state(const ParticleStore<1>& s, double d_in, double d_out) {
  State m;
  for (std::size_t i = 0; i < s.size(); ++i) {
    const double d = std::abs(s.pos[i][0] - kMid);
    if (d > d_in && d < d_out) {
      m.rho += s.rho[i];
      m.P += s.pressure[i];
      m.A += s.entropy[i];
      m.v += std::abs(s.vel[i][0]);
      ++m.count;
    }
  }
  m.rho /= m.count;
  m.P /= m.count;
  m.A /= m.count;
  m.v /= m.count;
  return m;
}

//! Mass within 0.5 of the collision compressed above `rho_half`: the gas the
//! two shocks have swept up.
double swept_mass(const ParticleStore<1>& s, double rho_half) {
  double m = 0;
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (std::abs(s.pos[i][0] - kMid) < 0.5 && s.rho[i] > rho_half) m += s.mass[i];
  }
  return m;
}

TEST(ShockJump, PostShockStateFollowsRankineHugoniot) {
  SimulationParams p;
  p.gravity.enabled = false;
  // The classic scheme (5 neighbours in 1D, Balsara alpha = 0.8), whose
  // viscous dA/dt the jump conditions check.
  p.hydro = validation::classic_hydro();
  p.hydro.gamma = kGamma;
  Simulation<1> sim(p, colliding_streams(), Box<1>::cubic(kLength), 0.0);
  sim.start();
  const auto c0 = measure(sim.store());
  // The wall-shock solution for inflow u onto gas at rest, u / c1 = 2 / (g+1)
  // (M - 1/M), gives M = 3.548 and rho2 / rho1 = 3.231 for the nominal state.
  const double c1_nominal = std::sqrt(kGamma * kP1 / kRho1);
  const double a = (kGamma + 1) * kInflow / (4 * c1_nominal);
  const double mach_expected = a + std::sqrt(a * a + 1);
  const double rho_half = 0.5 * kRho1 *
                          (1 + (kGamma + 1) * mach_expected * mach_expected /
                                   ((kGamma - 1) * mach_expected * mach_expected + 2));
  auto run_to = [&](double t_end) {
    while (sim.time() < t_end) sim.step(std::min(sim.timestep(), t_end - sim.time()));
  };
  // Measure between t = 0.3 and 0.6, after the start-up transient of the
  // collision; the shocks (speed D = 0.45 against the gas at rest) are then
  // 0.13 and 0.27 from the collision.
  const double t1 = 0.3, t2 = 0.6;
  run_to(t1);
  const double m1 = swept_mass(sim.store(), rho_half);
  run_to(t2);
  const double m2 = swept_mass(sim.store(), rho_half);
  // Upstream as the SPH density sees it (1.0026 on the lattice with 5
  // neighbours; A follows from u and that density), and the plateau behind
  // the shocks, clear of the wall-heated particles at the collision point
  // and of the shock fronts at |x - 1.5| = 0.27.
  const State up = mean_state(sim.store(), 0.35, 0.5);
  const State post = mean_state(sim.store(), 0.06, 0.24);
  ASSERT_GT(post.count, 300);
  // Swept-up mass per shock grows as rho1 (u + D) t, and u + D = M c1.
  const double c1 = std::sqrt(kGamma * up.P / up.rho);
  const double mach = (m2 - m1) / (2 * up.rho * (t2 - t1)) / c1;
  const double M2 = mach * mach;
  const double rho_ratio = (kGamma + 1) * M2 / ((kGamma - 1) * M2 + 2);
  const double P_ratio = (2 * kGamma * M2 - (kGamma - 1)) / (kGamma + 1);
  const double A_ratio = P_ratio / std::pow(rho_ratio, kGamma);
  const auto c = measure(sim.store());
  const double de = (c.E_kin + c.E_int) / (c0.E_kin + c0.E_int) - 1;
  std::printf(
      "shock Mach %.4f (from the inflow %.4f); post/pre-shock rho %.4f (R-H %.4f), P %.3f (R-H "
      "%.3f), A %.4f (R-H %.4f); mean |v| behind %.1e; dE/E %.2e\n",
      mach, mach_expected, post.rho / up.rho, rho_ratio, post.P / up.P, P_ratio, post.A / up.A,
      A_ratio, post.v, de);
  // Measured: M = 3.5425 (-0.15 % against the inflow's 3.5478; the swept
  // mass is counted in whole particles, 1 in 350); against Rankine-Hugoniot
  // for that M, rho2/rho1 +0.04 %, P2/P1 +0.31 %, A2/A1 +0.24 %; |v| behind
  // 2e-5; dE/E 1.4e-4. Bounds: 1 %, three times the largest measured error.
  // Tried: dA/dt = 0 gives A2/A1 = 1.000 against 2.197 (-54 %), rho2/rho1
  // 4.22 against 3.04, |v| behind 0.15 and dE/E -0.24; dA/dt of the wrong
  // sign fails too (the gas cools through the shock).
  EXPECT_NEAR(mach / mach_expected, 1.0, 0.01);
  EXPECT_NEAR(post.A / up.A / A_ratio, 1.0, 0.01);
  EXPECT_NEAR(post.rho / up.rho / rho_ratio, 1.0, 0.01);
  EXPECT_NEAR(post.P / up.P / P_ratio, 1.0, 0.01);
  EXPECT_LT(post.v, 1e-3 * kInflow) << "the gas behind the shocks must be at rest";
  // The kinetic energy of the swept-up gas (0.5 x 0.87 x 1^2 = 0.44 of the
  // total 1.95) turns into heat; with no heating it would be lost.
  EXPECT_LT(std::abs(de), 2e-3) << "kinetic energy must turn into heat, none lost";
}

}  // namespace
}  // namespace virial::integrate
