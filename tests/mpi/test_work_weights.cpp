//! The decomposition by measured work (store.force_cost, integrate/
//! distributed.cpp's work_weights): the costs do not depend on the process
//! count, cutting by them balances the work where cutting by counts does not,
//! the rebalance of global steps follows them without changing the physics,
//! and a run restarted from its checkpoint pieces cuts as the uninterrupted one.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <random>
#include <unordered_map>

#include "ics/evrard.hpp"
#include "integrate/simulation.hpp"
#include "io/checkpoint.hpp"
#include "mpi_test_util.hpp"
#include "parallel/domain.hpp"
#include "parallel/exchange.hpp"
#include "parallel/store_ops.hpp"

namespace virial::parallel::test {
namespace {

//! A sparse background of collisionless particles (half of them, in the
//! unit cube) and a dense clump of gas (half, within 0.04 of (0.8, 0.8,
//! 0.8), ~1e4 times denser), at rest, cold: a gas particle's force costs its
//! walk plus ~50 SPH pairs of sph::kPairCost, several times a collisionless
//! one's walk (the walk alone costs about the same in the clump and out: the
//! opening criterion is scale-free). The clump lies in the curve's last
//! octant (Morton keys), on one side of every cut by counts.
ParticleStore<3> clump_and_background(std::size_t n) {
  ParticleStore<3> s = zeroed_store<3>(n, true);
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> U(0.0, 1.0);
  for (std::size_t i = 0; i < n; ++i) {
    const bool gas = i % 2 == 0;
    s.id[i] = i + 1;
    s.type[i] = gas ? ParticleType::Gas : ParticleType::Collisionless;
    s.mass[i] = 1.0 / static_cast<double>(n);
    s.u[i] = gas ? 0.05 : 0.0;
    // A first guess of h (~50 neighbours in the clump's mean density): the
    // distributed density pass repeats with a wider halo only for particles
    // whose h grew beyond its margin, and h = 0 has no growth to measure.
    s.h[i] = gas ? 0.016 : 0.0;
    for (int d = 0; d < 3; ++d) s.pos[i][d] = gas ? 0.8 + 0.04 * (2 * U(rng) - 1) : U(rng);
  }
  return s;
}

integrate::SimulationParams gravity_params() {
  integrate::SimulationParams p;
  p.hydro.enabled = true;
  p.hydro.gamma = 5.0 / 3;
  p.hydro.n_ngb = 50;
  p.gravity.enabled = true;
  p.gravity.G = 1;
  p.gravity.softening = 0.005;
  p.gravity.theta = 0.5;
  return p;
}

//! This process's share of `cost` when `store` is cut by `weights` (a copy).
double cost_when_cut(const ParticleStore<3>& store, const Box<3>& box, bool by_cost) {
  const Communicator& comm = world();
  ParticleStore<3> s = store;
  const Domain<3> d = decompose(
      comm, s, box, by_cost ? std::span<const double>(s.force_cost) : std::span<const double>{});
  redistribute(comm, d, s);
  double sum = 0;
  for (const double c : s.force_cost) sum += c;
  return sum;
}

// The measured costs cut the domains into equal work, the counts do not.
// Measured (3000 particles; costs 120 .. 733 interactions, the clump's
// ~2.3x the background's): by counts max / mean of the per-process cost
// 1.30 on 2 processes, 1.36 on 3; by the costs 1.0003 and 1.0005 (the
// heaviest particle's share). After one global step with refits the
// rebalance (global steps too) has cut by the costs along coarse cells
// within the simulation's 1 % cut tolerance: 1.0043 / 1.0042. The
// bounds (1.15 against 1.01) separate the two cuts; a work_weights() that
// ignored the costs (the rate only) keeps 1.30 and fails. Positions and
// accelerations after the rebalance against one process: 0 / 0 (2 and 3
// processes; bounds as DistributedRun's). ~0.6 s of CPU per process count.
TEST(WorkWeights, MeasuredCostBalancesWhereCountsDoNot) {
  const Communicator& comm = world();
  const std::size_t n = 3000;
  const ParticleStore<3> all = clump_and_background(n);
  const Box<3> box = Box<3>::open();
  integrate::Simulation<3> ref(gravity_params(), all, box, 0.0);
  ref.start();
  integrate::Simulation<3> sim(gravity_params(), share_of(all, comm), box, 0.0);
  sim.distribute(comm);
  sim.start();  // cut by counts: nothing is measured before the first forces

  // Every particle's cost, bit for bit the one-process walk's (the locally
  // essential tree gives the one-process interaction lists).
  std::unordered_map<std::uint64_t, double> ref_cost;
  double lo = 1e300, hi = 0;
  for (std::size_t i = 0; i < ref.store().size(); ++i) {
    ref_cost[ref.store().id[i]] = ref.store().force_cost[i];
    lo = std::min(lo, ref.store().force_cost[i]);
    hi = std::max(hi, ref.store().force_cost[i]);
  }
  std::uint64_t differ = 0;
  for (std::size_t i = 0; i < sim.store().size(); ++i)
    differ += sim.store().force_cost[i] != ref_cost.at(sim.store().id[i]);
  EXPECT_EQ(comm.allreduce(differ, Op::Sum), 0u);
  EXPECT_GT(lo, 0.0);
  const double by_count = balance(comm, cost_when_cut(sim.store(), box, false)).imbalance();
  const double by_cost = balance(comm, cost_when_cut(sim.store(), box, true)).imbalance();

  // One global step with refits: the rebalance follows the measured costs.
  const double dt = 0.25 * ref.timestep();
  ref.step(dt);
  sim.step(dt);
  double here = 0;
  for (const double c : sim.store().force_cost) here += c;
  const double after = balance(comm, here).imbalance();
  const std::uint64_t rebalances =
      comm.allreduce(std::uint64_t{sim.distributed_times().rebalances}, Op::Max);
  std::unordered_map<std::uint64_t, std::size_t> at;
  for (std::size_t i = 0; i < ref.store().size(); ++i) at[ref.store().id[i]] = i;
  double d_pos = 0, d_acc = 0;
  for (std::size_t i = 0; i < sim.store().size(); ++i) {
    const std::size_t j = at.at(sim.store().id[i]);
    d_pos = std::max(d_pos, (sim.store().pos[i] - ref.store().pos[j]).norm());
    d_acc = std::max(d_acc,
                     (sim.store().acc[i] - ref.store().acc[j]).norm() / ref.store().acc[j].norm());
  }
  d_pos = comm.allreduce(d_pos, Op::Max);
  d_acc = comm.allreduce(d_acc, Op::Max);
  if (comm.is_root())
    std::printf(
        "  %d processes: costs %.0f .. %.0f; per-process cost max/mean cut by counts %.4f, by "
        "costs %.4f; after a step %.4f (%llu rebalances); pos %.2e, acc %.2e\n",
        comm.size(), lo, hi, by_count, by_cost, after, static_cast<unsigned long long>(rebalances),
        d_pos, d_acc);
  EXPECT_LT(d_pos, 1e-12);
  EXPECT_LT(d_acc, 1e-10);
  if (comm.size() == 1) return;
  EXPECT_GT(by_count, 1.15);
  EXPECT_LT(by_cost, 1.01);
  EXPECT_GE(rebalances, 1u);
  EXPECT_LT(after, 1.01);
}

// A folder per process (checkpoint pieces), removed at the end.
class PieceDir {
 public:
  PieceDir() {
    auto pid = static_cast<std::int64_t>(::getpid());
    world().broadcast_bytes(&pid, sizeof pid, 0);
    path_ = std::filesystem::temp_directory_path() /
            ("virial_mpi_costs_" + std::to_string(pid) + "_" + std::to_string(world().rank()));
    std::filesystem::remove_all(path_);
  }
  ~PieceDir() { std::filesystem::remove_all(path_); }
  std::string str() const { return path_.string(); }

