//! Domain decomposition and particle exchange with 1, 2 and 3 processes: no
//! particle lost or duplicated, every particle on its key's owner, the global
//! order the key order, balance within one key's weight, every field carried
//! bit for bit, deterministic.
#include <gtest/gtest.h>

#include <algorithm>
#include <map>

#include "core/errors.hpp"
#include "mpi_test_util.hpp"
#include "parallel/domain.hpp"
#include "parallel/exchange.hpp"
#include "parallel/unique_ids.hpp"

namespace virial::parallel {
namespace {

using test::world;

// Every ID 0 .. n-1 exactly once over all processes.
template <int Dim>
void expect_each_id_once(const ParticleStore<Dim>& s, std::size_t n) {
  std::vector<std::uint64_t> seen(n, 0);
  bool in_range = true;
  for (auto id : s.id) {
    in_range = in_range && id < n;
    if (id < n) ++seen[id];
  }
  EXPECT_TRUE(all_true(world(), in_range));
  world().allreduce(std::span<std::uint64_t>(seen), Op::Sum);
  std::size_t bad = 0;
  for (auto x : seen) bad += x != 1;
  EXPECT_EQ(bad, 0u) << "IDs lost or duplicated";
}

// Keys on this process: owned, sorted; over processes: increasing with rank.
template <int Dim>
void expect_owned_and_ordered(const Domain<Dim>& dom, const ParticleStore<Dim>& s) {
  const auto& c = world();
  std::size_t foreign = 0, unsorted = 0;
  for (std::size_t i = 0; i < s.size(); ++i) {
    const auto k = dom.key(s.pos[i]);
    foreign += dom.owner(k) != c.rank();
    foreign += k < dom.splitters[c.rank()] || k >= dom.splitters[c.rank() + 1];
    if (i > 0) unsorted += k < dom.key(s.pos[i - 1]);
  }
  EXPECT_EQ(foreign, 0u);
  EXPECT_EQ(unsorted, 0u);
  struct Range {
    std::uint64_t first, last, n;
  };
  const Range mine{s.size() ? dom.key(s.pos.front()) : 0, s.size() ? dom.key(s.pos.back()) : 0,
                   s.size()};
  const auto all = c.allgather(mine);
  std::uint64_t prev = 0;
  for (const auto& r : all) {
    if (r.n == 0) continue;
    EXPECT_GE(r.first, prev);
    prev = r.last;
  }
}

// Weight of each process against W / P: below the heaviest key's weight.
template <int Dim>
void expect_balanced(const Domain<Dim>& dom, const ParticleStore<Dim>& all,
                     const std::vector<double>& w_all, double local) {
  std::map<std::uint64_t, double> per_key;
  double W = 0;
  for (std::size_t i = 0; i < all.size(); ++i) {
    const double w = w_all.empty() ? 1.0 : w_all[i];
    per_key[dom.key(all.pos[i])] += w;
    W += w;
  }
  double heaviest = 0;
  for (const auto& [k, w] : per_key) heaviest = std::max(heaviest, w);
  const Balance b = balance(world(), local);
  EXPECT_DOUBLE_EQ(b.total, W);
  if (W == 0) {
    EXPECT_EQ(local, 0.0);
    return;
  }
  EXPECT_LT(std::abs(local - W / world().size()), heaviest + 1e-9 * W)
      << "rank " << world().rank() << " weight " << local << " of " << W;
  EXPECT_LE(b.imbalance(), 1.0 + world().size() * heaviest / W + 1e-12);
}

template <int Dim>
void decompose_and_check(std::size_t n, unsigned seed, bool weighted) {
  const auto& c = world();
  const auto all = test::global_set<Dim>(n, seed);
  std::vector<double> w_all;
  if (weighted)
    for (std::size_t i = 0; i < n; ++i) w_all.push_back(i % 7 == 0 ? 10.0 : 0.5 + (i % 3));
  auto s = test::share_of(all, c);
  std::vector<double> w;
  for (auto id : s.id)
    if (weighted) w.push_back(w_all[id]);
  const Box<Dim> box = Box<Dim>::open();
  const Domain<Dim> dom = decompose<Dim>(c, s, box, w);
  ASSERT_EQ(dom.pieces(), c.size());
  EXPECT_EQ(dom.splitters.front(), 0u);
  EXPECT_EQ(dom.splitters.back(), kKeyEnd<Dim>);
  EXPECT_TRUE(std::is_sorted(dom.splitters.begin(), dom.splitters.end()));
  // The root cell is the one tree::build would choose for the whole set.
  const auto root1 = global_root_cell<Dim>(c, std::span<const Vec<Dim>>(all.pos), box);
  EXPECT_EQ(dom.root.size, root1.size);
  EXPECT_TRUE(dom.root.lo == root1.lo);
  redistribute(c, dom, s, weighted ? &w : nullptr);
  expect_each_id_once(s, n);
  expect_owned_and_ordered(dom, s);
  double local = 0;
  for (std::size_t i = 0; i < s.size(); ++i) local += weighted ? w[i] : 1.0;
  expect_balanced(dom, all, w_all, local);
  // Every field bit for bit, and the weights with their particles.
  std::size_t bad = 0;
  for (std::size_t i = 0; i < s.size(); ++i) {
    bad += test::differing_fields(s, i, all, s.id[i]);
    if (weighted) bad += w[i] != w_all[s.id[i]];
  }
  EXPECT_EQ(bad, 0u);
  // A second pass moves nothing.
  std::vector<int> dest(s.size());
  for (std::size_t i = 0; i < s.size(); ++i) dest[i] = dom.owner_of(s.pos[i]);
  auto again = s;
  EXPECT_EQ(exchange_particles(c, again, dest), 0u);
  EXPECT_EQ(again.size(), s.size());
  // Deterministic: the same splitters and the same store from the same start.
  auto s2 = test::share_of(all, c);
  std::vector<double> w2;
  for (auto id : s2.id)
    if (weighted) w2.push_back(w_all[id]);
  const Domain<Dim> dom2 = decompose<Dim>(c, s2, box, w2);
  EXPECT_EQ(dom2.splitters, dom.splitters);
  redistribute(c, dom2, s2);
  ASSERT_EQ(s2.size(), s.size());
  std::size_t diff = 0;
  for (std::size_t i = 0; i < s.size(); ++i) diff += test::differing_fields(s, i, s2, i);
  EXPECT_EQ(diff, 0u);
}

TEST(Domain, Uniform3dAndCluster) {
  decompose_and_check<3>(12000, 1, false);
}
TEST(Domain, Weighted3d) {
  decompose_and_check<3>(9000, 2, true);
}
TEST(Domain, TwoD) {
  decompose_and_check<2>(5000, 3, false);
}
TEST(Domain, OneDWeighted) {
  decompose_and_check<1>(4001, 4, true);
}
TEST(Domain, FewerParticlesThanProcesses) {
  decompose_and_check<3>(2, 5, false);
}
TEST(Domain, NoParticles) {
  decompose_and_check<3>(0, 6, false);
}

// With weight 1 and distinct keys the counts are floor or ceil of N / P.
TEST(Domain, UnitWeightCountsDifferByOne) {
  const auto& c = world();
  const std::size_t n = 10007;
  const auto all = test::global_set<3>(n, 7, false, false);
  auto s = test::share_of(all, c);
  const auto dom = decompose<3>(c, s, Box<3>::open());
  redistribute(c, dom, s);
  const std::size_t lo = n / c.size(), hi = (n + c.size() - 1) / c.size();
  EXPECT_GE(s.size(), lo);
  EXPECT_LE(s.size(), hi);
}

// Periodic box: the root cell is the box; identical positions share a key and
// stay on one process (a fat key cannot be split).
TEST(Domain, PeriodicWithDuplicates) {
  const auto& c = world();
  auto all = test::global_set<3>(3000, 8);
  for (std::size_t i = 0; i < 1000; ++i) all.pos[i] = Vec<3>(0.25, 0.5, 0.75);
  const Box<3> box = Box<3>::cubic(1.0);
  auto s = test::share_of(all, c);
  const auto dom = decompose<3>(c, s, box);
  EXPECT_EQ(dom.root.size, 1.0);
  EXPECT_TRUE(dom.root.lo == Vec<3>::Zero());
  redistribute(c, dom, s);
  expect_each_id_once(s, all.size());
  expect_owned_and_ordered(dom, s);
  std::size_t mine = 0;
  for (std::size_t i = 0; i < s.size(); ++i) mine += s.id[i] < 1000;
  const auto holders = c.allreduce(std::uint64_t{mine > 0}, Op::Sum);
  EXPECT_EQ(holders, 1u);
  expect_balanced(dom, all, {}, static_cast<double>(s.size()));
}

// Gas fields appear on processes that started with none (zero for their particles).
TEST(Domain, GasFieldsReachProcessesWithoutGas) {
  const auto& c = world();
  auto all = test::global_set<3>(600, 9);
  ParticleStore<3> s;  // only rank 0 has particles (and gas fields)
  if (c.rank() == 0) s = all;
  const auto dom = decompose<3>(c, s, Box<3>::open());
  redistribute(c, dom, s);
  EXPECT_TRUE(s.has_gas_fields());
  expect_each_id_once(s, all.size());
  std::size_t bad = 0;
  for (std::size_t i = 0; i < s.size(); ++i) bad += test::differing_fields(s, i, all, s.id[i]);
  EXPECT_EQ(bad, 0u);
}

TEST(Domain, UniqueIdsOverProcesses) {
  const auto& c = world();
  std::vector<std::uint64_t> ids;
  for (std::uint64_t k = 0; k < 1000; ++k) ids.push_back(k * c.size() + c.rank());
  EXPECT_NO_THROW(check_unique_ids(c, ids, "test"));
  if (c.rank() == c.size() - 1) ids.push_back(c.size() * 7);  // rank 0's 8th ID
  try {
    check_unique_ids(c, ids, "test");
    ADD_FAILURE() << "duplicate not found";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("ID " + std::to_string(c.size() * 7)), std::string::npos)
        << e.what();
  }
}

TEST(Domain, BalanceReport) {
  const auto& c = world();
  const Balance b = balance(c, 1.0 + c.rank());
  EXPECT_EQ(b.min, 1.0);
  EXPECT_EQ(b.max, c.size());
  EXPECT_DOUBLE_EQ(b.mean, (c.size() + 1) / 2.0);
  EXPECT_DOUBLE_EQ(b.imbalance(), 2.0 * c.size() / (c.size() + 1));
}

// Weighted keys on every process but the last, which holds no particle (all
// its gas accreted by a sink): every process takes the same reductions, and
// the splitters are those of the keys that exist. Mutation: deciding
// "unweighted" from the local, empty weights desynchronises the reductions
// (MPI_ERR_TRUNCATE on two processes, as a sink run did before).
TEST(Domain, WeightedKeysWithAnEmptyProcess) {
  const auto& c = world();
  if (c.size() < 2) GTEST_SKIP() << "needs two processes";
  const bool empty = c.rank() == c.size() - 1;
  std::vector<std::uint64_t> keys;
  std::vector<double> w;
  if (!empty)
    for (std::uint64_t k = 0; k < 100; ++k) {
      keys.push_back(1000 * k + static_cast<std::uint64_t>(c.rank()));
      w.push_back(1.0 + static_cast<double>(k % 3));
    }
  const auto s = find_splitters<3>(c, keys, w);
  ASSERT_EQ(s.size(), static_cast<std::size_t>(c.size()) + 1);
  for (std::size_t r = 0; r + 1 < s.size(); ++r) EXPECT_LE(s[r], s[r + 1]);
  EXPECT_GT(s[1], 0u);  // the weight is cut inside the keys, not at the start
}

TEST(Domain, BadWeightsThrowEverywhere) {
  const auto& c = world();
  std::vector<std::uint64_t> keys{1, 2, 3};
  std::vector<double> w{1, c.rank() == c.size() - 1 ? -1.0 : 1.0, 1};
  EXPECT_THROW(find_splitters<3>(c, keys, w), std::invalid_argument);
}

}  // namespace
}  // namespace virial::parallel

