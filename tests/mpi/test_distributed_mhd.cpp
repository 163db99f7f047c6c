//! Ideal MHD on several processes against one (docs/notes/parallel.md "SPH
//! passes"): the ghosts carry B and psi / c_h in a message of their own, the
//! owners take back dB/dt, d(psi / c_h)/dt and div B. The circularly
//! polarised Alfven wave (ics/alfven_wave.hpp) in the time bins; every
//! process also runs the one-process reference.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <unordered_map>

#include "ics/alfven_wave.hpp"
#include "integrate/simulation.hpp"
#include "mpi_test_util.hpp"

namespace virial::parallel::test {
namespace {

TEST(DistributedMhd, AlfvenWaveMatchesOneProcessBitForBit) {
  const Communicator& comm = world();
  ics::AlfvenWaveOptions o;
  o.n = 16 * 8 * 8;  // 16 spacings per wavelength
  const auto ic = ics::alfven_wave<3>(o);
  integrate::SimulationParams p;
  p.gravity.enabled = false;
  p.hydro.gamma = ic.gamma;
  p.time.block_steps = true;
  p.mhd.enabled = true;
  integrate::Simulation<3> ref(p, ic.store, ic.box, 0.0);
  ref.start();
  integrate::Simulation<3> sim(p, share_of(ic.store, comm), ic.box, 0.0);
  sim.distribute(comm);
  sim.start();
  double worst_b = 0, worst_psi = 0, b_max = 0;
  WorstDiff worst;
  for (int step = 0; step < 10; ++step) {
    const double target = 0.05 * (step + 1);
    while (ref.time() < target) ref.step_bins(target);
    while (sim.time() < target) sim.step_bins(target);
    std::unordered_map<std::uint64_t, std::size_t> at;
    const auto& r = ref.store();
    for (std::size_t i = 0; i < r.size(); ++i) at[r.id[i]] = i;
    const auto& s = sim.store();
    for (std::size_t i = 0; i < s.size(); ++i) {
      const std::size_t j = at.at(s.id[i]);
      worst_b = std::max(worst_b, (s.b_field[i] - r.b_field[j]).norm());
      worst_psi = std::max(worst_psi, std::abs(s.psi[i] - r.psi[j]));
      b_max = std::max(b_max, r.b_field[j].norm());
    }
    worst.take(compare_by_id(sim.store(), ref.store(), 1.0));
  }
  worst_b = comm.allreduce(worst_b, Op::Max);
  worst_psi = comm.allreduce(worst_psi, Op::Max);
  const double e_ref = ref.conserved().E_mag, e_sim = sim.conserved().E_mag;
  if (comm.is_root())
    std::printf(
        "  mhd, %d processes: worst |dB| %.2e (|B| up to %.3f), |d psi| %.2e, pos %.2e, "
        "vel %.2e; E_mag %.17g vs %.17g\n",
        comm.size(), worst_b, b_max, worst_psi, worst.pos, worst.vel, e_sim, e_ref);
  // Measured 0 on 1, 2 and 3 processes (the one-process arithmetic). Mutation
  // (checked): the ghosts' field left at 0 gives |dB| = 0.66 on 2 processes.
  EXPECT_EQ(worst_b, 0.0);
  EXPECT_EQ(worst_psi, 0.0);
  EXPECT_EQ(worst.pos, 0.0);
  EXPECT_EQ(worst.vel, 0.0);
  EXPECT_NEAR(e_sim, e_ref, 1e-12 * e_ref);  // summed in another order
}

}  // namespace
}  // namespace virial::parallel::test
