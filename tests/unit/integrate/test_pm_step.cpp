//! TreePM with individual time steps (integrate/pm_step.cpp): the mesh is
//! solved on GADGET-2's PM step only, its field kicks every particle at the
//! PM step's ends, and the orbits it drives keep their energy and follow the
//! trajectory of the global step, which solves the mesh at every step.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <utility>

#include "integrate/simulation.hpp"
#include "integrate/time_bins.hpp"

namespace virial::integrate {
namespace {

constexpr double kBox = 4.0;

//! Masses 0.9 and 0.1 (G = 1) on a circular orbit of separation 1 in the
//! middle of a periodic box of side 4: the mesh of 16^3 (chosen for N = 2)
//! has r_s = 0.31, so at r = 1 = 3.2 r_s the pair force is 98 % long-range
//! (erfc(1.6) + ...): the orbit is the mesh's.
ParticleStore<3> binary_in_box() {
  ParticleStore<3> s;
  s.resize(2, false);
  const double m[2] = {0.9, 0.1};
  const Vec<3> centre = Vec<3>::Constant(0.5 * kBox);
  for (int i = 0; i < 2; ++i) {
    const double share = i == 0 ? -m[1] : m[0];
    s.pos[i] = centre + Vec<3>(share, 0, 0);
    s.vel[i] = Vec<3>(0, share, 0);  // the periodic images change v_circ by < 1 %
    s.mass[i] = m[i];
    s.id[i] = i + 1;
    s.type[i] = ParticleType::Collisionless;
  }
  return s;
}

SimulationParams box_params(bool block_steps, double dt_max = 0) {
  SimulationParams p;
  p.time.dt_max = dt_max;
  p.hydro.enabled = false;
  p.gravity.softening = 1e-3;
  p.gravity.eta = 0.01;
  p.time.block_steps = block_steps;
  return p;
}

struct Orbit {
  double max_err_first = 0;  //!< largest |dE/E| over the first orbit
  double max_err_last = 0;   //!< over the last orbit
  std::size_t steps = 0;     //!< force computations
};

//! Advances to `orbits` orbital periods (2 pi) in segments of 0.5.
Orbit advance(Simulation<3>& sim, int orbits) {
  const double e0 = sim.conserved().E_tot();
  const double period = 2 * M_PI, t_end = orbits * period;
  Orbit o;
  while (sim.time() < t_end - 1e-12) {
    const double target = std::min(t_end, sim.time() + 0.5);
    for (bool done = false; !done;) {
      if (sim.block_steps()) {
        const BinStep r = sim.step_bins(target);
        EXPECT_EQ(r.too_short, 0.0);
        if (r.too_short > 0) return o;
        done = r.synchronised;
      } else {
        const double dt = std::min(sim.timestep(), target - sim.time());
        sim.step(dt);
        if (target - sim.time() < 1e-12) {
          sim.set_time(target);
          done = true;
        }
      }
      ++o.steps;
      const double err = std::abs(sim.conserved().E_tot() / e0 - 1);
      if (sim.time() <= period) o.max_err_first = std::max(o.max_err_first, err);
      if (sim.time() >= t_end - period) o.max_err_last = std::max(o.max_err_last, err);
    }
  }
  return o;
}

Vec<3> separation(const Simulation<3>& sim) {
  const auto& s = sim.store();
  const int heavy = s.id[0] == 1 ? 0 : 1;
  return sim.box().separation(s.pos[1 - heavy], s.pos[heavy]);
}

TEST(PmStep, MeshOnItsOwnStepConvergesToTheGlobalStepOrbit) {
  Simulation<3> global(box_params(false), binary_in_box(), Box<3>::cubic(kBox), 0.0);
  global.start();
  const Orbit og = advance(global, 3);
  const double e_global = std::max(og.max_err_first, og.max_err_last);
  // The PM step of GADGET-2's displacement rule, 0.2 r_s / v_rms = 0.2 x
  // 0.31 / 0.64 = 0.098, in the bins of the 0.5 segments: 1/16 (0.0625),
  // and a quarter of it through time.dt_max.
  double sep_err[2], e_err[2];
  for (int k = 0; k < 2; ++k) {
    Simulation<3> bins(box_params(true, k == 0 ? 0.0 : 0.0625 / 4), binary_in_box(),
                       Box<3>::cubic(kBox), 0.0);
    bins.start();
    const Orbit ob = advance(bins, 3);
    sep_err[k] = (separation(bins) - separation(global)).norm();
    e_err[k] = std::max(ob.max_err_first, ob.max_err_last);
    std::printf(
        "PM step %s: %llu mesh solves in %zu steps; max |dE/E| first orbit %.2e, third %.2e; "
        "separation off the global step's by %.2e\n",
        k == 0 ? "0.0625" : "0.0156", static_cast<unsigned long long>(bins.pm_steps()), ob.steps,
        ob.max_err_first, ob.max_err_last, sep_err[k]);
    if (k == 0) {
      // 8 solves per segment over 38 segments: 301 (measured), against 4864
      // steps of the gravity criterion. A mesh solved at every step fails.
      EXPECT_GT(bins.pm_steps(), 290u);
      EXPECT_LT(bins.pm_steps(), 310u);
      EXPECT_LT(bins.pm_steps() * 10, ob.steps);
      // Measured 7.30e-4 in the first orbit and 7.41e-4 in the third: no
      // drift, the long-range kicks close over each PM step; (omega
      // dt_pm)^2 / 8 = 5e-4 is the leapfrog's wobble at this step. A
      // long-range kick counted twice or not at all in mid-step velocities
      // breaks the leapfrog: errors that grow orbit by orbit.
      EXPECT_LT(ob.max_err_first, 1.5e-3);
      EXPECT_LT(ob.max_err_last, 1.1 * ob.max_err_first);
    }
  }
  std::printf("global step: %zu steps, max |dE/E| %.2e\n", og.steps, e_global);
  // Second order in the PM step: a step 4x shorter is 16x closer to the
  // orbit of the global step (mesh at every step of ~0.006): measured 2.96e-2
  // and 1.62e-3, a ratio of 18; a first-order error (a kick out of place)
  // gives 4. The energy error goes to the global step's own, set by the
  // short-range steps: measured 3.37e-4 against 2.52e-4.
  EXPECT_GT(sep_err[0] / sep_err[1], 12.0);
  EXPECT_LT(sep_err[1], 3e-3);
  EXPECT_LT(e_err[1], 1.5 * e_global);
}

//! 8^3 particles of total mass 1 (G = 1: 4 pi G rho = 4 pi) on a lattice in a
//! periodic box of side 1, displaced by the plane wave 0.05 sin(2 pi x), at
//! rest: the wave collapses, growing about as cosh(sqrt(4 pi) t) while
//! linear, and by t = 0.4 has moved particles by 0.74 r_s (the 16^3 mesh's
//! r_s = 1.25 / 16 = 0.078).
ParticleStore<3> cold_wave() {
  const int n = 8;
  ParticleStore<3> s;
  s.resize(n * n * n, false);
  std::size_t k = 0;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j)
      for (int l = 0; l < n; ++l, ++k) {
        const Vec<3> q = (Vec<3>(i, j, l) + Vec<3>::Constant(0.5)) / n;
        s.pos[k] = q + Vec<3>(0.05 * std::sin(2 * M_PI * q[0]), 0, 0);
        s.vel[k].setZero();
        s.mass[k] = 1.0 / (n * n * n);
        s.id[k] = k + 1;
        s.type[k] = ParticleType::Collisionless;
      }
  return s;
}

//! Runs to t = 0.4 in one segment (no time.dt_max): global steps, or bins.
Simulation<3> collapse(bool block_steps) {
  SimulationParams p = box_params(block_steps);
  p.gravity.softening = 0.01;
  p.gravity.eta = 0.025;
  Simulation<3> sim(p, cold_wave(), Box<3>::cubic(1.0), 0.0);
  sim.start();
  const double t_end = 0.4;
  if (block_steps) {
    while (!sim.step_bins(t_end).synchronised) {
    }
  } else {
    while (sim.time() < t_end - 1e-12) sim.step(std::min(sim.timestep(), t_end - sim.time()));
    sim.set_time(t_end);
  }
  return sim;
}

TEST(PmStep, ColdCollapseFollowsTheGlobalStep) {
  // At rest every v_rms is 0 and the velocity rule gives no PM step: the
  // acceleration rule 1/2 |a_L| dt^2 <= 0.2 r_s must, or the mesh force of
  // t = 0 drives the whole segment.
  const Simulation<3> global = collapse(false);
  const Simulation<3> bins = collapse(true);
  const auto& g = global.store();
  const auto& b = bins.store();
  const ParticleStore<3> ics = cold_wave();
  double moved = 0, off = 0;
  for (std::size_t i = 0; i < g.size(); ++i) {
    std::size_t j = 0;
    while (b.id[j] != g.id[i]) ++j;
    const std::size_t k = g.id[i] - 1;
    moved = std::max(moved, global.box().separation(g.pos[i], ics.pos[k]).norm());
    off = std::max(off, bins.box().separation(b.pos[j], g.pos[i]).norm());
  }
  std::printf(
      "cold collapse: %llu mesh solves; largest displacement %.4f, bins off the global "
      "step by %.2e (%.2f %%)\n",
      static_cast<unsigned long long>(bins.pm_steps()), moved, off, 100 * off / moved);
  // Measured: displacement 0.0574; 5 mesh solves, the bins' positions off
  // the global step's by 6.3e-4 (1.1 % of it). Without the acceleration
  // rule: 2 solves (t = 0 and the end) and 5.9e-3 (10.3 %). The bound, 3 %,
  // is 2.7x the measured value and a third of the frozen mesh's.
  EXPECT_GT(moved, 0.05);
  EXPECT_LT(off, 0.03 * moved);
}

}  // namespace
}  // namespace virial::integrate
