//! Sinks on several processes against one process (integrate/distributed_sinks.cpp):
//! a cold collapsing lattice ball (tests/support/cold_ball.hpp, as in
//! tests/unit/integrate/test_sink_run.cpp) forms sinks and they accrete; every process also runs
//! the one-process reference itself (552 particles; the whole file takes
//! ~1.5 s of one core per process on 3 processes).
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <unordered_map>

#include "cold_ball.hpp"
#include "integrate/distributed_sinks.hpp"
#include "integrate/simulation.hpp"
#include "mpi_test_util.hpp"
#include "parallel/store_ops.hpp"
#include "parallel/unique_ids.hpp"
#include "sph/kernels.hpp"
#include "tree/octree.hpp"

namespace virial::parallel::test {
namespace {

//! The cold lattice ball (tests/support/cold_ball.hpp) with a first guess of
//! the kernel support (~50 neighbours): with h = 0 the first density pass on
//! several processes sends no ghosts (the halo is sized by h) and converges
//! on the local particles alone.
ParticleStore<3> ball() {
  return test_support::cold_lattice_ball(0.45);
}

integrate::SimulationParams sink_params(bool bins) {
  integrate::SimulationParams p;
  p.time.block_steps = bins;
  p.hydro.eos = "isothermal";
  p.hydro.sound_speed = 0.03;
  p.gravity.softening = 0.02;
  p.sinks.enabled = true;
  p.sinks.density_threshold = 0.3;  // the ball starts at 0.24
  p.sinks.accretion_radius = 0.3;
  // Trees rebuilt at every step: then the gas and gravity on several
  // processes are the one-process values bit for bit (test_distributed_run.cpp),
  // and so is everything the sinks do. With refits the forces differ at
  // round-off (1e-16 from the first step), which the collapse amplifies
  // (measured: 4e-6 of |a| after 37 steps, a different accretion history).
  p.tree.rebuild_fraction = 1e-12;
  return p;
}

//! Largest position and mass differences of this process's sinks from the
//! reference's sinks of the same ID (over all processes), and the sinks'
//! count over all processes.
struct SinkDiff {
  double pos = 0, mass = 0, vel = 0;
  std::uint64_t count = 0, unmatched = 0;
};
SinkDiff compare_sinks(const ParticleStore<3>& s, const ParticleStore<3>& ref) {
  std::unordered_map<std::uint64_t, std::size_t> at;
  for (std::size_t i = 0; i < ref.size(); ++i)
    if (ref.type[i] == ParticleType::Sink) at[ref.id[i]] = i;
  SinkDiff d;
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (s.type[i] != ParticleType::Sink) continue;
    ++d.count;
    const auto it = at.find(s.id[i]);
    if (it == at.end()) {
      ++d.unmatched;
      continue;
    }
    const std::size_t j = it->second;
    d.pos = std::max(d.pos, (s.pos[i] - ref.pos[j]).norm());  // R = 1
    d.vel = std::max(d.vel, (s.vel[i] - ref.vel[j]).norm());  // |v| ~ 1
    d.mass = std::max(d.mass, std::fabs(s.mass[i] / ref.mass[j] - 1));
  }
  const Communicator& comm = world();
  double v[3] = {d.pos, d.mass, d.vel};
  comm.allreduce(std::span<double>(v, 3), Op::Max);
  std::uint64_t c[2] = {d.count, d.unmatched};
  comm.allreduce(std::span<std::uint64_t>(c, 2), Op::Sum);
  return {v[0], v[1], v[2], c[0], c[1]};
}

void sinks_against_one_process(bool bins, bool periodic = false) {
  const Communicator& comm = world();
  ParticleStore<3> ic = ball();
  // Periodic: the ball centred on a corner of a cube of side 3 (Ewald
  // gravity), so groups and accretion straddle the faces (nearest images).
  const Box<3> box = periodic ? Box<3>::cubic(3.0) : Box<3>::open();
  for (auto& x : ic.pos) x = box.wrap(x);
  integrate::SimulationParams p = sink_params(bins);
  if (periodic) p.gravity.periodic_method = "ewald";
  integrate::Simulation<3> ref(p, ic, box, 0.0);
  ref.start();
  integrate::Simulation<3> sim(p, share_of(ic, comm), box, 0.0);
  sim.distribute(comm);
  sim.start();
  const integrate::Conserved c0 = ref.conserved();
  double worst_m = 0, worst_p = 0, worst_e = 0;
  SinkDiff worst;
  int after = 0;  // steps since the first sink formed
  for (int step = 0; step < 400 && after < 30; ++step) {
    if (bins) {
      const double target = 0.02 * (std::floor(ref.time() / 0.02 + 1e-9) + 1);
      const integrate::BinStep a = ref.step_bins(target), b = sim.step_bins(target);
      ASSERT_EQ(a.too_short, 0.0);
      EXPECT_EQ(a.dt, b.dt);
      EXPECT_EQ(a.n_active, b.n_active);
    } else {
      const double dt = ref.timestep();
      // The sinks' orbital criterion over all processes (and the accelerations'
      // round-off: measured below 1e-15 relative).
      EXPECT_NEAR(sim.timestep(), dt, 1e-12 * dt);
      ref.step(dt);
      sim.step(dt);
    }
    ASSERT_EQ(sim.sinks_formed(), ref.sinks_formed()) << "step " << step;
    ASSERT_EQ(sim.sink_accretions(), ref.sink_accretions()) << "step " << step;
    // No particle lost or duplicated: the same count, unique IDs.
    ASSERT_EQ(sim.global_count(), ref.store().size());
    EXPECT_NO_THROW(
        check_unique_ids(comm, std::span<const std::uint64_t>(sim.store().id), "sinks"));
    const SinkDiff d = compare_sinks(sim.store(), ref.store());
    ASSERT_EQ(d.count, ref.store().count(ParticleType::Sink));
    ASSERT_EQ(d.unmatched, 0u);  // the new sinks have the one-process IDs
    worst.pos = std::max(worst.pos, d.pos);
    worst.mass = std::max(worst.mass, d.mass);
    worst.vel = std::max(worst.vel, d.vel);
    const integrate::Conserved a = ref.conserved(), b = sim.conserved();
    worst_m = std::max({worst_m, std::fabs(b.mass - c0.mass), std::fabs(a.mass - c0.mass)});
    for (int k = 0; k < 3; ++k) worst_p = std::max(worst_p, std::fabs(a.p[k] - b.p[k]));
    worst_e = std::max(worst_e, std::fabs(a.E_tot() - b.E_tot()) / std::fabs(a.E_pot));
    if (ref.sinks_formed() > 0) ++after;
  }
  if (comm.is_root())
    std::printf(
        "  sinks (%s%s), %d processes: %llu sinks, %llu accretions, %zu particles left; worst "
        "against one process: sink pos %.2e, vel %.2e, mass %.2e, momentum %.2e, |dE|/|E_pot| "
        "%.2e; |M - M0| %.2e\n",
        bins ? "time bins" : "global steps", periodic ? ", periodic" : "", comm.size(),
        static_cast<unsigned long long>(ref.sinks_formed()),
        static_cast<unsigned long long>(ref.sink_accretions()), ref.store().size(), worst.pos,
        worst.vel, worst.mass, worst_p, worst_e, worst_m);
  // The test is exercised: sinks formed and accreted gas afterwards.
  ASSERT_GE(ref.sinks_formed(), 1u);
  EXPECT_GE(ref.sink_accretions(), 1u);
  // Measured (2 and 3 processes; global steps: 13 sinks, 199 accretions;
  // time bins: 10 sinks, 214 accretions; periodic: 9 sinks, 233 accretions):
  // every sink's position, velocity and
  // mass bit for bit the one-process values (0), momentum 2.4e-16 and
  // |dE| / |E_pot| 1.9e-15 (the sums over processes), |M - M0| 4e-15 on one
  // process and on several (the absorptions' round-off). Mutations, 2
  // processes, global steps: a group's members taken only from the
  // candidate's own process gives 4 sinks instead of 12 at the first
  // creation; gathering the gas within r_acc / 2 of active sinks instead of
  // r_acc gives 95 accretions instead of 98 (both fail the ASSERTs above).
  // Not caught here: gathering the candidates' gas within r_acc instead of
  // 2 r_acc (a new sink accreting, in the pass that made it, gas of another
  // process beyond r_acc of its candidate) did not change this run: the
  // hand-made test at the end of this file catches it. The
  // bounds leave room for round-off only; one particle misassigned moves a
  // sink's mass by ~1/500.
  EXPECT_LT(worst.pos, 1e-12);
  EXPECT_LT(worst.vel, 1e-10);
  EXPECT_LT(worst.mass, 1e-13);
  EXPECT_LT(worst_p, 1e-13);
  EXPECT_LT(worst_e, 1e-12);
  EXPECT_LT(worst_m, 1e-13);  // mass conserved through creation and accretion (round-off)
}

TEST(DistributedSinks, CollapseGlobalStepsMatchesOneProcess) {
  sinks_against_one_process(false);
}

TEST(DistributedSinks, CollapseTimeBinsMatchesOneProcess) {
  sinks_against_one_process(true);
}

TEST(DistributedSinks, PeriodicCollapseMatchesOneProcess) {
  sinks_against_one_process(false, true);
}

}  // namespace
}  // namespace virial::parallel::test

