//! The Cullen & Dehnen (2010) viscosity in runs of the integrator
//! (hydro.viscosity = "cullen-dehnen"; docs/physics.md "Time-dependent
//! viscosity"): alpha stays at alpha_min in a uniform flow, a run continued
//! from a copy of its fields (what a checkpoint holds) is bit-identical, the
//! result does not depend on the thread count, and a comoving run's Hubble
//! flow leaves it at alpha_min.
#include <gtest/gtest.h>
#include <omp.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>
#include <string>
#include <vector>

#include "core/errors.hpp"
#include "integrate/simulation.hpp"
#include "sod_tube.hpp"

namespace virial::integrate {
namespace {

using test_support::sod_tube;

SimulationParams cd_params() {
  SimulationParams p;
  p.gravity.enabled = false;
  p.hydro.gamma = 1.4;
  p.hydro.viscosity = "cullen-dehnen";
  return p;
}

//! `steps` steps of the time bins towards t = 0.2.
void run_bins(Simulation<1>& sim, int steps) {
  for (int k = 0; k < steps; ++k) sim.step_bins(0.2);
}

//! Every for_each_field member of `from` (what a checkpoint holds, io/checkpoint.hpp).
ParticleStore<1> field_copy(const ParticleStore<1>& from) {
  ParticleStore<1> to;
  to.resize(from.size(), from.groups());
  std::vector<const void*> src;
  from.for_each_field([&](const FieldInfo&, const auto& v) { src.push_back(&v); });
  std::size_t k = 0;
  to.for_each_field([&](const FieldInfo&, auto& v) {
    v = *static_cast<const std::decay_t<decltype(v)>*>(src[k++]);
  });
  return to;
}

TEST(CullenDehnenRun, AlphaStaysAtAlphaMinInAUniformFlow) {
  // A uniform lattice moving at v = 0.7 (Mach 0.94): div v = 0 and its rate 0
  // for every particle, so alpha keeps the floor alpha_min = 0.05 exactly
  // over 40 steps. Mutation (checked): starting at alpha_max fails.
  ParticleStore<1> s;
  const int n = 200;
  s.resize(n, true);
  for (int k = 0; k < n; ++k) {
    s.pos[k] = Vec<1>((k + 0.5) / n * 2.0);
    s.vel[k] = Vec<1>(0.7);
    s.mass[k] = 2.0 / n;
    s.id[k] = k + 1;
    s.type[k] = ParticleType::Gas;
    s.u[k] = 1.0;
    s.h[k] = 0;
  }
  SimulationParams p = cd_params();
  p.hydro.alpha_min = 0.05;
  Simulation<1> sim(p, std::move(s), Box<1>::cubic(2.0), 0.0);
  sim.start();
  run_bins(sim, 40);
  const auto& st = sim.store();
  for (std::size_t i = 0; i < st.size(); ++i) ASSERT_EQ(st.alpha_visc[i], 0.05) << i;
}

TEST(CullenDehnenRun, ContinuesBitIdenticallyFromItsFields) {
  // 30 steps of the time bins in one go against 12 steps, a new Simulation
  // from a copy of every listed field and the timeline (a checkpoint's
  // content), and 18 more. The switch's state (alpha_visc, div_v_prev,
  // t_div_v_prev, visc_limiter) is in the field list. Mutation (checked):
  // the switch's clock kept in the solver (the time of its last update of
  // any particle) instead of each particle's t_div_v_prev fails: the new
  // Simulation's solver starts from 0.
  const int threads = omp_get_max_threads();
  omp_set_num_threads(1);
  const Box<1> box = Box<1>::cubic(2.0);
  Simulation<1> whole(cd_params(), sod_tube(200, 25), box, 0.0);
  whole.start();
  run_bins(whole, 30);
  Simulation<1> first(cd_params(), sod_tube(200, 25), box, 0.0);
  first.start();
  run_bins(first, 12);
  Simulation<1> second(cd_params(), field_copy(first.store()), box, first.time());
  second.set_timeline(first.timeline());
  second.resume();
  run_bins(second, 18);
  omp_set_num_threads(threads);
  const auto& a = whole.store();
  const auto& b = second.store();
  ASSERT_EQ(a.size(), b.size());
  double alpha_max = 0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    ASSERT_EQ(a.alpha_visc[i], b.alpha_visc[i]) << i;
    ASSERT_EQ(a.pos[i][0], b.pos[i][0]) << i;
    ASSERT_EQ(a.vel[i][0], b.vel[i][0]) << i;
    ASSERT_EQ(a.entropy[i], b.entropy[i]) << i;
    alpha_max = std::max(alpha_max, a.alpha_visc[i]);
  }
  EXPECT_GT(alpha_max, 0.5);  // the shock has switched the viscosity on
}

TEST(CullenDehnenRun, ResultDoesNotDependOnTheThreadCount) {
  // A 2D periodic gas of 32^2 jittered particles with random velocities
  // (Mach ~1, div v of either sign everywhere): each particle's update reads
  // only its own fields and the density pass's sums, which gather per
  // particle from values no pass overwrites, so 1 and 2 threads agree
  // bitwise after 8 steps of the time bins.
  // Mutation (checked): R summing sign(div v_j) of the current pass (which
  // other threads overwrite) in place of div_v_prev fails (alpha differs in
  // the 8th digit).
  const int threads = omp_get_max_threads();
  std::vector<double> alpha[2];
  for (int t = 0; t < 2; ++t) {
    omp_set_num_threads(t + 1);
    const int n = 32;
    ParticleStore<2> s;
    s.resize(n * n, true);
    std::mt19937_64 rng(7);
    std::uniform_real_distribution<double> u(-0.5, 0.5);
    for (int k = 0; k < n * n; ++k) {
      s.pos[k] = Vec<2>((k % n + 0.5 + 0.3 * u(rng)) / n, (k / n + 0.5 + 0.3 * u(rng)) / n);
      s.vel[k] = Vec<2>(u(rng), u(rng));
      s.mass[k] = 1.0 / (n * n);
      s.id[k] = k + 1;
      s.type[k] = ParticleType::Gas;
      s.u[k] = 1.0;
      s.h[k] = 0;
    }
    SimulationParams p = cd_params();
    Simulation<2> sim(p, std::move(s), Box<2>::cubic(1.0), 0.0);
    sim.start();
    for (int k = 0; k < 8; ++k) sim.step_bins(0.2);
    alpha[t] = sim.store().alpha_visc;
    double a_max = 0;
    for (const double a : alpha[t]) a_max = std::max(a_max, a);
    EXPECT_GT(a_max, 0.1);  // the switch is on somewhere
  }
  omp_set_num_threads(threads);
  EXPECT_EQ(alpha[0], alpha[1]);
}

//! A comoving run (flat LCDM 0.3 / 0.7, H0 = 0.1, Ewald gravity) of a 7^3
//! lattice of cold gas (u = 1e-4, total mass 1e-4, G = 1: gravity and
//! pressure negligible) in the unit box with the comoving velocities p of
//! `peculiar` (0: none), from a = 0.5 to a = 0.6; returns the largest alpha.
double hubble_flow_alpha_max(double peculiar, int* steps_out) {
  constexpr int n = 7;
  ParticleStore<3> s;
  s.resize(n * n * n, true);
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int k = 0; k < n * n * n; ++k) {
    s.pos[k] = (Vec<3>(k % n, k / n % n, k / (n * n)) + Vec<3>::Constant(0.5)) / n;
    s.vel[k] = peculiar * Vec<3>(u(rng), u(rng), u(rng));
    s.mass[k] = 1e-4 / (n * n * n);
    s.id[k] = k + 1;
    s.type[k] = ParticleType::Gas;
    s.u[k] = 1e-4;
    s.h[k] = 0;
  }
  SimulationParams p;
  p.cosmology.enabled = true;
  p.hubble0 = 0.1;
  p.gravity.softening = 0.02;
  p.gravity.periodic_method = "ewald";
  p.hydro.viscosity = "cullen-dehnen";
  Simulation<3> sim(p, std::move(s), Box<3>::cubic(1.0), std::log(0.5));
  sim.start();
  int steps = 0;
  for (bool done = false; !done && steps < 400; ++steps)
    done = sim.step_bins(std::log(0.6)).synchronised;
  *steps_out = steps;
  double alpha_max = 0;
  for (const double a : sim.store().alpha_visc) alpha_max = std::max(alpha_max, a);
  return alpha_max;
}