namespace virial::parallel {
namespace {

// The cells of a key range: in order, aligned, contiguous, exactly [lo, hi),
// within the count bound; and a particle's key lies in the range exactly
// when its position lies in one of the cells.
template <int Dim>
void check_cover(std::uint64_t lo, std::uint64_t hi) {
  const auto cells = cover_key_range<Dim>(lo, hi);
  constexpr int bits = tree::kKeyBits<Dim>;
  EXPECT_LE(cells.size(), static_cast<std::size_t>(2 * ((1 << Dim) - 1) * bits));
  std::uint64_t k = lo;
  for (const auto& c : cells) {
    const std::uint64_t size = std::uint64_t{1} << ((bits - c.level) * Dim);
    ASSERT_EQ(c.first, k);
    EXPECT_EQ(c.first % size, 0u);
    k += size;
  }
  EXPECT_EQ(k, hi);
}

TEST(Domain, KeyRangeCells) {
  check_cover<3>(0, kKeyEnd<3>);
  EXPECT_EQ(cover_key_range<3>(0, kKeyEnd<3>).size(), 1u);
  EXPECT_TRUE(cover_key_range<3>(5, 5).empty());
  // Near the worst case: 7 cells at each of levels 21..2 on the left, children
  // 1-6 of the root, then 7 at each of levels 2..20 and 7 keys on the right.
  check_cover<3>(1, kKeyEnd<3> - 1);
  EXPECT_EQ(cover_key_range<3>(1, kKeyEnd<3> - 1).size(), 20u * 7 + 6 + 19 * 7 + 7);
  check_cover<2>(12345, kKeyEnd<2> / 3);
  check_cover<1>(kKeyEnd<1> / 7, kKeyEnd<1> / 5);
  // Geometry: with the whole set's root cell and real splitters.
  const auto& c = world();
  const auto all = test::global_set<3>(4000, 41);
  auto s = test::share_of(all, c);
  const auto dom = decompose<3>(c, s, Box<3>::open());
  const auto cells = cover_key_range<3>(dom.splitters[c.rank()], dom.splitters[c.rank() + 1]);
  std::size_t mismatch = 0;
  for (const auto& x : all.pos) {
    bool inside = false;
    for (const auto& cell : cells) {
      const auto [lo, side] = cell_geometry(dom.root, cell);
      bool in = true;
      for (int d = 0; d < 3; ++d) in = in && x[d] >= lo[d] && x[d] < lo[d] + side;
      inside = inside || in;
    }
    mismatch += inside != (dom.owner_of(x) == c.rank());
  }
  EXPECT_EQ(mismatch, 0u);
}

}  // namespace
}  // namespace virial::parallel
