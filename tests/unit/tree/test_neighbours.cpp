//! Neighbour lists from the tree against the O(N^2) reference: uniform,
//! clustered and degenerate sets, 1D/2D/3D, open and periodic, Gather and
//! Symmetric; thread-count independence.
#include <gtest/gtest.h>
#include <omp.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "core/errors.hpp"
#include "particles.hpp"
#include "tree/neighbours.hpp"
#include "tree/octree.hpp"

namespace virial::tree {
namespace {

using testing::fill_cluster;
using testing::fill_h;
using testing::fill_uniform;
using testing::make_store;

enum class Set { Uniform, Cluster, Duplicates, Contrast };

//! Builds the particle set; h chosen for ~`ngb` neighbours in the bulk.
template <int Dim>
ParticleStore<Dim> make_set(Set set, std::size_t n, int gas_every, std::uint64_t seed) {
  auto s = make_store<Dim>(n, true, gas_every);
  const double L = 1.0;
  const double ngb = Dim == 3 ? 40.0 : (Dim == 2 ? 20.0 : 6.0);
  const double cd = Dim == 3 ? 4.18879 : (Dim == 2 ? 3.14159 : 2.0);
  const double h0 = std::pow(ngb / (cd * n), 1.0 / Dim) * L;
  switch (set) {
    case Set::Uniform:
      fill_uniform(s, L, seed);
      fill_h(s, h0, seed + 1);
      break;
    case Set::Cluster: {
      fill_cluster<Dim>(s, Vec<Dim>::Constant(0.5), 0.45, seed);
      // h ~ local spacing: grows with radius from the centre
      for (std::size_t i = 0; i < n; ++i) {
        const double r = (s.pos[i] - Vec<Dim>::Constant(0.5)).norm();
        s.h[i] = h0 * (0.05 + 2.0 * r) * (0.8 + 0.4 * ((i * 7919) % 13) / 13.0);
      }
      break;
    }
    case Set::Duplicates:
      fill_uniform(s, L, seed);
      fill_h(s, h0, seed + 1);
      // a third of the particles on 5 identical points; one shares an exact h too
      for (std::size_t i = 0; i < n; i += 3) s.pos[i] = s.pos[(i / 3) % 5 * 3 + 1];
      break;
    case Set::Contrast:
      fill_uniform(s, L, seed);
      fill_h(s, h0, seed + 1);
      // a clump 1e-8 across at 0.37 (1e8 density contrast per unit length per
      // dimension), with tiny h, plus a few with large h reaching out of it
      for (std::size_t i = 0; i < n / 3; ++i) {
        for (int d = 0; d < Dim; ++d) s.pos[i][d] = 0.37 + 1e-8 * (s.pos[i][d] - 0.5);
        s.h[i] *= 1e-8;
        if (i % 50 == 0) s.h[i] = 2.0 * h0;
      }
      break;
  }
  return s;
}

template <int Dim>
void expect_same(const NeighbourLists& a, const NeighbourLists& b) {
  ASSERT_EQ(a.offset, b.offset);
  ASSERT_EQ(a.index, b.index);
}

template <int Dim>
void run_against_brute(Set set, bool periodic, int gas_every) {
  const std::size_t n = Dim == 1 ? 1500 : 2500;
  for (const auto mode : {NeighbourMode::Gather, NeighbourMode::Symmetric}) {
    auto s = make_set<Dim>(set, n, gas_every, 100 + static_cast<int>(set));
    const Box<Dim> box = periodic ? Box<Dim>::cubic(1.0) : Box<Dim>::open();
    TreeParams p;
    p.leaf_size = 12;
    const auto t = build(s, box, p);
    const auto tree_nl = find_neighbours(t, s, box, mode);
    const auto ref = brute_force_neighbours(s, box, mode);
    expect_same<Dim>(tree_nl, ref);
    // sanity: a gas particle always has itself; non-gas none; lists non-trivial
    std::size_t total = 0;
    for (std::size_t i = 0; i < s.size(); ++i) {
      if (s.type[i] == ParticleType::Gas) {
        ASSERT_GE(tree_nl.count(i), 1u);
        EXPECT_TRUE(std::binary_search(tree_nl.index.begin() + tree_nl.offset[i],
                                       tree_nl.index.begin() + tree_nl.offset[i + 1],
                                       static_cast<std::uint32_t>(i)));
      } else {
        EXPECT_EQ(tree_nl.count(i), 0u);
      }
      total += tree_nl.count(i);
    }
    EXPECT_GT(total, 2 * s.count(ParticleType::Gas)) << "mean list length too small";
  }
}

#define NEIGHBOUR_TESTS(D)                           \
  TEST(Neighbours, Uniform##D##d) {                  \
    run_against_brute<D>(Set::Uniform, false, 1);    \
  }                                                  \
  TEST(Neighbours, UniformPeriodic##D##d) {          \
    run_against_brute<D>(Set::Uniform, true, 1);     \
  }                                                  \
  TEST(Neighbours, UniformMixed##D##d) {             \
    run_against_brute<D>(Set::Uniform, true, 3);     \
  }                                                  \
  TEST(Neighbours, Cluster##D##d) {                  \
    run_against_brute<D>(Set::Cluster, false, 1);    \
  }                                                  \
  TEST(Neighbours, ClusterPeriodicMixed##D##d) {     \
    run_against_brute<D>(Set::Cluster, true, 2);     \
  }                                                  \
  TEST(Neighbours, Duplicates##D##d) {               \
    run_against_brute<D>(Set::Duplicates, false, 1); \
  }                                                  \
  TEST(Neighbours, DuplicatesPeriodic##D##d) {       \
    run_against_brute<D>(Set::Duplicates, true, 1);  \
  }                                                  \
  TEST(Neighbours, Contrast##D##d) {                 \
    run_against_brute<D>(Set::Contrast, false, 1);   \
  }                                                  \
  TEST(Neighbours, ContrastPeriodicMixed##D##d) {    \
    run_against_brute<D>(Set::Contrast, true, 2);    \
  }
NEIGHBOUR_TESTS(1)
NEIGHBOUR_TESTS(2)
NEIGHBOUR_TESTS(3)
#undef NEIGHBOUR_TESTS

//! Distance from point x to the box [lo, hi] (minimum image per dimension when periodic).
template <int Dim>
double point_box_distance(const Box<Dim>& box, const Vec<Dim>& x, const Vec<Dim>& lo,
                          const Vec<Dim>& hi) {
  double g2 = 0.0;
  for (int a = 0; a < Dim; ++a) {
    double best = 1e300;
    for (int k = -1; k <= 1; ++k) {
      if (!box.periodic && k != 0) continue;
      const double xa = x[a] + (box.periodic ? k * box.size[a] : 0.0);
      const double g = std::max({0.0, lo[a] - xa, xa - hi[a]});
      best = std::min(best, g);
    }
    g2 += best * best;
  }
  return std::sqrt(g2);
}

template <int Dim>
void run_candidates(bool periodic, NeighbourMode mode) {
  const Box<Dim> box = periodic ? Box<Dim>::cubic(1.0) : Box<Dim>::open();
  auto s = make_set<Dim>(Set::Cluster, 3000, 2, 31);
  const auto t = build(s, box, TreeParams{});
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int q = 0; q < 60; ++q) {
    Vec<Dim> lo, hi;
    for (int d = 0; d < Dim; ++d) {
      lo[d] = u(rng);
      hi[d] = lo[d] + (q % 3 == 0 ? 0.0 : 0.1 * u(rng));  // points and boxes
    }
    const double radius = 0.2 * u(rng) * u(rng);
    std::vector<std::uint32_t> out;
    collect_candidates<Dim>(t, s, box, lo, hi, radius, mode, out);
    ASSERT_TRUE(std::is_sorted(out.begin(), out.end()));
    ASSERT_TRUE(std::adjacent_find(out.begin(), out.end()) == out.end());
    std::size_t must = 0;
    for (std::uint32_t j = 0; j < s.size(); ++j) {
      const bool in = std::binary_search(out.begin(), out.end(), j);
      if (s.type[j] != ParticleType::Gas) {
        ASSERT_FALSE(in) << j;
        continue;
      }
      const double dist = point_box_distance(box, s.pos[j], lo, hi);
      const double reach = mode == NeighbourMode::Symmetric ? std::max(radius, s.h[j]) : radius;
      if (dist < reach * (1 - 1e-9)) {
        ASSERT_TRUE(in) << "missed " << j << " at distance " << dist;
        ++must;
      }
      if (dist > reach * (1 + 1e-9) + 1e-12) {
        ASSERT_FALSE(in) << "far " << j;
      }
    }
    if (q == 1) {
      EXPECT_GT(must, 0u);
    }
  }
}

// The store indices of a candidate set, in its order.
template <int Dim>
std::vector<std::uint32_t> indices(const CandidateSet<Dim>& c) {
  return {c.index.begin(), c.index.begin() + static_cast<std::ptrdiff_t>(c.size())};
}

// The SPH passes walk once per group and cut per leaf: filter_candidates of
// the group's candidates must equal collect_candidates for each leaf exactly.
template <int Dim>
void run_group_cut(bool periodic, NeighbourMode mode) {
  const Box<Dim> box = periodic ? Box<Dim>::cubic(1.0) : Box<Dim>::open();
  auto s = make_set<Dim>(Set::Cluster, 4000, 3, 17);
  const auto t = build(s, box, TreeParams{});
  const WalkGroups<Dim> g = walk_groups(t, 64);
  ASSERT_EQ(g.first_leaf.size(), g.size() + 1);
  ASSERT_EQ(g.first_leaf.back(), t.leaves.size());  // every leaf in one group
  std::size_t compared = 0;
  for (std::size_t k = 0; k < g.size(); ++k) {
    EXPECT_TRUE(g.count(k) <= 64 || g.first_leaf[k + 1] - g.first_leaf[k] == 1);
    if (k > 0) {
      EXPECT_EQ(g.begin[k], g.end[k - 1]);  // contiguous, in curve order
    }
    double rmax = 0.0;
    for (std::size_t l = g.first_leaf[k]; l < g.first_leaf[k + 1]; ++l) {
      const std::int32_t leaf = t.leaves[l];
      ASSERT_GE(t.begin[leaf], g.begin[k]);
      ASSERT_LE(t.end[leaf], g.end[k]);
      for (std::uint32_t i = t.begin[leaf]; i < t.end[leaf]; ++i) rmax = std::max(rmax, s.h[i]);
    }
    std::vector<std::uint32_t> group_index;
    collect_candidates<Dim>(t, s, box, g.lo[k], g.hi[k], rmax, mode, group_index);
    CandidateSet<Dim> group_cand;  // the same candidates as arrays
    collect_candidates<Dim>(t, s, box, g.lo[k], g.hi[k], rmax, mode, group_cand);
    ASSERT_EQ(indices(group_cand), group_index);
    for (std::size_t e = 0; e < group_cand.size(); ++e) {
      const std::uint32_t j = group_cand.index[e];
      for (int d = 0; d < Dim; ++d) ASSERT_EQ(group_cand.x[d][e], s.pos[j][d]);
      ASSERT_EQ(group_cand.h[e], s.h[j]);
      ASSERT_EQ(group_cand.m[e], s.mass[j]);
    }
    // Leaf radii: their max h, but none for every fifth leaf (skipped).
    auto radius = [&](std::size_t l) {
      const std::int32_t leaf = t.leaves[l];
      double r = 0.0;
      for (std::uint32_t i = t.begin[leaf]; i < t.end[leaf]; ++i) r = std::max(r, s.h[i]);
      return l % 5 == 0 ? 0.0 : r;
    };
    std::size_t leaves_seen = 0, leaves_expected = 0;
    for (std::size_t l = g.first_leaf[k]; l < g.first_leaf[k + 1]; ++l)
      leaves_expected += radius(l) > 0.0;
    CandidateSet<Dim> run_scratch, leaf_scratch;
    for_each_leaf_candidates(
        t, box, group_cand, g.first_leaf[k], g.first_leaf[k + 1], radius, mode, run_scratch,
        leaf_scratch, [&](std::size_t l, const CandidateSet<Dim>& cut) {
          const std::int32_t leaf = t.leaves[l];
          const double r = radius(l);
          std::vector<std::uint32_t> direct;
          CandidateSet<Dim> one_stage;
          collect_candidates<Dim>(t, s, box, t.bbox_lo[leaf], t.bbox_hi[leaf], r, mode, direct);
          filter_candidates<Dim>(t, box, group_cand, t.bbox_lo[leaf], t.bbox_hi[leaf], r, mode,
                                 one_stage);
          ASSERT_EQ(indices(cut), direct) << "group " << k << " leaf " << leaf;
          ASSERT_EQ(indices(one_stage), direct) << "group " << k << " leaf " << leaf;
          for (std::size_t e = 0; e < cut.size(); ++e) {  // each entry's data moved with it
            const std::uint32_t j = cut.index[e];
            for (int d = 0; d < Dim; ++d) ASSERT_EQ(cut.x[d][e], s.pos[j][d]);
            ASSERT_EQ(cut.h[e], s.h[j]);
            ASSERT_EQ(cut.m[e], s.mass[j]);
          }
          compared += direct.size();
          ++leaves_seen;
        });
    EXPECT_EQ(leaves_seen, leaves_expected);
  }
  EXPECT_GT(compared, 1000u);
}

TEST(Neighbours, GroupCandidatesCutPerLeafEqualLeafWalks) {
  for (bool per : {false, true})
    for (auto m : {NeighbourMode::Gather, NeighbourMode::Symmetric}) {
      run_group_cut<2>(per, m);
      run_group_cut<3>(per, m);
    }
}

TEST(Neighbours, CandidatesExactForBoxes1d) {
  for (bool per : {false, true})
    for (auto m : {NeighbourMode::Gather, NeighbourMode::Symmetric}) run_candidates<1>(per, m);
}
TEST(Neighbours, CandidatesExactForBoxes2d) {
  for (bool per : {false, true})
    for (auto m : {NeighbourMode::Gather, NeighbourMode::Symmetric}) run_candidates<2>(per, m);
}
TEST(Neighbours, CandidatesExactForBoxes3d) {
  for (bool per : {false, true})
    for (auto m : {NeighbourMode::Gather, NeighbourMode::Symmetric}) run_candidates<3>(per, m);
}

TEST(Neighbours, PeriodicWrapFindsImages) {
  // two particles near opposite faces are neighbours only through the boundary
  auto s = make_store<3>(2, true);
  s.pos[0] = Vec<3>(0.01, 0.5, 0.5);
  s.pos[1] = Vec<3>(0.99, 0.5, 0.5);
  s.h[0] = s.h[1] = 0.05;
  const auto t = build(s, Box<3>::cubic(1.0), TreeParams{});
  const auto nl = find_neighbours(t, s, Box<3>::cubic(1.0), NeighbourMode::Gather);
  EXPECT_EQ(nl.count(0), 2u);
  EXPECT_EQ(nl.count(1), 2u);
  const auto t2 = build(s, Box<3>::open(), TreeParams{});
  const auto nl2 = find_neighbours(t2, s, Box<3>::open(), NeighbourMode::Gather);
  EXPECT_EQ(nl2.count(0), 1u);
}

TEST(Neighbours, SymmetricUsesTheOtherH) {
  auto s = make_store<2>(2, true);
  s.pos[0] = Vec<2>(0.0, 0.0);
  s.pos[1] = Vec<2>(0.3, 0.0);
  s.h[0] = 0.1;
  s.h[1] = 0.5;
  const auto t = build(s, Box<2>::open(), TreeParams{});
  // store order may have changed: find particle ids
  const std::size_t a = s.id[0] == 0 ? 0 : 1, b = 1 - a;
  const auto g = find_neighbours(t, s, Box<2>::open(), NeighbourMode::Gather);
  const auto y = find_neighbours(t, s, Box<2>::open(), NeighbourMode::Symmetric);
  EXPECT_EQ(g.count(a), 1u);  // h = 0.1 does not reach
  EXPECT_EQ(g.count(b), 2u);
  EXPECT_EQ(y.count(a), 2u);
  EXPECT_EQ(y.count(b), 2u);
}

TEST(Neighbours, RadiusTooLargeForPeriodicBoxThrows) {
  auto s = make_store<3>(10, true);
  fill_uniform(s, 1.0, 3);
  fill_h(s, 0.1, 1);
  s.h[3] = 0.6;
  const auto box = Box<3>::cubic(1.0);
  const auto t = build(s, box, TreeParams{});
  EXPECT_THROW(find_neighbours(t, s, box, NeighbourMode::Gather), InputError);
  EXPECT_THROW(brute_force_neighbours(s, box, NeighbourMode::Gather), InputError);
  std::vector<std::uint32_t> out;
  EXPECT_THROW(collect_candidates<3>(t, s, box, Vec<3>::Zero(), Vec<3>::Zero(), 0.5,
                                     NeighbourMode::Gather, out),
               InputError);
}

TEST(Neighbours, EmptyAndGravityOnly) {
  ParticleStore<3> s;
  s.resize(0, true);
  auto t = build(s, Box<3>::open(), TreeParams{});
  auto nl = find_neighbours(t, s, Box<3>::open(), NeighbourMode::Gather);
  EXPECT_EQ(nl.offset.size(), 1u);
  auto g = make_store<3>(100, false);
  fill_uniform(g, 1.0, 2);
  t = build(g, Box<3>::open(), TreeParams{});
  nl = find_neighbours(t, g, Box<3>::open(), NeighbourMode::Symmetric);
  EXPECT_EQ(nl.offset.size(), 101u);
  EXPECT_TRUE(nl.index.empty());
}

TEST(Neighbours, UpdateHMaxMatchesRefit) {
  auto s = make_set<3>(Set::Cluster, 3000, 2, 5);
  auto t = build(s, Box<3>::open(), TreeParams{});
  for (auto& h : s.h) h *= 1.7;
  auto t2 = t;
  update_h_max(t, s);
  refit(t2, s);
  EXPECT_EQ(t.h_max, t2.h_max);
  expect_same<3>(find_neighbours(t, s, Box<3>::open(), NeighbourMode::Symmetric),
                 brute_force_neighbours(s, Box<3>::open(), NeighbourMode::Symmetric));
}

template <int Dim>
void run_thread_independence(bool periodic) {
  const Box<Dim> box = periodic ? Box<Dim>::cubic(1.0) : Box<Dim>::open();
  auto s1 = make_set<Dim>(Set::Cluster, 20000, 2, 77);
  auto s2 = s1;
  const int saved = omp_get_max_threads();
  TreeParams p;
  p.leaf_size = 4;  // > 8192 nodes: the parallel refit path runs
  omp_set_num_threads(1);
  const auto t1 = build(s1, box, p);
  const auto n1 = find_neighbours(t1, s1, box, NeighbourMode::Symmetric);
  omp_set_num_threads(2);
  const auto t2 = build(s2, box, p);
  ASSERT_GT(t2.size(), 8192u);
  const auto n2 = find_neighbours(t2, s2, box, NeighbourMode::Symmetric);
  omp_set_num_threads(saved);
  EXPECT_EQ(s1.id, s2.id);
  EXPECT_EQ(t1.keys, t2.keys);
  EXPECT_EQ(t1.first_child, t2.first_child);
  EXPECT_EQ(t1.begin, t2.begin);
  EXPECT_EQ(t1.mass, t2.mass);
  EXPECT_EQ(t1.h_max, t2.h_max);
  for (std::size_t k = 0; k < t1.size(); ++k) {
    ASSERT_EQ(t1.com[k], t2.com[k]);
    ASSERT_EQ(t1.quad[k], t2.quad[k]);
    ASSERT_EQ(t1.bbox_lo[k], t2.bbox_lo[k]);
  }
  expect_same<Dim>(n1, n2);
}

TEST(Neighbours, ThreadCountIndependent1D) {
  run_thread_independence<1>(true);
}
TEST(Neighbours, ThreadCountIndependent2D) {
  run_thread_independence<2>(false);
}
TEST(Neighbours, ThreadCountIndependent3D) {
  run_thread_independence<3>(true);
}

}  // namespace
}  // namespace virial::tree
