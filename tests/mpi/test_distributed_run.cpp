//! A Simulation shared by the test processes against the same simulation on
//! one process: an Evrard sphere (gas + tree self-gravity, open box), global
//! steps. Every process also runs the one-process reference itself (small N).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "ics/evrard.hpp"
#include "integrate/simulation.hpp"
#include "mpi_test_util.hpp"
#include "parallel/domain.hpp"
#include "parallel/halo.hpp"
#include "parallel/let_nodes.hpp"
#include "parallel/store_ops.hpp"
#include "parallel/unique_ids.hpp"

namespace virial::parallel::test {
namespace {

//! Runs `steps` steps (global, or of the time bins, segments of 0.05) on one
//! process and on all, comparing after each.
void evrard_against_one_process(bool bins, int steps, int leaf_size = 16, bool refit = false,
                                bool skew = false) {
  const Communicator& comm = world();
  ics::EvrardOptions o;
  o.n = 2000;
  auto ic = ics::evrard(o);
  if (skew) {
    // The particles of one octant (x, y, z > 0, an eighth of the sphere)
    // squeezed to 0.1 times their spread (1000 times denser): their steps are
    // several times shorter, and all this work lies in one top cell of the
    // curve, on one side of every cut.
    const Vec<3> c(0.4, 0.4, 0.4);
    for (std::size_t i = 0; i < ic.store.size(); ++i) {
      if (ic.store.pos[i].minCoeff() <= 0) continue;
      ic.store.pos[i] = c + 0.1 * (ic.store.pos[i] - c);
      ic.store.h[i] *= 0.1;
    }
  }
  const std::size_t n = ic.store.size();
  integrate::Simulation<3> ref(evrard_params(bins, leaf_size, refit), ic.store, ic.box, 0.0);
  ref.start();
  integrate::Simulation<3> sim(evrard_params(bins, leaf_size, refit), share_of(ic.store, comm),
                               ic.box, 0.0);
  sim.distribute(comm);
  EXPECT_EQ(sim.distributed(), comm.size() > 1);
  sim.start();
  double worst_e = 0, worst_p = 0;
  std::size_t fewest_active = n;
  WorstDiff worst;
  for (int step = 0; step <= steps; ++step) {
    if (step > 0 && bins) {
      // Segments of 0.05: a few bin steps each.
      const double target = 0.05 * (std::floor(ref.time() / 0.05 + 1e-9) + 1);
      const integrate::BinStep a = ref.step_bins(target), b = sim.step_bins(target);
      EXPECT_EQ(a.dt, b.dt);
      EXPECT_EQ(a.n_active, b.n_active);  // over all processes
      fewest_active = std::min(fewest_active, b.n_active);
      EXPECT_EQ(a.synchronised, b.synchronised);
    } else if (step > 0) {
      const double dt = ref.timestep();
      // The step is a global minimum: the same on every process.
      EXPECT_NEAR(sim.timestep(), dt, 1e-9 * dt);
      ref.step(dt);
      sim.step(dt);
    }
    const integrate::Conserved a = ref.conserved(), b = sim.conserved();
    const double e_scale = std::fabs(a.E_pot);
    worst_e =
        std::max({worst_e, std::fabs(a.E_kin - b.E_kin) / e_scale,
                  std::fabs(a.E_int - b.E_int) / e_scale, std::fabs(a.E_pot - b.E_pot) / e_scale});
    // Momenta relative to the sum of |m v| (they are ~0 themselves).
    double mv = 0;
    for (std::size_t i = 0; i < n; ++i) mv += ref.store().mass[i] * ref.store().vel[i].norm();
    for (int d = 0; d < 3; ++d)
      worst_p = std::max({worst_p, std::fabs(a.p[d] - b.p[d]) / std::max(mv, 1e-300),
                          std::fabs(a.L[d] - b.L[d]) / std::max(mv, 1e-300)});
    worst.take(compare_by_id(sim.store(), ref.store(), 1.0));  // R = 1
    // No particle lost or duplicated.
    EXPECT_EQ(sim.global_count(), n);
    EXPECT_NO_THROW(check_unique_ids(comm, std::span<const std::uint64_t>(sim.store().id), "run"));
  }
  if (comm.is_root())
    std::printf(
        "  %s, %d processes: worst |dE|/|E_pot| %.2e, momenta %.2e; per particle: pos %.2e, "
        "vel %.2e, acc %.2e, rho %.2e, entropy %.2e; fewest active %zu of %zu\n",
        bins ? "time bins" : "global steps", comm.size(), worst_e, worst_p, worst.pos, worst.vel,
        worst.acc, worst.rho, worst.entropy, fewest_active, n);
  // The bins are exercised: some steps move only part of the particles.
  if (bins) {
    EXPECT_LT(fewest_active, n / 2);
  }
  if (skew) {
    // The decomposition follows the work (force evaluations per unit time):
    // redone for imbalance between the rebuilds, and the lump's processes
    // then hold fewer particles than the others.
    const double here = static_cast<double>(sim.store().size());
    const Balance count = balance(comm, here);
    const std::uint64_t rebalances =
        comm.allreduce(std::uint64_t{sim.distributed_times().rebalances}, Op::Max);
    if (comm.is_root())
      std::printf(
          "  skewed: %llu rebalances, particles per process %.0f .. %.0f (mean %.0f); tree "
          "rebuilds %llu, one process %llu\n",
          static_cast<unsigned long long>(rebalances), count.min, count.max, count.mean,
          static_cast<unsigned long long>(sim.rebuilds()),
          static_cast<unsigned long long>(ref.rebuilds()));
    if (comm.size() > 1) {
      EXPECT_GT(rebalances, 0u);
      EXPECT_GT(count.max, 1.2 * count.mean);
    }
  }
  // Measured (2 and 3 processes): energies 3.6e-15 of |E_pot|, momenta 9e-16
  // of sum m |v| (the order of the sums over processes); every particle's
  // position, velocity, acceleration, density and entropy bit for bit equal
  // (0): the local trees, the ghosts' neighbour order and the locally
  // essential tree reproduce the one-process arithmetic. A requester box of
  // half the size (pseudo nodes a group would open) gives 1.5e-1 in acc and
  // 8e-5 in the energies; so the bounds below (30x the energies' round-off)
  // separate round-off from a wrong tree.
  EXPECT_LT(worst_e, 1e-13);
  EXPECT_LT(worst_p, 1e-13);
  EXPECT_LT(worst.pos, 1e-12);
  EXPECT_LT(worst.vel, 1e-10);
  EXPECT_LT(worst.acc, 1e-10);
  EXPECT_LT(worst.rho, 1e-12);
  EXPECT_LT(worst.entropy, 1e-12);
}

TEST(DistributedRun, EvrardGlobalStepsMatchOneProcess) {
  evrard_against_one_process(false, 6);
}

TEST(DistributedRun, EvrardTimeBinsMatchOneProcess) {
  evrard_against_one_process(true, 12);
}

// The run summary's split of the bytes sent (driver/distributed_summary):
// every ghost, ghost update, LET node and LET particle received was sent by
// another process inside the halo's or the LET's scope, so the sums over
// the processes of each part's bytes hold at least those records, and the
// parts fit in the total. Measured, Evrard 2000, 3 bin steps, on 2 (3)
// processes: halos 1.72e6 (3.67e6) B sent against 1.65e6 (3.52e6) B of
// ghost records and updates, 4 % more (the boxes and marks); the LET 9.44e5
// (2.23e6) B against 7.94e5 (1.65e6) B of nodes and particles (the
// summaries and requests); 2.66e6 of 3.05e6 (5.90e6 of 6.41e6) B in all.
// Without the halo's count in with_ghosts the halos give 4.45e5 B, without
// the LET's 0 B.
TEST(DistributedRun, SentBytesSplitHoldsTheHaloAndLetRecords) {
  const Communicator& comm = world();
  if (comm.size() == 1) GTEST_SKIP() << "no messages on one process";
  ics::EvrardOptions o;
  o.n = 2000;
  const auto ic = ics::evrard(o);
  integrate::Simulation<3> sim(evrard_params(true, 16, false), share_of(ic.store, comm), ic.box,
                               0.0);
  sim.distribute(comm);
  sim.start();
  for (int step = 0; step < 3 && sim.time() < 0.1; ++step) sim.step_bins(0.1);
  const integrate::DistributedTimes& d = sim.distributed_times();
  double v[7] = {static_cast<double>(d.halo_sent.bytes),
                 static_cast<double>(d.let_sent.bytes),
                 static_cast<double>(comm.traffic().bytes_sent),
                 static_cast<double>(d.ghosts * sizeof(GhostRecord<3>) +
                                     d.ghost_updates * sizeof(GhostUpdate)),
                 static_cast<double>(d.imported_nodes * sizeof(let_nodes::NodeRec) +
                                     d.imported_particles * sizeof(let_nodes::ParticleRec)),
                 static_cast<double>(d.halo_sent.messages),
                 static_cast<double>(d.let_sent.messages)};
  comm.allreduce(std::span<double>(v, 7), Op::Sum);
  if (comm.is_root())
    std::printf(
        "  sent: halos %.3g B in %.0f messages (records %.3g B), LET %.3g B in %.0f "
        "(records %.3g B), all %.3g B\n",
        v[0], v[5], v[3], v[1], v[6], v[4], v[2]);
  EXPECT_GT(v[3], 0);
  EXPECT_GT(v[4], 0);
  EXPECT_GE(v[0], v[3]);
  EXPECT_GE(v[1], v[4]);
  EXPECT_LE(v[0] + v[1], v[2]);
}

// Leaves of 4: walk groups shared by processes then hold domain cells with
// subtrees (more than a leaf, at most a group), which the owners send in full.
TEST(DistributedRun, EvrardSmallLeavesMatchOneProcess) {
  evrard_against_one_process(false, 3, 4);
}

// The default tree.rebuild_fraction: the trees are refitted between rebuilds,
// which all processes do together when one process alone would.
TEST(DistributedRun, EvrardRefitsMatchOneProcess) {
  evrard_against_one_process(true, 12, 16, true);
}

// Work off the curve's middle: the decomposition by work weights (measured
// cost x rate) and its redecomposition when a process's work exceeds the
// mean by 25 %, between the drift rebuilds (trees built at the build
// positions, then refitted), still give the one-process run. Measured: 2
// processes 1 rebalance (at 1.34 x the mean), particles per process 199 ..
// 1809; 3 processes 2 rebalances, 149 .. 1626; energies <= 3.1e-15, per
// particle <= 6.7e-16 (rho), acc 3.4e-16. (Squeezed to 0.2 with unit work
// weights, the 2-process work peaks at 1.248 x the mean: no rebalance.)
// Mutations: the rebalance's trees built at the current positions fail with
// 1.7e-2 in acc; shared walk groups given only their active particles' box
// fail on 3 processes with 1.2e-3. ~1.5 s of CPU per process count.
TEST(DistributedRun, SkewedWorkRebalancesAndMatchesOneProcess) {
  evrard_against_one_process(true, 12, 16, true, true);
}

// A periodic unit cube of 1000 particles (uniform plus a dense clump, small
// random velocities), global steps, against one process: gravity by Ewald
// summation (the tree at nearest images plus the table correction) or TreePM
// (short-range tree plus the mesh, here one mesh replicated on every process).
void periodic_box_against_one_process(const std::string& method, bool bins = false) {
  const Communicator& comm = world();
  const std::size_t n = 1000;
  ParticleStore<3> all = zeroed_store<3>(n, false);
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> U(0.0, 1.0);
  for (std::size_t i = 0; i < n; ++i) {
    all.id[i] = i + 1;
    all.type[i] = ParticleType::Collisionless;
    all.mass[i] = 1.0 / n;
    const double r = i % 3 == 0 ? 0.15 * std::pow(U(rng), 2.0) : -1;
    for (int d = 0; d < 3; ++d) {
      all.pos[i][d] = r >= 0 ? 0.9 + r * (2 * U(rng) - 1) : U(rng);  // the clump straddles x = 1
      all.pos[i][d] -= std::floor(all.pos[i][d]);
      all.vel[i][d] = 0.05 * (2 * U(rng) - 1);
    }
  }
  integrate::SimulationParams p;
  p.time.block_steps = bins;
  p.hydro.enabled = false;
  p.gravity.enabled = true;
  p.gravity.G = 1;
  p.gravity.softening = 0.01;
  p.gravity.theta = 0.5;
  p.gravity.periodic_method = method;
  p.tree.rebuild_fraction = 1e-12;
  const Box<3> box = Box<3>::cubic(1.0);
  integrate::Simulation<3> ref(p, all, box, 0.0);
  ref.start();
  integrate::Simulation<3> sim(p, share_of(all, comm), box, 0.0);
  sim.distribute(comm);
  sim.start();
  double worst_e = 0;
  WorstDiff worst;
  for (int step = 0; step <= (bins ? 8 : 3); ++step) {
    if (step > 0 && bins) {
      const double target = 0.05 * (std::floor(ref.time() / 0.05 + 1e-9) + 1);
      const integrate::BinStep a = ref.step_bins(target), b = sim.step_bins(target);
      EXPECT_EQ(a.dt, b.dt);
      EXPECT_EQ(a.n_active, b.n_active);
    } else if (step > 0) {
      const double dt = ref.timestep();
      EXPECT_NEAR(sim.timestep(), dt, 1e-9 * dt);
      ref.step(dt);
      sim.step(dt);
    }
    const integrate::Conserved a = ref.conserved(), b = sim.conserved();
    worst_e = std::max({worst_e, std::fabs(a.E_kin - b.E_kin) / std::fabs(a.E_pot),
                        std::fabs(a.E_pot - b.E_pot) / std::fabs(a.E_pot)});
    worst.take(compare_by_id(sim.store(), ref.store(), 1.0));  // the box's side
    EXPECT_EQ(sim.global_count(), n);
  }
  if (comm.is_root())
    std::printf(
        "  periodic box (%s%s), %d processes: worst |dE|/|E_pot| %.2e; per particle: pos "
        "%.2e, vel %.2e, acc %.2e\n",
        method.c_str(), bins ? ", time bins" : "", comm.size(), worst_e, worst.pos, worst.vel,
        worst.acc);
  // Measured: see docs/notes/parallel.md; bounds as for the Evrard sphere.
  EXPECT_LT(worst_e, 1e-13);
  EXPECT_LT(worst.pos, 1e-12);
  EXPECT_LT(worst.vel, 1e-10);
  EXPECT_LT(worst.acc, 1e-10);
}

TEST(DistributedRun, PeriodicEwaldBoxMatchesOneProcess) {
  periodic_box_against_one_process("ewald");
}

TEST(DistributedRun, PeriodicTreePmBoxMatchesOneProcess) {
  periodic_box_against_one_process("treepm");
}

// TreePM with time bins: the mesh on its own PM step, solved by all
// processes together at the step's ends.
TEST(DistributedRun, PeriodicTreePmTimeBinsMatchOneProcess) {
  periodic_box_against_one_process("treepm", true);
}

}  // namespace
}  // namespace virial::parallel::test