 private:
  std::filesystem::path path_;
};

//! Time bins, the default rebuild fraction: rebalances between rebuilds.
integrate::SimulationParams evrard_bins() {
  return evrard_params(true, 16, true);
}

void bin_step(integrate::Simulation<3>& s) {
  s.step_bins(0.05 * (std::floor(s.time() / 0.05 + 1e-9) + 1));
}

// The costs are particle fields in the checkpoint: a run stopped and
// restarted from its pieces holds the same particles on each process, in the
// same order, with the same costs, through the decompositions that follow
// (rebuilds and rebalances, cut by cost x rate). The skewed Evrard sphere of
// DistributedRun (an octant 1000 times denser). Measured: 2 processes 2
// decompositions after the restart, 3 processes 2; zeroing the restored
// costs (the format-4 fallback) changes the cut of the next one. ~1.2 s of
// CPU per process count.
TEST(WorkWeights, RestartCutsAsTheUninterruptedRun) {
  const Communicator& comm = world();
  ics::EvrardOptions o;
  o.n = 2000;
  auto ic = ics::evrard(o);
  const Vec<3> c(0.4, 0.4, 0.4);
  for (std::size_t i = 0; i < ic.store.size(); ++i) {
    if (ic.store.pos[i].minCoeff() <= 0) continue;
    ic.store.pos[i] = c + 0.1 * (ic.store.pos[i] - c);
    ic.store.h[i] *= 0.1;
  }
  integrate::Simulation<3> whole(evrard_bins(), share_of(ic.store, comm), ic.box, 0.0);
  whole.distribute(comm);
  whole.start();
  for (int k = 0; k < 4; ++k) bin_step(whole);

  PieceDir dir;
  io::CheckpointState st;
  st.time = whole.time();
  st.params_toml = "x";
  io::write_checkpoint(dir.str(), whole.store(), whole.box(), st);
  ParticleStore<3> piece;
  Box<3> box;
  const io::CheckpointState got = io::read_checkpoint(dir.str(), piece, box);
  integrate::Simulation<3> resumed(evrard_bins(), std::move(piece), box, got.time);
  resumed.distribute(comm);
  resumed.set_timeline(whole.timeline());
  resumed.resume();

  const auto decompositions = [](const integrate::Simulation<3>& s) {
    return s.distributed_times().decompositions;
  };
  const std::uint64_t d0 = decompositions(whole);
  std::uint64_t differ = 0;
  for (int k = 0; k < 10; ++k) {
    bin_step(whole);
    bin_step(resumed);
    const ParticleStore<3>&a = whole.store(), &b = resumed.store();
    differ += a.size() != b.size();
    for (std::size_t i = 0; i < std::min(a.size(), b.size()); ++i)
      differ += a.id[i] != b.id[i] ||
                std::memcmp(&a.force_cost[i], &b.force_cost[i], sizeof(double)) != 0 ||
                a.pos[i] != b.pos[i];
  }
  const std::uint64_t after = comm.allreduce(std::uint64_t{decompositions(whole) - d0}, Op::Max);
  EXPECT_EQ(comm.allreduce(differ, Op::Sum), 0u);
  if (comm.is_root())
    std::printf("  %d processes: %llu decompositions after the restart\n", comm.size(),
                static_cast<unsigned long long>(after));
  if (comm.size() > 1) {
    EXPECT_GE(after, 1u);
  }
}

}  // namespace
}  // namespace virial::parallel::test
