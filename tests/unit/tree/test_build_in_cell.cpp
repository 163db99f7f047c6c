//! tree::build_in_cell: a tree in a given root cell (the global one of a
//! distributed run) is build()'s tree when the cell is build()'s, and in a
//! larger cell has the keys of that cell and particles inside their leaves.
#include <gtest/gtest.h>

#include <random>

#include "tree/keys.hpp"
#include "tree/octree.hpp"

namespace virial::tree {
namespace {

ParticleStore<3> cloud(std::size_t n, unsigned seed) {
  ParticleStore<3> s;
  s.resize(n, true);
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> U(0, 1);
  for (std::size_t i = 0; i < n; ++i) {
    s.pos[i] = Vec<3>(U(rng), U(rng) * 0.5, 0.2 + 0.1 * U(rng));
    s.vel[i].setZero();
    s.mass[i] = 1.0 + U(rng);
    s.id[i] = i;
    s.type[i] = ParticleType::Gas;
    s.h[i] = 0.05;
  }
  return s;
}

TEST(BuildInCell, SameCellSameTree) {
  auto a = cloud(3000, 1), b = a;
  const auto ta = build(a, Box<3>::open(), TreeParams{});
  const auto tb = build_in_cell(b, TreeParams{}, ta.root_lo, ta.root_size);
  EXPECT_EQ(ta.keys, tb.keys);
  EXPECT_EQ(ta.first_child, tb.first_child);
  EXPECT_EQ(ta.begin, tb.begin);
  EXPECT_EQ(a.id, b.id);
  ASSERT_EQ(ta.size(), tb.size());
  for (std::size_t n = 0; n < ta.size(); ++n) {
    EXPECT_EQ(ta.mass[n], tb.mass[n]);
    EXPECT_TRUE(ta.com[n] == tb.com[n]);
  }
}

TEST(BuildInCell, LargerCellKeysAndLeaves) {
  auto s = cloud(2000, 2);
  const Vec<3> lo(-3, -1, -2);
  const double size = 8;
  const auto t = build_in_cell(s, TreeParams{}, lo, size);
  EXPECT_EQ(t.root_size, size);
  double m = 0;
  std::size_t bad = 0;
  for (std::size_t i = 0; i < s.size(); ++i) {
    m += s.mass[i];
    bad += t.keys[i] != morton_key<3>(s.pos[i], lo, size);
  }
  EXPECT_EQ(bad, 0u);
  EXPECT_NEAR(t.mass[0], m, 1e-12 * m);
  for (auto leaf : t.leaves)
    for (auto i = t.begin[leaf]; i < t.end[leaf]; ++i)
      for (int d = 0; d < 3; ++d)
        EXPECT_LE(std::abs(s.pos[i][d] - t.centre[leaf][d]), t.half_size[leaf] * (1 + 1e-12));
  EXPECT_THROW(build_in_cell(s, TreeParams{}, lo, 0.0), std::invalid_argument);
}

}  // namespace
}  // namespace virial::tree
