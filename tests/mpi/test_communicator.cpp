//! parallel::Communicator with 1, 2 and 3 processes: reductions, gathers,
//! broadcast and the all-to-all (exact values; every process checks).
#include <gtest/gtest.h>

#include "mpi_test_util.hpp"

namespace virial::parallel {
namespace {

using test::world;

TEST(Communicator, RankAndSize) {
  const auto& c = world();
  EXPECT_GE(c.rank(), 0);
  EXPECT_LT(c.rank(), c.size());
  EXPECT_EQ(c.is_root(), c.rank() == 0);
  const auto ranks = c.allgather(c.rank());
  ASSERT_EQ(ranks.size(), static_cast<std::size_t>(c.size()));
  for (int r = 0; r < c.size(); ++r) EXPECT_EQ(ranks[r], r);
  if (!Session::distributed_build()) {
    EXPECT_EQ(c.size(), 1);
  }
}

TEST(Communicator, Reductions) {
  const auto& c = world();
  const int P = c.size(), r = c.rank();
  std::vector<double> d{1.0 + r, -1.0 * r, 0.5};
  c.allreduce(std::span<double>(d), Op::Sum);
  EXPECT_EQ(d[0], P + P * (P - 1) / 2.0);
  EXPECT_EQ(d[1], -P * (P - 1) / 2.0);
  EXPECT_EQ(d[2], 0.5 * P);
  EXPECT_EQ(c.allreduce(double(r), Op::Max), P - 1);
  EXPECT_EQ(c.allreduce(double(r), Op::Min), 0);
  // Values beyond 2^53 stay exact in the integer reductions.
  const std::uint64_t big = (std::uint64_t{1} << 60) + 1;
  EXPECT_EQ(c.allreduce(big + r, Op::Max), big + P - 1);
  EXPECT_EQ(c.allreduce(big + r, Op::Min), big);
  EXPECT_EQ(c.allreduce(std::uint64_t{3}, Op::Sum), 3u * P);
  EXPECT_EQ(c.allreduce(std::int64_t{-r}, Op::Min), -(P - 1));
  EXPECT_EQ(c.allreduce(std::int64_t{-r}, Op::Sum), -P * (P - 1) / 2);
  EXPECT_TRUE(all_true(c, true));
  EXPECT_FALSE(all_true(c, r != P - 1));
}

TEST(Communicator, Broadcast) {
  const auto& c = world();
  for (int root = 0; root < c.size(); ++root) {
    std::vector<std::uint64_t> v(1000, c.rank() == root ? 42 + root : 0);
    c.broadcast_bytes(v.data(), v.size() * sizeof v[0], root);
    for (auto x : v) ASSERT_EQ(x, 42u + root);
  }
}

// Process s sends (s + 1) * (d + 1) values (s, d, k) to process d; one pair sends nothing.
TEST(Communicator, AllToAllV) {
  const auto& c = world();
  const int P = c.size(), s = c.rank();
  struct Msg {
    int src, dst, k;
  };
  std::vector<Msg> send;
  std::vector<std::size_t> counts(P);
  for (int d = 0; d < P; ++d) {
    counts[d] = (s == 0 && d == P - 1 && P > 1) ? 0 : (s + 1) * (d + 1);
    for (std::size_t k = 0; k < counts[d]; ++k) send.push_back({s, d, static_cast<int>(k)});
  }
  std::vector<std::size_t> rc;
  const auto got = c.alltoallv<Msg>(send, counts, &rc);
  ASSERT_EQ(rc.size(), static_cast<std::size_t>(P));
  std::size_t j = 0;
  for (int src = 0; src < P; ++src) {
    const std::size_t want = (src == 0 && s == P - 1 && P > 1) ? 0 : (src + 1) * (s + 1);
    ASSERT_EQ(rc[src], want);
    for (std::size_t k = 0; k < want; ++k, ++j) {
      EXPECT_EQ(got[j].src, src);
      EXPECT_EQ(got[j].dst, s);
      EXPECT_EQ(got[j].k, static_cast<int>(k));
    }
  }
  EXPECT_EQ(j, got.size());
  // Nothing at all to send.
  std::vector<std::size_t> zero(P, 0);
  EXPECT_TRUE(c.alltoallv<double>({}, zero).empty());
}

}  // namespace
}  // namespace virial::parallel
