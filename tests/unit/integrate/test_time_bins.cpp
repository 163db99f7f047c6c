//! Individual time steps (integrate/block_step.cpp): one bin is the global
//! step bit for bit; orbits with particles in different bins are time
//! reversible and keep their energy; the timeline's step choice.
#include <gtest/gtest.h>
#include <omp.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <vector>

#include "integrate/simulation.hpp"
#include "integrate/time_bins.hpp"
#include "sph/hydro_solver.hpp"
#include "tests/validation/hydro_schemes.hpp"
#include "tree/octree.hpp"

namespace virial::integrate {
namespace {

TEST(TimeLine, StepsArePowerOfTwoFractionsSynchronisedWhereTheyStart) {
  const double tick = 1.0 / static_cast<double>(kSegmentTicks);  // a segment of length 1
  // dt = 0.3 of the segment: the longest power-of-two fraction below is 1/4.
  EXPECT_EQ(choose_step(0.3, tick, 0), kSegmentTicks / 4);
  EXPECT_EQ(bin_of(kSegmentTicks / 4), 2);
  EXPECT_EQ(bin_of(kSegmentTicks), 0);
  // At tick 1/8 of the segment only steps up to 1/8 are synchronised.
  EXPECT_EQ(choose_step(0.3, tick, kSegmentTicks / 8), kSegmentTicks / 8);
  // Exactly a power-of-two fraction is taken as it is; the whole segment at most.
  EXPECT_EQ(choose_step(0.5, tick, 0), kSegmentTicks / 2);
  EXPECT_EQ(choose_step(1e9, tick, 0), kSegmentTicks);
  EXPECT_EQ(choose_step(0.5 * tick, tick, 0), 0u);  // below one tick
  const TimeLine line{2.0, 3.0};
  EXPECT_EQ(line.time(kSegmentTicks), 3.0);
  EXPECT_EQ(line.time(kSegmentTicks / 2), 2.5);
}

//! A gas sphere of radius 1, mass 1, u = 0.05 from the points of a lattice
//! of n per side: uniform, or with radii stretched r -> r^1.5 (Evrard's
//! rho ~ 1/r, whose centre needs far shorter steps than its edge).
ParticleStore<3> gas_sphere(int n, bool stretched = false) {
  std::vector<Vec<3>> pts;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j)
      for (int k = 0; k < n; ++k) {
        const Vec<3> x = (Vec<3>(i, j, k) + Vec<3>::Constant(0.5)) * (2.0 / n) - Vec<3>::Ones();
        if (x.norm() < 1.0) pts.push_back(x);
      }
  ParticleStore<3> s;
  s.resize(pts.size(), true);
  for (std::size_t i = 0; i < pts.size(); ++i) {
    s.pos[i] = stretched ? Vec<3>(pts[i] * std::sqrt(pts[i].norm())) : pts[i];
    s.vel[i] = Vec<3>::Zero();
    s.mass[i] = 1.0 / pts.size();
    s.id[i] = i + 1;
    s.type[i] = ParticleType::Gas;
    s.u[i] = 0.05;
    s.h[i] = 0;
  }
  return s;
}

TEST(TimeBins, OneBinIsTheGlobalStepBitForBit) {
  // dt_max = 1/256 is below every particle's criterion (Courant ~0.3,
  // gravity ~0.05), so every particle sits in the same bin and the bins must
  // do exactly what the global step does: the same kicks, drifts and forces.
  SimulationParams p;
  p.gravity.softening = 0.05;
  p.time.dt_max = 1.0 / 256;
  const ParticleStore<3> ics = gas_sphere(10);
  SimulationParams global = p;
  global.time.block_steps = false;
  Simulation<3> a(global, ics, Box<3>::open(), 0.0);
  Simulation<3> b(p, ics, Box<3>::open(), 0.0);
  a.start();
  b.start();
  for (int k = 0; k < 8; ++k) a.step(1.0 / 256);
  int steps = 0;
  for (bool done = false; !done; ++steps) {
    const BinStep r = b.step_bins(1.0 / 32);
    ASSERT_EQ(r.too_short, 0.0);
    EXPECT_EQ(r.n_active, ics.size());
    done = r.synchronised;
  }
  EXPECT_EQ(steps, 8);
  EXPECT_EQ(b.time(), 1.0 / 32);
  const auto& sa = a.store();
  const auto& sb = b.store();
  ASSERT_EQ(sa.size(), sb.size());
  std::size_t differ = 0;
  for (std::size_t i = 0; i < sa.size(); ++i) {
    differ += sa.id[i] != sb.id[i] || sa.pos[i] != sb.pos[i] || sa.vel[i] != sb.vel[i] ||
              sa.entropy[i] != sb.entropy[i] || sa.h[i] != sb.h[i] || sa.rho[i] != sb.rho[i] ||
              sa.potential[i] != sb.potential[i];
  }
  EXPECT_EQ(differ, 0u) << "particles whose state differs from the global step's";
}

TEST(TimeBins, ResultsDoNotDependOnTheThreadCount) {
  // Bins of several depths with the limiter on: the wake-up requests are
  // minima gathered from many threads, which must not change the result.
  // (rho ~ 1/r gives |a| = 1 everywhere: the softening is large enough for
  // the Courant steps, short at the dense centre, to set the bins.)
  SimulationParams p;
  p.gravity.softening = 0.5;
  const ParticleStore<3> ics = gas_sphere(10, /*stretched=*/true);
  auto run = [&](int threads) {
    const int before = omp_get_max_threads();
    omp_set_num_threads(threads);
    Simulation<3> sim(p, ics, Box<3>::open(), 0.0);
    sim.start();
    std::size_t fewest = ics.size();
    for (bool done = false; !done;) {
      const BinStep r = sim.step_bins(0.2);
      EXPECT_EQ(r.too_short, 0.0);
      if (r.too_short > 0) break;
      fewest = std::min(fewest, r.n_active);
      done = r.synchronised;
    }
    omp_set_num_threads(before);
    EXPECT_LT(fewest, ics.size() / 2) << "the test needs steps with few particles active";
    return sim.store();
  };
  const ParticleStore<3> one = run(1), two = run(2);
  std::size_t differ = 0;
  for (std::size_t i = 0; i < one.size(); ++i)
    differ += one.id[i] != two.id[i] || one.pos[i] != two.pos[i] || one.vel[i] != two.vel[i] ||
              one.entropy[i] != two.entropy[i] || one.ti_end[i] != two.ti_end[i] ||
              one.force_cost[i] != two.force_cost[i];  // the decomposition's measured costs
  EXPECT_EQ(differ, 0u);
}

//! After a few steps of the time bins with few particles active: of the
//! inactive gas particles within h of an active one (`near`), how many carry
//! the density that a full pass over the drifted particles gives now (to
//! 1e-12: `current`).
struct NeighbourDensities {
  std::size_t active = 0, near = 0, current = 0;
};
NeighbourDensities neighbour_densities(bool refresh) {
  SimulationParams p;
  p.hydro = validation::classic_hydro();  // 50 neighbours: few enough for a 1000-particle ball
  p.gravity.softening = 0.5;
  p.time.refresh_neighbours = refresh;
  Simulation<3> sim(p, gas_sphere(10, /*stretched=*/true), Box<3>::open(), 0.0);
  sim.start();
  for (int k = 0; k < 3; ++k) EXPECT_EQ(sim.step_bins(0.2).too_short, 0.0);
  const ParticleStore<3>& s = sim.store();
  ParticleStore<3> fresh = s;
  const tree::Octree<3> t = tree::build(fresh, Box<3>::open(), tree::TreeParams{8, 0});
  sph::make_hydro_solver<3>(sim.params().hydro)->density(fresh, t, Box<3>::open());
  std::vector<double> rho_now(s.size() + 1);
  for (std::size_t i = 0; i < fresh.size(); ++i) rho_now[fresh.id[i]] = fresh.rho[i];
  // The last step's active particles: their step ends now (the next
  // step_bins gives them new ones).
  const Tick now = sim.timeline().ti_now;
  NeighbourDensities r;
  for (std::size_t j = 0; j < s.size(); ++j) {
    r.active += s.ti_end[j] == now;
    if (s.ti_end[j] == now) continue;
    bool near = false;
    for (std::size_t i = 0; i < s.size() && !near; ++i)
      near = s.ti_end[i] == now && (s.pos[i] - s.pos[j]).norm() < s.h[i];
    r.near += near;
    r.current += near && std::abs(s.rho[j] / rho_now[s.id[j]] - 1) < 1e-12;
  }
  return r;
}

TEST(TimeBins, InactiveNeighboursOfActiveParticlesGetTheirCurrentDensity) {
  // time.refresh_neighbours (docs/physics.md §18): the active particles'
  // force pass reads their neighbours' density, recomputed for the inactive
  // ones within h instead of predicted from div v.
  const NeighbourDensities on = neighbour_densities(true), off = neighbour_densities(false);
  std::printf("refreshed: %zu active, %zu of %zu near ones current; predicted: %zu of %zu\n",
              on.active, on.current, on.near, off.current, off.near);
  // Measured: 136 active, 216 of 216 inactive neighbours current with the
  // refresh, 0 of 216 without. A refresh that missed
  // any, or a pass that did not run, fails the first or the second check.
  EXPECT_GT(on.near, 20u) << "the test needs inactive neighbours of active particles";
  EXPECT_EQ(on.current, on.near);
  EXPECT_LT(off.current, off.near / 10) << "predicted densities are not current: the test "
                                           "would not tell a refresh from none";
}

//! Two point masses m1 = 0.9, m2 = 0.1 (G = 1, total mass 1) at pericentre
//! of a Kepler orbit of semi-major axis 1 and eccentricity e, about their
//! centre of mass at rest.
ParticleStore<3> unequal_binary(double e) {
  ParticleStore<3> s;
  s.resize(2, false);
  const double r = 1.0 - e;
  const double v_rel = std::sqrt((1 + e) / r);  // vis-viva at pericentre
  const double m[2] = {0.9, 0.1};
  for (int i = 0; i < 2; ++i) {
    const double share = i == 0 ? -m[1] : m[0];  // each moves by the other's mass share
    s.pos[i] = Vec<3>(share * r, 0, 0);
    s.vel[i] = Vec<3>(0, share * v_rel, 0);
    s.mass[i] = m[i];
    s.id[i] = i + 1;
    s.type[i] = ParticleType::Collisionless;
  }
  return s;
}

SimulationParams orbit_params(double eta) {
  SimulationParams p;
  p.hydro.enabled = false;
  p.gravity.softening = 1e-4;
  p.gravity.eta = eta;
  return p;
}

//! Advances to `t_end` in segments of 0.5 (as output times would cut them);
//! returns the largest |dE/E| seen at any step, and the bins in use.
double advance(Simulation<3>& sim, double t_end, double e0, std::vector<int>* bins = nullptr) {
  double worst = 0;
  while (sim.time() < t_end - 1e-12) {
    const double target = std::min(t_end, sim.time() + 0.5);
    for (bool done = false; !done;) {
      const BinStep r = sim.step_bins(target);
      EXPECT_EQ(r.too_short, 0.0);
      if (r.too_short > 0) return 1e9;
      done = r.synchronised;
      worst = std::max(worst, std::abs(sim.conserved().E_tot() / e0 - 1));
      if (bins) {
        for (std::size_t i = 0; i < 2; ++i) {
          const auto& s = sim.store();
          (*bins)[s.id[i] - 1] = bin_of(s.ti_end[i] - s.ti_begin[i]);
        }
      }
    }
  }
  return worst;
}

TEST(TimeBins, CircularOrbitInTwoBinsIsTimeReversible) {
  // |a| = 0.1 and 0.9: gravity steps sqrt(2 eta eps / |a|) three times apart,
  // so the light particle (large a) sits two bins deeper; on a circular orbit
  // the criteria stay put and so do the bins. eta puts both criteria inside
  // their power-of-two intervals (ratios 1.4 and 4.2 to 2^-10 of a segment).
  Simulation<3> sim(orbit_params(8.4e-3), unequal_binary(0.0), Box<3>::open(), 0.0);
  sim.start();
  const double e0 = sim.conserved().E_tot();
  const ParticleStore<3> start = sim.store();
  std::vector<int> bins(2, -1);
  const double err = advance(sim, 3.0, e0, &bins);  // about half an orbit (period 2 pi)
  std::printf("circular orbit: bins %d and %d, max |dE/E| %.2e\n", bins[0], bins[1], err);
  EXPECT_EQ(bins[0], 7) << "the heavy particle's bin";
  EXPECT_EQ(bins[1], 9) << "the light particle's bin";
  // Measured 1.1e-6 (a circular orbit keeps its energy to the O(dt^2) wobble).
  EXPECT_LT(err, 5e-6);
  for (auto& v : sim.store().vel) v = -v;
  advance(sim, 6.0, e0);
  for (int i = 0; i < 2; ++i) {
    const int j = sim.store().id[i] == start.id[0] ? 0 : 1;
    // Back to the start up to round-off: measured 1.2e-8 and 5.3e-8 in
    // position, 6.2e-8 in velocity (the pair force is summed in float, 1e-7
    // relative, over ~2 x 6000 steps; the one-bin test in test_kdk.cpp has
    // the same bound); a scheme that is not time-symmetric misses by the
    // truncation error, ~1e-4 here.
    EXPECT_LT((sim.store().pos[i] - start.pos[j]).norm(), 5e-7);
    EXPECT_LT((sim.store().vel[i] + start.vel[j]).norm(), 5e-7);
  }
}

TEST(TimeBins, EccentricOrbitKeepsItsEnergyAcrossBinChanges) {
  // e = 0.7: |a| varies by (1.7 / 0.3)^2 = 32 over the orbit, so both
  // particles move through about three bins each way every orbit.
  Simulation<3> sim(orbit_params(0.01), unequal_binary(0.7), Box<3>::open(), 0.0);
  sim.start();
  const double e0 = sim.conserved().E_tot();
  const double err = advance(sim, 3 * 2 * M_PI, e0);  // three orbits
  std::printf("eccentric orbit: max |dE/E| %.2e over three orbits, %llu force evaluations\n", err,
              static_cast<unsigned long long>(sim.force_evaluations()));
  // Measured 6.8e-5 at pericentre passages, no drift; kicks that do not add
  // up across a bin change (a step's closing kick not matching its opening
  // one) drift by ~1e-2 per orbit.
  EXPECT_LT(err, 3e-4);
  EXPECT_GT(sim.force_evaluations(), 0u);
}

}  // namespace
}  // namespace virial::integrate
