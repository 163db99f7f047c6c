//! TreePM with individual time steps (integrate/pm_step.cpp): the mesh is
//! solved on GADGET-2's PM step only, its field kicks every particle at the
//! PM step's ends, and the orbits it drives keep their energy and follow the
//! trajectory of the global step, which solves the mesh at every step.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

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

}  // namespace
}  // namespace virial::integrate
