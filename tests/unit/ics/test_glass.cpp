// Cell list against brute force; glass quality, determinism, thread independence.
#include <gtest/gtest.h>
#include <omp.h>

#include <algorithm>
#include <set>

#include "core/errors.hpp"
#include "ics/cell_list.hpp"
#include "ics/glass.hpp"
#include "ics/lattice.hpp"

using namespace virial;
using namespace virial::ics;

namespace {

template <int Dim>
std::vector<Vec<Dim>> random_points(std::size_t n, const Box<Dim>& box, std::uint64_t seed) {
  Uniform01 r(seed);
  std::vector<Vec<Dim>> p(n);
  for (auto& x : p)
    for (int d = 0; d < Dim; ++d) x[d] = r() * box.size[d];
  return p;
}

template <int Dim>
void check_cell_list(const Box<Dim>& box, std::size_t n, double cutoff) {
  const auto p = random_points<Dim>(n, box, 7);
  CellList<Dim> cells(p, box, cutoff);
  for (std::size_t i = 0; i < n; i += 7) {
    std::set<std::uint32_t> got, want;
    cells.for_each_neighbour(p[i], [&](std::uint32_t j, const Vec<Dim>& dx, double r2) {
      EXPECT_TRUE(got.insert(j).second) << "neighbour reported twice";
      EXPECT_NEAR((box.separation(p[i], p[j]) - dx).norm(), 0.0, 1e-14);
      EXPECT_NEAR(dx.squaredNorm(), r2, 1e-14);
    });
    for (std::size_t j = 0; j < n; ++j)
      if (box.separation(p[i], p[j]).norm() < cutoff) want.insert(j);
    EXPECT_EQ(got, want) << "particle " << i;
  }
}

}  // namespace

TEST(IcsCellList, MatchesBruteForce) {
  check_cell_list<1>(Box<1>::cubic(1.0), 300, 0.05);
  check_cell_list<2>(Box<2>{true, Vec<2>(1.0, 0.5)}, 800, 0.12);
  check_cell_list<3>(Box<3>{true, Vec<3>(2.0, 0.3, 0.3)}, 2000, 0.14);  // few cells across
  check_cell_list<3>(Box<3>::cubic(1.0), 2000, 0.1);
}

TEST(IcsCellList, RejectsCutoffAboveHalfBox) {
  const auto p = random_points<3>(10, Box<3>::cubic(1.0), 1);
  EXPECT_THROW(CellList<3>(p, Box<3>::cubic(1.0), 0.6), InputError);
}

TEST(IcsGlass, LatticeHasNoScatterRandomHasMuch) {
  std::array<int, 3> c{20, 20, 20};
  const auto lat = cubic_lattice<3>(Vec<3>::Zero(), c, 1.0 / 20);
  EXPECT_LT(density_scatter<3>(lat, Box<3>::cubic(1.0), 50), 1e-10);
  const auto rnd = random_points<3>(8000, Box<3>::cubic(1.0), 3);
  EXPECT_GT(density_scatter<3>(rnd, Box<3>::cubic(1.0), 50), 0.1);
}

TEST(IcsGlass, ReachesOnePercentIn1D2D3D) {
  const auto g1 = make_glass<1>(500, Box<1>::cubic(1.0), 5);
  const auto g2 = make_glass<2>(3000, Box<2>::cubic(1.0), 5);
  const auto g3 = make_glass<3>(8000, Box<3>::cubic(1.0), 5);
  for (double s : {g1.scatter, g2.scatter, g3.scatter}) EXPECT_LT(s, 0.01);
  // The reported scatter is that of the returned positions.
  EXPECT_NEAR(density_scatter<3>(g3.pos, Box<3>::cubic(1.0), 50), g3.scatter, 1e-12);
  EXPECT_NEAR(density_scatter<2>(g2.pos, Box<2>::cubic(1.0), 20), g2.scatter, 1e-12);
  for (const auto& x : g3.pos)
    for (int d = 0; d < 3; ++d) {
      EXPECT_GE(x[d], 0.0);
      EXPECT_LT(x[d], 1.0);
    }
  EXPECT_EQ(g3.pos.size(), 8000u);
  // No two particles closer than a third of the mean spacing (no pairs).
  CellList<3> cells(g3.pos, Box<3>::cubic(1.0), 0.05 / 3);
  std::size_t close = 0;
  for (const auto& x : g3.pos)
    cells.for_each_neighbour(x, [&](std::uint32_t, const Vec<3>&, double r2) { close += r2 > 0; });
  EXPECT_EQ(close, 0u);
}

TEST(IcsGlass, NonCubicBoxAndTighterTarget) {
  GlassParams p;
  p.target_scatter = 0.006;
  const Box<3> box{true, Vec<3>(1.0, 0.25, 0.25)};
  const auto g = make_glass<3>(6000, box, 11, p);
  EXPECT_LT(g.scatter, 0.006);
  EXPECT_LT(density_scatter<3>(g.pos, box, 50), 0.006);
}

TEST(IcsGlass, DeterministicAndThreadIndependent) {
  const int threads = omp_get_max_threads();
  omp_set_num_threads(1);
  const auto a = make_glass<3>(3000, Box<3>::cubic(1.0), 9);
  omp_set_num_threads(std::max(2, threads));
  const auto b = make_glass<3>(3000, Box<3>::cubic(1.0), 9);
  omp_set_num_threads(threads);
  const auto c = make_glass<3>(3000, Box<3>::cubic(1.0), 10);
  ASSERT_EQ(a.pos.size(), b.pos.size());
  for (std::size_t i = 0; i < a.pos.size(); ++i) EXPECT_EQ(a.pos[i], b.pos[i]);
  EXPECT_EQ(a.iterations, b.iterations);
  EXPECT_NE(a.pos[0], c.pos[0]);
}

TEST(IcsGlass, RejectsBadInput) {
  EXPECT_THROW(make_glass<3>(1, Box<3>::cubic(1.0), 1), InputError);
  EXPECT_THROW(make_glass<3>(100, Box<3>::open(), 1), InputError);
  EXPECT_THROW(make_glass<3>(20, Box<3>::cubic(1.0), 1), InputError);  // h > L/2
}

TEST(IcsLattice, NearestSide) {
  EXPECT_EQ(nearest_lattice_side(1000, 3), 10);
  EXPECT_EQ(nearest_lattice_side(1100, 3), 10);
  EXPECT_EQ(nearest_lattice_side(1200, 3), 11);  // 1331 - 1200 < 1200 - 1000
  EXPECT_EQ(nearest_lattice_side(99, 2), 10);
  EXPECT_EQ(nearest_lattice_side(37, 1), 37);
  EXPECT_EQ(nearest_lattice_side(1, 3), 1);
}
