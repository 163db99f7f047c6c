//! A comoving (cosmological) Simulation shared by the test processes against
//! the same simulation on one process: a small box of `virial ic cosmo`
//! (gas + dark matter, 2LPT), TreePM on the slabs, time bins in ln a
//! (docs/notes/parallel.md "Comoving runs").
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "core/gadget_units.hpp"
#include "ics/cosmo/cosmo_ic.hpp"
#include "integrate/simulation.hpp"
#include "mpi_test_util.hpp"

namespace virial::parallel::test {
namespace {

// 2 x 8^3 particles in 8 Mpc/h from z = 49 (examples/cluster's cosmology:
// Omega_m 1, Omega_b 0.1, h 0.5), GADGET units (kpc/h, 1e10 Msun/h, km/s:
// H0 = 0.1 in code units), 8 segments of 0.025 in ln a. The physical
// softening cap (1 kpc/h < 60 a) holds from the start, so the gravity
// solver is made anew with the new comoving softening at every force
// computation, and its mesh must go onto the slabs again each time.
TEST(DistributedCosmo, ComovingBoxMatchesOneProcess) {
  const Communicator& comm = world();
  ics::cosmo::CosmoOptions o;
  o.grid = 8;
  o.box = 8;
  o.z_start = 49;
  o.omega_m = 1;
  o.omega_lambda = 0;
  o.omega_b = 0.1;
  o.h = 0.5;
  o.sigma8 = 0.9;
  ics::cosmo::CosmoIc c = ics::cosmo::cosmo(o);
  ParticleStore<3>& all = c.ic.store;
  // What the run loop does with a cosmological IC file (driver/
  // cosmological_run.cpp): the velocities sqrt(a) dx/dt become p = a^2 dx/dt.
  for (auto& v : all.vel) v *= std::pow(c.a, 1.5);
  integrate::SimulationParams p;
  p.time.block_steps = true;
  p.hydro.enabled = true;
  p.hydro.gamma = 5.0 / 3;
  p.hydro.n_ngb = 50;
  p.gravity.enabled = true;
  p.gravity.G = gadget_units().gravitational_constant();
  p.gravity.softening = 60;
  p.gravity.max_physical_softening = 1;
  p.cosmology.enabled = true;
  p.cosmology.omega_m = 1;
  p.cosmology.omega_lambda = 0;
  p.cosmology.omega_b = 0.1;
  p.cosmology.h = 0.5;
  p.hubble0 = gadget_units().hubble_100();
  const double t0 = std::log(c.a);
  integrate::Simulation<3> ref(p, all, c.ic.box, t0);
  ref.start();
  integrate::Simulation<3> sim(p, share_of(all, comm), c.ic.box, t0);
  sim.distribute(comm);
  EXPECT_EQ(sim.distributed(), comm.size() > 1);
  sim.start();
  const double box = c.ic.box.size[0];
  double worst_e = 0;
  int bin_steps = 0;
  WorstDiff worst;
  for (int seg = 0; seg <= 8; ++seg) {
    if (seg > 0) {
      const double target = t0 + 0.025 * seg;
      while (ref.time() < target - 1e-12) {
        const integrate::BinStep a = ref.step_bins(target), b = sim.step_bins(target);
        EXPECT_EQ(a.dt, b.dt);
        EXPECT_EQ(a.n_active, b.n_active);
        ++bin_steps;
      }
      EXPECT_EQ(sim.time(), ref.time());
    }
    // Physical peculiar energies (comoving_scale after the sums over processes).
    const integrate::Conserved a = ref.conserved(), b = sim.conserved();
    const double e = std::fabs(a.E_pot);
    worst_e = std::max({worst_e, std::fabs(a.E_kin - b.E_kin) / e, std::fabs(a.E_int - b.E_int) / e,
                        std::fabs(a.E_pot - b.E_pot) / e});
    // Positions relative to the box.
    worst.take(compare_by_id(sim.store(), ref.store(), box));
    EXPECT_EQ(sim.global_count(), all.size());
  }
  if (comm.is_root())
    std::printf(
        "  comoving box, %d processes, %d bin steps: worst |dE|/|E_pot| %.2e; per particle: pos "
        "%.2e, vel %.2e, acc %.2e, rho %.2e, entropy %.2e\n",
        comm.size(), bin_steps, worst_e, worst.pos, worst.vel, worst.acc, worst.rho, worst.entropy);
  // Measured: see docs/notes/parallel.md; bounds as for the other runs
  // (tests/mpi/test_distributed_run.cpp).
  EXPECT_LT(worst_e, 1e-13);
  EXPECT_LT(worst.pos, 1e-12);
  EXPECT_LT(worst.vel, 1e-10);
  EXPECT_LT(worst.acc, 1e-10);
  EXPECT_LT(worst.rho, 1e-12);
  EXPECT_LT(worst.entropy, 1e-12);
}

}  // namespace
}  // namespace virial::parallel::test
