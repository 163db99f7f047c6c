//! Field groups on several processes (docs/notes/memory.md): particle records
//! travel byte for byte, so every process must hold the groups any process
//! holds. A star that only one process has at the start must keep its
//! StellarFormationTime wherever the decomposition sends it, and the run
//! must match one process.
#include <gtest/gtest.h>

#include <unordered_map>

#include "ics/plummer.hpp"
#include "integrate/simulation.hpp"
#include "mpi_test_util.hpp"

namespace virial::parallel::test {
namespace {

TEST(DistributedFieldGroups, AStarOnOneProcessGivesEveryProcessTheStarFields) {
  // Mutation: deciding the groups per process (no union in distribute())
  // makes the processes' records differ in size, and the exchange reads
  // garbage (or throws on the field sizes).
  const Communicator& comm = world();
  ParticleStore<3> ic = ics::plummer(600, 3);
  ic.hold(FieldGroup::Stars);
  ic.type[0] = ParticleType::Star;  // share_of gives particle 0 to process 0 alone
  ic.formation_time[0] = 0.375;
  ic.initial_mass[0] = 2 * ic.mass[0];
  integrate::SimulationParams p;
  p.hydro.enabled = false;
  p.gravity.softening = 0.05;
  integrate::Simulation<3> ref(p, ic, Box<3>::open(), 0.0);
  ref.start();
  ref.step_bins(0.5);
  ParticleStore<3> mine = share_of(ic, comm);
  if (comm.rank() != 0) mine.hold(FieldGroup::Stars, false);  // as read from a file without stars
  integrate::Simulation<3> sim(p, std::move(mine), Box<3>::open(), 0.0);
  sim.distribute(comm);
  EXPECT_TRUE(sim.store().holds(FieldGroup::Stars));
  sim.start();
  sim.step_bins(0.5);
  const ParticleStore<3>& s = sim.store();
  // The star wherever it is now, with its fields; every other particle's 0.
  std::uint64_t stars = 0;
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (s.type[i] != ParticleType::Star) {
      EXPECT_EQ(s.formation_time[i], 0.0);
      continue;
    }
    ++stars;
    EXPECT_EQ(s.id[i], ic.id[0]);
    EXPECT_EQ(s.formation_time[i], 0.375);
    EXPECT_EQ(s.initial_mass[i], 2 * ic.mass[0]);
  }
  EXPECT_EQ(comm.allreduce(stars, Op::Sum), 1u);
  // The orbits of one process (the locally essential tree reproduces its
  // arithmetic: 0 measured on 2 and 3 processes; the bound is round-off).
  const WorstDiff d = compare_by_id(s, ref.store(), 1.0);
  EXPECT_LT(d.pos, 1e-12);
  EXPECT_LT(d.vel, 1e-10);
}

}  // namespace
}  // namespace virial::parallel::test
