// Energy conservation of the SPH equations where h is capped (src/sph/density.hpp
// "Cap"): in a periodic box narrower than the kernel the gas needs, h stops at
// half the box side and no longer follows rho. The equations of motion are
// then those of a fixed h, and d(E_kin + E_int)/dt = 0 must still hold:
// sum_i m_i v_i . a_i = -dU/dt, with U = sum_i m_i A_i rho_i^(gamma - 1) / (gamma - 1)
// at constant entropies (no viscosity), dU/dt from a finite difference of
// U along the velocities (the densities re-solved, independent of the code's
// own div v and grad-h factors).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>

#include "sph/density.hpp"
#include "sph_test_util.hpp"

namespace virial::sph {
namespace {

using testing::build_tree;
using testing::set_gas;
using testing::test_params;

//! A periodic tube [0, 1) x [0, 0.2)^2: 600 particles in x < 1/2 (h of 50
//! neighbours 0.074, under the cap 0.1) and 100 in x >= 1/2 (h 0.134 wanted:
//! capped), random masses, velocities and entropies.
ParticleStore<3> two_density_tube(const Box<3>& box) {
  ParticleStore<3> s;
  s.resize(700, true);
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (std::size_t k = 0; k < s.size(); ++k) {
    const double x0 = k < 600 ? 0.0 : 0.5;
    set_gas(s, k, Vec<3>(x0 + 0.5 * u(rng), box.size[1] * u(rng), box.size[2] * u(rng)),
            (0.5 + u(rng)) / 700, 0.0);
    s.vel[k] = Vec<3>(2 * u(rng) - 1, 2 * u(rng) - 1, 2 * u(rng) - 1);
    s.entropy[k] = 0.5 + u(rng);
  }
  return s;
}

//! U = sum m A rho^(gamma - 1) / (gamma - 1) after moving every particle by
//! v dt (the densities and h solved there).
double thermal_energy_moved(ParticleStore<3> s, const Box<3>& box, const HydroParams& p,
                            double dt) {
  for (std::size_t i = 0; i < s.size(); ++i) s.pos[i] = box.wrap(Vec<3>(s.pos[i] + dt * s.vel[i]));
  auto t = build_tree(s, box);
  testing::compute_density(s, t, box, p);
  double U = 0;
  for (std::size_t i = 0; i < s.size(); ++i)
    U += s.mass[i] * s.entropy[i] * std::pow(s.rho[i], p.gamma - 1) / (p.gamma - 1);
  return U;
}

TEST(HydroForces, CappedSmoothingLengthsConserveEnergy) {
  const Box<3> box{true, Vec<3>(1.0, 0.2, 0.2)};
  ParticleStore<3> s = two_density_tube(box);
  HydroParams p = test_params<3>();
  p.alpha = 0;
  p.h_tolerance = 1e-12;
  auto t = build_tree(s, box);
  const DensityStats st = testing::compute_density(s, t, box, p);
  ASSERT_GT(st.n_capped, 50u);  // measured 80 of 700: the light half's inner part
  ASSERT_LT(st.n_capped, 300u);
  testing::update_eos(s, p);
  tree::update_h_max(t, s);
  testing::compute_hydro_forces(s, t, box, p);
  double kinetic_rate = 0, scale = 0;
  for (std::size_t i = 0; i < s.size(); ++i) {
    kinetic_rate += s.mass[i] * s.vel[i].dot(s.acc[i]);
    scale += s.mass[i] * std::abs(s.vel[i].dot(s.acc[i]));
  }
  // Fourth-order central difference of U(x + v dt) over displacements of
  // 1e-4 (1/700 of the smallest h): larger ones move particles across the
  // cap's kink in h(x) and the kernel's break points (residual 5e-5 at 1e-3).
  const double d = 1e-4;
  const double thermal_rate =
      (8 * (thermal_energy_moved(s, box, p, d) - thermal_energy_moved(s, box, p, -d)) -
       (thermal_energy_moved(s, box, p, 2 * d) - thermal_energy_moved(s, box, p, -2 * d))) /
      (12 * d);
  const double residual = std::abs(kinetic_rate + thermal_rate) / scale;
  std::printf("capped: %zu of %zu; dE/dt / sum |m v . a| = %.3g\n", st.n_capped, s.size(),
              residual);
  // Measured 7.4e-9 with f = 1 for the capped particles (1e-9 .. 4e-9 for
  // displacements 2.5e-5 .. 1.25e-4); the grad-h factor of rho(h) there
  // instead gives 2.0e-3. Bound 1e-6.
  EXPECT_LT(residual, 1e-6);
}

}  // namespace
}  // namespace virial::sph
