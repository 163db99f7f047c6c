//! Cuts along coarse key cells (parallel::find_splitters with a tolerance):
//! a 16^3 lattice with random weights, whose exact weighted cuts fall inside
//! cells of 8 particles, is cut along cell boundaries of 8 or more particles
//! with every piece within the tolerance of the mean weight; the splitters
//! are 1 + the largest key below them (the resume's reconstruction). ~0.01 s.
#include <gtest/gtest.h>

#include <algorithm>
#include <random>

#include "mpi_test_util.hpp"
#include "parallel/domain.hpp"
#include "tree/keys.hpp"

namespace virial::parallel {
namespace {

using test::world;

struct Lattice {
  std::vector<std::uint64_t> keys;  // this process's share
  std::vector<double> weights;
};

Lattice lattice_share() {
  const Communicator& c = world();
  std::vector<Vec<3>> pos;
  std::vector<double> w;
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(1.0, 1.5);
  std::size_t i = 0;
  for (int x = 0; x < 16; ++x)
    for (int y = 0; y < 16; ++y)
      for (int z = 0; z < 16; ++z, ++i) {
        const double wi = u(rng);  // drawn for every particle: the same set everywhere
        if (static_cast<int>(i % static_cast<std::size_t>(c.size())) != c.rank()) continue;
        pos.emplace_back((x + 0.5) / 16, (y + 0.5) / 16, (z + 0.5) / 16);
        w.push_back(wi);
      }
  Lattice l;
  tree::compute_keys<3>(pos, Vec<3>::Zero(), 1.0, l.keys);
  l.weights = std::move(w);
  return l;
}

//! The coarsest level L (cells of 8^(4 - L) particles) whose cell boundary
//! separates the keys below splitter s from those above, over all processes.
int cut_level(const std::vector<std::uint64_t>& keys, std::uint64_t s) {
  std::uint64_t below = 0, above = kKeyEnd<3>;
  for (const std::uint64_t k : keys) {
    if (k < s)
      below = std::max(below, k);
    else
      above = std::min(above, k);
  }
  below = world().allreduce(below, Op::Max);
  above = world().allreduce(above, Op::Min);
  for (int level = 1; level <= tree::kKeyBits<3>; ++level) {
    const std::uint64_t span = std::uint64_t{1} << ((tree::kKeyBits<3> - level) * 3);
    const std::uint64_t b = (below / span + 1) * span;  // the next boundary above `below`
    if (b <= above) return level;
  }
  return tree::kKeyBits<3>;
}

double piece_imbalance(const Lattice& l, const std::vector<std::uint64_t>& s) {
  const Communicator& c = world();
  std::vector<double> piece(static_cast<std::size_t>(c.size()), 0.0);
  for (std::size_t i = 0; i < l.keys.size(); ++i) {
    const auto r = std::upper_bound(s.begin(), s.end(), l.keys[i]) - s.begin() - 1;
    piece[static_cast<std::size_t>(r)] += l.weights[i];
  }
  c.allreduce(std::span<double>(piece), Op::Sum);
  double total = 0, most = 0;
  for (const double p : piece) {
    total += p;
    most = std::max(most, p);
  }
  return most / (total / c.size());
}

TEST(CutSnapping, CutsFollowCoarseCellsWithinTheTolerance) {
  const Communicator& c = world();
  const Lattice l = lattice_share();
  const auto exact = find_splitters<3>(c, l.keys, l.weights);
  const auto snapped = find_splitters<3>(c, l.keys, l.weights, 0.05);
  ASSERT_EQ(snapped.size(), exact.size());
  EXPECT_EQ(snapped.front(), 0u);
  EXPECT_EQ(snapped.back(), kKeyEnd<3>);
  int exact_finest = 0, snapped_finest = 0;
  for (std::size_t r = 1; r + 1 < snapped.size(); ++r) {
    exact_finest = std::max(exact_finest, cut_level(l.keys, exact[r]));
    snapped_finest = std::max(snapped_finest, cut_level(l.keys, snapped[r]));
    // 1 + the largest key below (what domain_of_pieces reconstructs).
    std::uint64_t below = 0;
    for (const std::uint64_t k : l.keys)
      if (k < snapped[r]) below = std::max(below, k + 1);
    EXPECT_EQ(c.allreduce(below, Op::Max), snapped[r]);
  }
  const double exact_imb = piece_imbalance(l, exact), snapped_imb = piece_imbalance(l, snapped);
  if (c.is_root())
    std::printf("  %d processes: cut levels exact %d, snapped %d; max/mean weight %.4f, %.4f\n",
                c.size(), exact_finest, snapped_finest, exact_imb, snapped_imb);
  if (c.size() == 1) return;
  // Measured: the exact cuts between single particles (level 4); snapped,
  // 2 processes along the octant plane (level 1), max / mean weight 1.0001
  // -> 1.0021; 3 processes along level 2 (cells of 512), 1.0008 -> 1.0289.
  // Without the snapping (tolerance 0) the cuts stay at level 4 and fail;
  // the tolerance bounds each piece to 5 % of the mean.
  EXPECT_EQ(exact_finest, 4);
  EXPECT_LE(snapped_finest, 3);
  EXPECT_LE(snapped_imb, 1.05);
}

}  // namespace
}  // namespace virial::parallel
