//! The 1D Sod shock tube (gamma 1.4, (rho, P) = (1, 1) | (0.125, 0.1)) run to
//! t = 0.2 through the production kick-drift-kick step (Simulation<1>, with
//! the default Balsara-switched and the constant viscosity), against the
//! plateaus of the exact Riemann solution (Toro 2009, sec. 4.3; docs/physics.md
//! §14.1): P* = 0.30313, u* = 0.92745, rho*_L = 0.42632,
//! rho*_R = 0.26557. A small end-to-end check of the signs and magnitudes of
//! the SPH forces and the viscosity (tests/validation/sod.cpp checks the
//! whole profile). Periodic box [0, 2): the left state fills [0, 1), the
//! right state [1, 2), so a second (mirrored) Riemann problem runs at x = 0;
//! the two do not meet by t = 0.2.
#include <gtest/gtest.h>
#include <omp.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include "integrate/simulation.hpp"
#include "sod_tube.hpp"
#include "tests/validation/hydro_schemes.hpp"

namespace virial::integrate {
namespace {

struct Plateaus {
  double P[2] = {0, 0}, u[2] = {0, 0}, rho[2] = {0, 0};
};

//! Runs the tube to t = 0.2 with the given viscosity and returns the mean
//! states left of the contact and between contact and shock.
Plateaus sod_plateaus(const std::string& viscosity, double alpha) {
  // One thread: this test is about physics, and ~500 tiny parallel steps are
  // slow when the machine is shared.
  const int threads = omp_get_max_threads();
  omp_set_num_threads(1);
  const double gamma = 1.4;
  ParticleStore<1> s = test_support::sod_tube(400, 50);
  SimulationParams p;
  p.gravity.enabled = false;
  p.hydro = validation::classic_hydro();  // cubic, 5 neighbours in 1D
  p.hydro.gamma = gamma;
  p.hydro.viscosity = viscosity;
  p.hydro.alpha = alpha;
  Simulation<1> sim(p, std::move(s), Box<1>::cubic(2.0), 0.0);
  sim.start();
  const double t_end = 0.2;
  int steps = 0;
  while (sim.time() < t_end && steps < 20000) {
    sim.step(std::min(sim.timestep(), t_end - sim.time()));
    ++steps;
  }
  EXPECT_NEAR(sim.time(), t_end, 1e-12);
  // Plateaus of the Riemann problem at x0 = 1: left of the contact (1.0141 ..
  // 1.1855: rho*_L) and between contact and shock (1.1855 .. 1.3504: rho*_R).
  Plateaus pl;
  int cnt[2] = {0, 0};
  const auto& st = sim.store();
  for (std::size_t i = 0; i < st.size(); ++i) {
    const double x = st.pos[i][0];
    const int k = (x > 1.04 && x < 1.15) ? 0 : (x > 1.23 && x < 1.32) ? 1 : -1;
    if (k < 0) continue;
    pl.P[k] += st.pressure[i];
    pl.u[k] += st.vel[i][0];
    pl.rho[k] += st.rho[i];
    ++cnt[k];
  }
  EXPECT_GT(cnt[0], 5);
  EXPECT_GT(cnt[1], 3);
  for (int k = 0; k < 2; ++k) {
    pl.P[k] /= std::max(cnt[k], 1);
    pl.u[k] /= std::max(cnt[k], 1);
    pl.rho[k] /= std::max(cnt[k], 1);
  }
  std::printf("%s, alpha %.1f: %d steps; plateaus: P %.4f / %.4f, u %.4f / %.4f, rho %.4f / %.4f\n",
              viscosity.c_str(), alpha, steps, pl.P[0], pl.P[1], pl.u[0], pl.u[1], pl.rho[0],
              pl.rho[1]);
  omp_set_num_threads(threads);
  return pl;
}

//! Bounds 2 % (3 % for rho*_R, whose plateau holds ~10 particles), three
//! times the largest measured error of either viscosity.
void expect_exact_plateaus(const Plateaus& pl) {
  for (int k = 0; k < 2; ++k) {
    EXPECT_NEAR(pl.P[k], 0.30313, 0.02 * 0.30313) << "plateau " << k;
    EXPECT_NEAR(pl.u[k], 0.92745, 0.02 * 0.92745) << "plateau " << k;
  }
  EXPECT_NEAR(pl.rho[0], 0.42632, 0.02 * 0.42632);
  EXPECT_NEAR(pl.rho[1], 0.26557, 0.03 * 0.26557);
}

TEST(Sod, ShockTube1DMatchesExactPlateaus) {
  // The default viscosity (Balsara-switched, alpha 0.8). Measured: 547 steps;
  // P = 0.3022 / 0.3011 (-0.3 / -0.7 %), u = 0.9314 / 0.9231 (+0.4 / -0.5 %),
  // rho = 0.4256 / 0.2638 (-0.2 / -0.7 %).
  expect_exact_plateaus(sod_plateaus("balsara", 0.8));
}

TEST(Sod, ShockTube1DConstantViscosityMatchesExactPlateaus) {
  // Constant alpha = 1 (Monaghan 1992). Measured: 544 steps; P = 0.3021 /
  // 0.3005 (-0.3 / -0.9 %), u = 0.9315 / 0.9221 (+0.4 / -0.6 %), rho = 0.4255 /
  // 0.2632 (-0.2 / -0.9 %).
  expect_exact_plateaus(sod_plateaus("constant", 1.0));
}

}  // namespace
}  // namespace virial::integrate
