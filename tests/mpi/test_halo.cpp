//! SPH halos with 1, 2 and 3 processes: the density (and h, grad-h, div v,
//! curl v) of a distributed Sod-like periodic gas, computed on each process
//! over its particles plus the ghosts, equals the one-process result.
#include <gtest/gtest.h>

#include <cmath>
#include <unordered_map>

#include "mpi_test_util.hpp"
#include "parallel/domain.hpp"
#include "parallel/exchange.hpp"
#include "parallel/halo.hpp"
#include "sph/hydro_solver.hpp"
#include "tree/octree.hpp"

namespace virial::parallel {
namespace {

using test::world;

// The ghosts of every gas particle of this process, whole records: the
// routes of target_halo (all gas as targets, the local tree in the global
// root cell, as the distributed SPH passes find them) sent by send_copies.
ParticleStore<3> ghosts_of_all_gas(const Communicator& c, const Domain<3>& dom, ParticleStore<3>& s,
                                   const Box<3>& box, double margin) {
  const auto tree = tree::build_in_cell(s, tree::TreeParams{}, dom.root.lo, dom.root.size);
  const TargetHalo th = target_halo(c, s, tree, box, {}, margin);
  return send_copies(c, s, th.routes.idx, th.routes.dest);
}

// Periodic unit box: a jittered lattice of spacing a for x < 0.5 and 2a for
// x >= 0.5 (density contrast 8, as a 3D Sod tube's), equal masses, h the
// lattice's for n_ngb neighbours, random small velocities.
ParticleStore<3> sod_like(int n_side, double n_ngb) {
  ParticleStore<3> s;
  std::mt19937_64 rng(21);
  std::uniform_real_distribution<double> U(-1, 1);
  std::vector<Vec<3>> pos;
  std::vector<double> h;
  for (int half = 0; half < 2; ++half) {
    const double a = (half == 0 ? 1.0 : 2.0) / n_side;
    const int nx = static_cast<int>(std::lround(0.5 / a)),
              ny = static_cast<int>(std::lround(1 / a));
    for (int i = 0; i < nx; ++i)
      for (int j = 0; j < ny; ++j)
        for (int k = 0; k < ny; ++k) {
          pos.emplace_back(0.5 * half + (i + 0.5 + 0.1 * U(rng)) * a, (j + 0.5 + 0.1 * U(rng)) * a,
                           (k + 0.5 + 0.1 * U(rng)) * a);
          h.push_back(a * std::cbrt(n_ngb / (4.0 * M_PI / 3.0)));
        }
  }
  s.resize(pos.size(), true);
  s.for_each_field([](const FieldInfo&, auto& v) {
    using T = typename std::decay_t<decltype(v)>::value_type;
    for (auto& x : v) {
      if constexpr (std::is_arithmetic_v<T> || std::is_enum_v<T>)
        x = T{};
      else
        x.setZero();
    }
  });
  for (std::size_t i = 0; i < pos.size(); ++i) {
    s.pos[i] = pos[i];
    s.h[i] = h[i];
    s.id[i] = i;
    s.type[i] = ParticleType::Gas;
    s.mass[i] = 1.0 / pos.size();
    s.u[i] = 1.0;
    s.vel[i] = Vec<3>(U(rng), U(rng), U(rng)) * 0.1;
  }
  return s;
}

// The worst relative difference of rho, h, f, div v and |curl v| between the
// distributed and the one-process computation.
// from_converged: the distributed run starts from the one-process h (an open
// box's corner particles double their h, beyond any fixed halo margin).
double distributed_density_difference(const Box<3>& box, bool from_converged, bool global_root) {
  const auto& c = world();
  const auto solver = sph::make_hydro_solver<3>(sph::HydroParams{});
  auto all = sod_like(24, solver->params().n_ngb);
  // One process: the whole set.
  auto ref = all;
  auto tree_ref = tree::build(ref, box, tree::TreeParams{});
  solver->density(ref, tree_ref, box);
  std::vector<std::size_t> at(all.size());
  for (std::size_t i = 0; i < ref.size(); ++i) at[ref.id[i]] = i;
  if (from_converged) {
    // Both runs start from the converged h, so that each particle's
    // neighbour list (its candidates within 1.08 h) is the same in both:
    // the sums in lanes (sph/neighbour_sums.hpp) depend on the list's order.
    for (std::size_t i = 0; i < all.size(); ++i) all.h[i] = ref.h[at[i]];
    ref = all;
    tree_ref = tree::build(ref, box, tree::TreeParams{});
    solver->density(ref, tree_ref, box);
    for (std::size_t i = 0; i < ref.size(); ++i) at[ref.id[i]] = i;
  }
  // Distributed: domains, ghosts within 1.5 h, density of the local particles only.
  auto s = test::share_of(all, c);
  const auto dom = decompose<3>(c, s, box);
  redistribute(c, dom, s);
  const auto ghosts = ghosts_of_all_gas(c, dom, s, box, 0.5);
  std::vector<std::uint8_t> local_id(all.size(), 0);
  for (auto id : s.id) local_id[id] = 1;
  std::size_t bad_ghost = 0;
  for (auto id : ghosts.id) bad_ghost += local_id[id];
  EXPECT_EQ(bad_ghost, 0u) << "a ghost of a particle this process owns";
  auto work = s;
  test::append(work, ghosts);
  // The local tree in the global root cell (the one-process tree's), so the
  // neighbours come in the same key order.
  const auto tree = global_root
                        ? tree::build_in_cell(work, tree::TreeParams{}, dom.root.lo, dom.root.size)
                        : tree::build(work, box, tree::TreeParams{});
  std::vector<std::uint8_t> active(work.size());
  for (std::size_t i = 0; i < work.size(); ++i) active[i] = local_id[work.id[i]];
  solver->density(work, tree, box, active);
  double worst = 0;  // largest relative difference of rho, h, f, div v, |curl v|
  std::size_t n_local = 0, grew = 0;
  for (std::size_t i = 0; i < work.size(); ++i) {
    if (!active[i]) continue;
    ++n_local;
    const std::size_t j = at[work.id[i]];
    const auto rel = [](double a, double b) {
      return std::abs(a - b) / std::max(std::abs(b), 1e-300);
    };
    worst = std::max({worst, rel(work.rho[i], ref.rho[j]), rel(work.h[i], ref.h[j]),
                      rel(work.grad_h[i], ref.grad_h[j])});
    // div v and curl v are differences of O(1) terms: relative to the velocity scale / h.
    const double scale = 0.1 / ref.h[j];
    worst = std::max({worst, std::abs(work.div_v[i] - ref.div_v[j]) / scale,
                      std::abs(work.curl_v[i] - ref.curl_v[j]) / scale});
    grew += ref.h[j] > 1.5 * all.h[ref.id[j]];
  }
  EXPECT_EQ(grew, 0u) << "h grew beyond the halo's reach: the test set-up is wrong";
  EXPECT_EQ(c.allreduce(std::uint64_t{n_local}, Op::Sum), all.size());
  worst = c.allreduce(worst, Op::Max);
  const auto n_ghosts = c.allreduce(std::uint64_t{ghosts.size()}, Op::Sum);
  if (c.is_root())
    std::printf("halo (%s): %zu particles, %llu ghosts in all, worst relative difference %.3g\n",
                box.periodic ? "periodic" : "open", all.size(),
                static_cast<unsigned long long>(n_ghosts), worst);
  return worst;
}

TEST(Halo, DensityOfDistributedGasEqualsOneProcess) {
  // Measured: 0 (bitwise) with 1, 2 and 3 processes: in the periodic box the
  // local trees have the global root cell, so neighbours are summed in the
  // same (key) order; other orders would differ by round-off (~1e-15), hence
  // 1e-12, while one missing ghost changes rho by ~1e-2 (one of ~57 neighbours).
  const double worst = distributed_density_difference(Box<3>::cubic(1.0), false, false);
  EXPECT_LE(worst, 1e-12);
  EXPECT_EQ(worst, 0.0);
}

TEST(Halo, DensityInAnOpenBoxEqualsOneProcessToRoundOff) {
  // Open box, local trees in their own root cells: the neighbour order, and
  // the last bits, differ. Measured 4.1e-15 (2 and 3 processes).
  const double worst = distributed_density_difference(Box<3>::open(), true, false);
  EXPECT_LE(worst, 1e-12);
  if (world().size() == 1) {
    EXPECT_EQ(worst, 0.0);
  }
}

TEST(Halo, DensityInAnOpenBoxWithTheGlobalRootCellIsBitwise) {
  // Local trees in the global root cell (tree::build_in_cell): measured 0.
  EXPECT_EQ(distributed_density_difference(Box<3>::open(), true, true), 0.0);
}

// Ghosts: gas only, none from this process, each once.
TEST(Halo, GhostsAreForeignGasOnce) {
  const auto& c = world();
  auto all = test::global_set<3>(3000, 31);
  for (auto& h : all.h) h = 0.05;
  const Box<3> box = Box<3>::open();
  auto s = test::share_of(all, c);
  const auto dom = decompose<3>(c, s, box);
  redistribute(c, dom, s);
  const auto g = ghosts_of_all_gas(c, dom, s, box, 0.0);
  std::vector<std::uint8_t> seen(all.size(), 0), mine(all.size(), 0);
  for (auto id : s.id) mine[id] = 1;
  std::size_t bad = 0;
  for (std::size_t i = 0; i < g.size(); ++i) {
    bad += g.type[i] != ParticleType::Gas || mine[g.id[i]] || seen[g.id[i]]++;
    bad += test::differing_fields(g, i, all, g.id[i]);
  }
  EXPECT_EQ(bad, 0u);
  if (c.size() == 1) {
    EXPECT_EQ(g.size(), 0u);
  }
}

}  // namespace
}  // namespace virial::parallel