TEST(CullenDehnenRun, AHubbleFlowLeavesAlphaAtAlphaMin) {
  // The physical div v of the Hubble flow is 3 H > 0, its rate 3 dH/dt < 0:
  // the indicator -d(div v)/dt is positive, but every neighbour expands (R
  // = 1), so CD10's limiter xi is 0 and alpha keeps alpha_min = 0 exactly.
  // For this cold gas (c = 0.01 against H h_phys = 0.03 at a = 0.5) an
  // indicator that passed would raise alpha near alpha_max: h^2 A / (v_sig^2
  // + h^2 A) ~ 0.9. Lattice at rest (p = 0) and with random p of 0.02 a^2 H
  // dx per component (a peculiar div v of either sign, 2 % of 3 H).
  // At rest R is 1 to the last bit (its sum and rho's are the same sum), so
  // xi is 0 exactly although there is no shear either. Measured: alpha max 0
  // in both, 8 steps each (bound: == 0). Mutation (checked): the switch's div
  // v without the Hubble term fails with the random p (alpha max 0.233: R
  // then mixes signs and the falling 1 / a^2 of the peculiar part reads as
  // a compression).
  int steps = 0;
  EXPECT_EQ(hubble_flow_alpha_max(0.0, &steps), 0.0);
  std::printf("Hubble flow at rest: %d steps\n", steps);
  const double H = 0.1 * std::sqrt(0.3 / 0.125 + 0.7);
  const double alpha_noisy = hubble_flow_alpha_max(0.02 * 0.25 * H / 7, &steps);
  std::printf("Hubble flow with random p: %d steps, alpha max %.3g\n", steps, alpha_noisy);
  EXPECT_EQ(alpha_noisy, 0.0);
}

}  // namespace
}  // namespace virial::integrate
