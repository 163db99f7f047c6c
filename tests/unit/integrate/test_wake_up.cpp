//! The limiter's wake-up (Saitoh & Makino 2009, sec. 3; docs/physics.md
//! §18): whenever a gas particle i starts a step Delta_i, no neighbour's
//! step may end later than the first multiple of F Delta_i after now, the
//! neighbours in mid-step included (they are woken: block_step.cpp). Checked
//! directly, step by step, in a 1D blast, where the shock front keeps
//! dropping particles to short steps next to cold neighbours on long ones.
#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstdio>
#include <unordered_map>
#include <vector>

#include "integrate/simulation.hpp"
#include "integrate/time_bins.hpp"

namespace virial::integrate {
namespace {

//! 200 particles of mass 0.01 in a periodic tube [0, 2) (rho = 1), cold
//! (u = 1e-4, c = 0.01) but for the middle 4 (u = 10, c = 3.3): the cold
//! gas's steps are ~300 times the hot gas's, 8 bins apart.
ParticleStore<1> blast() {
  const int n = 200;
  ParticleStore<1> s;
  s.resize(n, true);
  for (int k = 0; k < n; ++k) {
    s.pos[k] = Vec<1>((k + 0.5) * 2.0 / n);
    s.vel[k] = Vec<1>(0.0);
    s.mass[k] = 2.0 / n;
    s.id[k] = k + 1;
    s.type[k] = ParticleType::Gas;
    s.u[k] = std::abs(k - n / 2 + 0.5) < 2 ? 10.0 : 1e-4;
    s.h[k] = 0;
  }
  return s;
}

struct WakeUpCheck {
  std::size_t bounded = 0;  //!< (starter, neighbour) pairs checked
  std::size_t woken = 0;    //!< neighbours in mid-step whose end had to come earlier
  std::size_t late = 0;     //!< neighbours whose step ends after the bound
};

//! Runs to t = 0.2 in one segment and, after every step, checks each gas
//! particle that started a step at the step's tick T against its
//! neighbours there (r < max(h_i, h_j) at T, the force pass's pairs).
WakeUpCheck run_and_check() {
  SimulationParams p;
  p.gravity.enabled = false;
  p.time.limiter_factor = 2;
  Simulation<1> sim(p, blast(), Box<1>::cubic(2.0), 0.0);
  sim.start();
  WakeUpCheck c;
  for (bool done = false; !done;) {
    const Tick T = sim.timeline().ti_now;
    const ParticleStore<1> before = sim.store();
    const BinStep r = sim.step_bins(0.2);
    EXPECT_EQ(r.too_short, 0.0);
    if (r.too_short > 0) break;
    done = r.synchronised;
    const ParticleStore<1>& after = sim.store();
    std::unordered_map<std::uint64_t, std::size_t> at;
    for (std::size_t k = 0; k < after.size(); ++k) at[after.id[k]] = k;
    for (std::size_t i = 0; i < before.size(); ++i) {
      const std::size_t ai = at.at(before.id[i]);
      if (after.ti_begin[ai] != T) continue;  // i did not start a step at T
      // F = 2: the first multiple after T of twice i's new step.
      const Tick w = 2 * (after.ti_end[ai] - T);
      const Tick bound = (T / w + 1) * w;
      for (std::size_t j = 0; j < before.size(); ++j) {
        const double r_ij = std::abs(sim.box().separation(before.pos[i], before.pos[j])[0]);
        if (j == i || !(r_ij < std::max(before.h[i], before.h[j]))) continue;
        const std::size_t aj = at.at(before.id[j]);
        ++c.bounded;
        if (before.ti_end[j] > T && before.ti_end[j] > bound) ++c.woken;
        if (after.ti_end[aj] > bound) ++c.late;
      }
    }
  }
  return c;
}

TEST(WakeUp, NeighboursOfAParticleThatDropsToAShortStepAreWokenAtOnce) {
  const WakeUpCheck c = run_and_check();
  std::printf("wake-up: %zu pairs checked, %zu neighbours woken, %zu late\n", c.bounded, c.woken,
              c.late);
  // Measured: 96 166 pairs, 54 neighbours in mid-step woken, none late.
  // Late ones, measured: 14 352 without the wake-up of particles in
  // mid-step (block_step.cpp's cut of ti_end), 144 when the wake-up uses the
  // waker's finished step instead of its new one, 52 with a single round of
  // wake-ups (a neighbour that starts a step now and is capped by the
  // wake-up does not pass its shorter step on). The bound on the woken ones
  // is half the measured count: the blast must keep waking particles.
  EXPECT_GT(c.woken, 25u);
  EXPECT_EQ(c.late, 0u);
}

}  // namespace
}  // namespace virial::integrate