namespace virial::parallel::test {
namespace {

//! One gas particle with the fields the creation test reads, the rest zero.
void put_gas(ParticleStore<3>& s, std::uint64_t id, const Vec<3>& x, double m, double rho) {
  ParticleStore<3> one = zeroed_store<3>(1, true);
  one.id[0] = id;
  one.type[0] = ParticleType::Gas;
  one.pos[0] = x;
  one.mass[0] = m;
  one.rho[0] = rho;
  one.h[0] = 0.29;  // below r_acc: resolved, the members at 0.25 its neighbours
  one.grad_h[0] = 1;
  one.div_v[0] = -1;    // converging
  one.acc[0] = -x;      // and accelerating inwards: div a < 0
  one.u[0] = 1e-6;      // cold: alpha ~ 0
  one.pressure[0] = 0;  // (Evolved thermal energy: u)
  append_store(s, one);
}

// A new sink accretes, in the pass that made it, gas of another process that
// lies beyond r_acc of its candidate but within r_acc of the sink (the group's
// centre of mass): the reason the candidates' balls have radius 2 r_acc.
// Candidate (ID 1, densest) at 0 and three heavy members at x ~ 0.25 on
// process 0; the particle (ID 5) at x = 0.45 (0.45 > r_acc = 0.3 from the
// candidate, 0.26 from the centre of mass x = 0.19) on the last process.
TEST(DistributedSinks, NewSinkAccretesAnotherProcessesGasBeyondItsCandidatesRadius) {
  const Communicator& comm = world();
  const int last = comm.size() - 1;
  ParticleStore<3> all;
  all.resize(0, FieldGroups{FieldGroup::Gas, FieldGroup::Sinks});
  put_gas(all, 1, Vec<3>(0, 0, 0), 1, 10);
  put_gas(all, 2, Vec<3>(0.25, 0.05, 0), 1, 5);
  put_gas(all, 3, Vec<3>(0.25, -0.05, 0), 1, 5);
  put_gas(all, 4, Vec<3>(0.25, 0, 0.05), 1, 5);
  put_gas(all, 5, Vec<3>(0.45, 0, 0), 0.5, 0.5);
  put_gas(all, 6, Vec<3>(3, 3, 3), 0.5, 0.5);  // far: every process has a particle
  put_gas(all, 7, Vec<3>(-3, 3, 3), 0.5, 0.5);
  const int owner[] = {0, 0, 0, 0, last, last, comm.size() > 2 ? 1 : 0};
  ParticleStore<3> mine;
  mine.resize(0, FieldGroups{FieldGroup::Gas, FieldGroup::Sinks});
  for (std::size_t i = 0; i < all.size(); ++i)
    if (owner[i] == comm.rank())
      append_store(mine,
                   select_rows(all, std::vector<std::uint32_t>{static_cast<std::uint32_t>(i)}));
  sinks::SinkParams p;
  p.enabled = true;
  p.density_threshold = 6;  // the members (5) are no candidates: no balls of their own
  p.accretion_radius = 0.3;
  const sinks::Physics g{1, 0.01, sinks::ThermalEnergy::Evolved, &sph::CubicSpline<3>::dW_dr};
  const Box<3> box = Box<3>::open();
  // One process: the whole set.
  ParticleStore<3> ref = all;
  const auto ref_tree = tree::build(ref, box, tree::TreeParams{4, 0});
  const sinks::SinkPass a = sinks::form_and_accrete(ref, ref_tree, box, p, g, {});
  // All processes.
  const auto tree = tree::build(mine, box, tree::TreeParams{4, 0});
  const sinks::SinkPass b = integrate::distributed_sink_pass(comm, mine, tree, box, p, g, {});
  // Measured: one sink (ID 1) of mass 4.5 on one process and on all, the
  // particle at 0.45 accreted. Mutation: balls of r_acc around candidates
  // instead of 2 r_acc fail on 1, 2 and 3 processes (nothing accreted, 3
  // removed instead of 4, sink mass 4).
  EXPECT_EQ(a.formed, 1u);
  EXPECT_EQ(a.accreted, 1u);
  EXPECT_EQ(b.formed, a.formed);
  EXPECT_EQ(b.accreted, a.accreted);
  EXPECT_EQ(b.removed, a.removed);
  double m_sink = 0;
  std::uint64_t n = mine.size(), sinks_here = 0;
  for (std::size_t i = 0; i < mine.size(); ++i)
    if (mine.type[i] == ParticleType::Sink) {
      EXPECT_EQ(mine.id[i], 1u);
      m_sink += mine.mass[i];
      ++sinks_here;
    }
  m_sink = comm.allreduce(m_sink, Op::Sum);
  EXPECT_EQ(comm.allreduce(sinks_here, Op::Sum), 1u);
  EXPECT_EQ(comm.allreduce(n, Op::Sum), ref.size());
  EXPECT_NEAR(m_sink, 4.5, 1e-15);
}

}  // namespace
}  // namespace virial::parallel::test
