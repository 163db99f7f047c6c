//! ICs without smoothing lengths (h = 0, as GADGET ICs usually are) on
//! several processes: the first halo is sized by h, so the processes guess it
//! first (Simulation::guess_missing_h); the densities of the first step then
//! agree with one process's to the h iteration's tolerance. Evrard, 2000
//! particles, one force computation (~0.3 s of one core per process).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <unordered_map>

#include "ics/evrard.hpp"
#include "integrate/simulation.hpp"
#include "mpi_test_util.hpp"

namespace virial::parallel::test {
namespace {

TEST(DistributedMissingH, FirstDensitiesMatchOneProcess) {
  const Communicator& comm = world();
  ics::EvrardOptions o;
  o.n = 2000;
  auto ic = ics::evrard(o);
  for (double& h : ic.store.h) h = 0;
  integrate::SimulationParams p;
  p.hydro.enabled = true;
  p.hydro.gamma = 5.0 / 3;
  p.hydro.n_ngb = 50;
  p.gravity.enabled = true;
  p.gravity.softening = 0.04;
  integrate::Simulation<3> ref(p, ic.store, ic.box, 0.0);
  ref.start();
  integrate::Simulation<3> sim(p, share_of(ic.store, comm), ic.box, 0.0);
  sim.distribute(comm);
  sim.start();
  std::unordered_map<std::uint64_t, std::size_t> at;
  for (std::size_t i = 0; i < ref.store().size(); ++i) at[ref.store().id[i]] = i;
  double worst_rho = 0, worst_acc = 0, a_max = 0;
  for (const auto& a : ref.store().acc) a_max = std::max(a_max, a.norm());
  const ParticleStore<3>& s = sim.store();
  for (std::size_t i = 0; i < s.size(); ++i) {
    const std::size_t j = at.at(s.id[i]);
    ASSERT_GT(s.h[i], 0);
    worst_rho = std::max(worst_rho, std::fabs(s.rho[i] / ref.store().rho[j] - 1));
    worst_acc = std::max(worst_acc, (s.acc[i] - ref.store().acc[j]).norm() / a_max);
  }
  worst_rho = comm.allreduce(worst_rho, Op::Max);
  worst_acc = comm.allreduce(worst_acc, Op::Max);
  if (comm.is_root())
    std::printf("  h = 0 ICs, %d processes: worst rho %.2e, acc %.2e (of the largest)\n",
                comm.size(), worst_rho, worst_acc);
  // Measured: 1 and 2 processes 0; 3 processes rho 5.3e-7, acc 4.1e-6 (of
  // the largest): from a different starting guess near the domain edges the
  // h iteration stops elsewhere within hydro.h_tolerance = 1e-5. Without the
  // guess (no ghosts in the first halo) the edge particles miss neighbours:
  // rho 0.42 / 0.78, acc 1.25 / 1.75 on 2 / 3 processes. The bounds allow
  // the tolerance's full effect on rho (~3e-5) and stay far below the bug.
  EXPECT_LT(worst_rho, 1e-4);
  EXPECT_LT(worst_acc, 1e-3);
}

}  // namespace
}  // namespace virial::parallel::test
