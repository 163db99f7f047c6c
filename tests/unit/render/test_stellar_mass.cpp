//! Stellar-mass maps: k-th nearest neighbour distances against a lattice's
//! shells and brute force, the map's mass against the stars in the frame,
//! the peak of a cluster at its position, the projected Plummer (1911)
//! profile, snapshot sets, and the input errors.
#include <gtest/gtest.h>
#include <omp.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <random>

#include "core/errors.hpp"
#include "ics/plummer.hpp"
#include "io/snapshot_files.hpp"
#include "render/neighbour_distance.hpp"
#include "render/render.hpp"
#include "render/star_input.hpp"
#include "render_test_util.hpp"
#include "star_test_util.hpp"

namespace virial::render {
namespace {

using io::test::TempDir;
using test::add_cluster;
using test::Stars;
using test::write_stars;

double map_mass(const Picture& p) {
  const double dx = (p.extent[1] - p.extent[0]) / p.n;
  double s = 0;
  for (double v : p.values) s += v;
  return s * dx * dx;
}

const KernelTables& cubic() {
  static const KernelTables k("cubic");
  return k;
}

View stellar_view(const Vec<3>& c, double width, int pixels) {
  View v;
  v.quantity = kStellarMass;
  v.center = std::array<double, 3>{c[0], c[1], c[2]};
  v.width = width;
  v.pixels = pixels;
  return v;
}

std::string message_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no InputError)";
}

// A periodic 8^3 lattice of spacing a: the neighbour shells counting the
// point itself are 1 (0), 7 (a), 19 (sqrt 2 a), 27 (sqrt 3 a), 33 (2 a), so
// the 32nd nearest is at exactly 2 a for every point, the 7th at a, the 8th
// at sqrt 2 a. Only minimum-image distances give this at the box faces
// (with open distances the points at the faces fail). Measured |error|
// 0 (exact); bound 1e-12. Random open points: equal to brute force to
// round-off (measured 2.2e-16; bound 1e-14). One and two threads give
// the same distances to the bit.
TEST(StellarMass, NeighbourDistancesOnALatticeAndAgainstBruteForce) {
  const double L = 1.0, a = L / 8;
  std::vector<Vec<3>> lattice;
  for (int z = 0; z < 8; ++z)
    for (int y = 0; y < 8; ++y)
      for (int x = 0; x < 8; ++x) lattice.emplace_back((x + 0.5) * a, (y + 0.5) * a, (z + 0.5) * a);
  const Box<3> box = Box<3>::cubic(L);
  double worst_lattice = 0;
  for (const auto& [k, r] : {std::pair{1, 0.0}, std::pair{7, a}, std::pair{8, std::sqrt(2.0) * a},
                             std::pair{27, std::sqrt(3.0) * a}, std::pair{32, 2 * a}}) {
    const auto d = kth_nearest_distance(lattice, box, k);
    for (std::size_t i = 0; i < d.size(); ++i) {
      ASSERT_NEAR(d[i], r, 1e-12) << "k " << k << " " << i;
      worst_lattice = std::max(worst_lattice, std::abs(d[i] - r));
    }
  }

  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> u(-1, 1);
  std::vector<Vec<3>> pts;
  for (int i = 0; i < 600; ++i) pts.emplace_back(u(rng), 0.3 * u(rng), u(rng) * u(rng));
  double worst = 0;
  for (int k : {2, 32, 600}) {
    const auto d = kth_nearest_distance(pts, Box<3>{}, k);
    for (std::size_t i = 0; i < pts.size(); ++i) {
      std::vector<double> r2;
      for (const auto& q : pts) r2.push_back((pts[i] - q).squaredNorm());
      std::nth_element(r2.begin(), r2.begin() + (k - 1), r2.end());
      ASSERT_NEAR(d[i] / std::sqrt(r2[k - 1]), 1.0, 1e-14) << "k " << k << " point " << i;
      worst = std::max(worst, std::abs(d[i] / std::sqrt(r2[k - 1]) - 1));
    }
  }
  std::printf("neighbour distances: lattice worst %.1e, brute force worst %.1e\n", worst_lattice,
              worst);
  const int threads = omp_get_max_threads();
  omp_set_num_threads(1);
  const auto one = kth_nearest_distance(pts, Box<3>{}, 32);
  omp_set_num_threads(2);
  const auto two = kth_nearest_distance(pts, Box<3>{}, 32);
  omp_set_num_threads(threads);
  EXPECT_EQ(one, two);
}

// Two clusters of 400 and 300 stars (sigma 0.03, masses 0.5-1.5 x 1e-3) 0.5
// apart along x and y; the window (width 0.4, 40 pixels, dx = 0.01) holds
// the first whole and misses the second (both checked with each star's h).
// h spans 0.020-0.108 (2-11 pixels: exact pixel integrals and centre
// sampling). Measured map mass / mass of the first cluster - 1 = 1.2e-6
// (cubic), 6.1e-7 (wendland-c4); bound 1e-3. Stellar mass taken as a
// mass-weighted mean instead of a column (an empty map) fails.
TEST(StellarMass, MapHoldsTheStarsInsideTheFrame) {
  TempDir dir;
  Stars s;
  const Vec<3> c1(0.3, 0.3, 0.5), c2(0.8, 0.8, 0.5);
  add_cluster(s, 400, c1, 0.03, 1e-3, 1);
  add_cluster(s, 300, c2, 0.03, 1e-3, 2);
  const std::string path = dir.file("clusters.h5");
  write_stars(path, s);
  for (const char* kernel : {"cubic", "wendland-c4"}) {
    const GasInput g = read_stars(path, kernel);
    ASSERT_EQ(g.pos.size(), 700u);
    double inside = 0;
    for (std::size_t i = 0; i < g.pos.size(); ++i) {
      const double reach =
          std::max(std::abs(g.pos[i][0] - c1[0]), std::abs(g.pos[i][1] - c1[1])) + g.h[i];
      if (i < 400) {
        ASSERT_LT(reach, 0.2) << "star " << i << " of the first cluster reaches the frame's edge";
        inside += g.mass[i];
      } else {
        const double gap =
            std::min(std::abs(g.pos[i][0] - c1[0]), std::abs(g.pos[i][1] - c1[1])) - g.h[i];
        ASSERT_GT(gap, 0.2) << "star " << i << " of the second cluster reaches into the frame";
      }
    }
    const Picture p = render(g, stellar_view(c1, 0.4, 40), KernelTables(kernel));
    const double err = map_mass(p) / inside - 1;
    std::printf("%s: stellar map mass / stars in the frame - 1 = %.2e (h %.3g to %.3g)\n", kernel,
                err, *std::min_element(g.h.begin(), g.h.end()),
                *std::max_element(g.h.begin(), g.h.end()));
    EXPECT_NEAR(err, 0.0, 1e-3) << kernel;
    EXPECT_EQ(p.name, "stellar mass surface density");
  }
}

// A cluster of 300 stars (sigma 0.01) at (0.62, 0.37, 0.45) on a uniform
// field of 3000 stars in the unit periodic box: the brightest pixel (128 per
// side, dx = 0.0078) is within 1.5 pixels of the cluster's centre along
// every line of sight. Measured offsets at most 0.14 pixels (the cluster's
// own sampling noise: sigma / sqrt(300) = 0.07 pixels per axis); bound 1.5
// pixels. An empty stellar map (mass not deposited) fails.
TEST(StellarMass, ClusterPeaksAtItsPosition) {
  TempDir dir;
  Stars s;
  std::mt19937_64 rng(4);
  std::uniform_real_distribution<double> u(0, 1);
  for (int i = 0; i < 3000; ++i) {
    s.pos.emplace_back(u(rng), u(rng), u(rng));
    s.mass.push_back(1e-3);
  }
  const Vec<3> c(0.62, 0.37, 0.45);
  add_cluster(s, 300, c, 0.01, 1e-3, 3);
  const std::string path = dir.file("cluster.h5");
  write_stars(path, s, Box<3>::cubic(1.0));
  const GasInput g = read_stars(path, "");
  EXPECT_EQ(g.kernel, "cubic");
  double total = 0;
  for (double m : g.mass) total += m;
  double worst = 0;
  for (int axis : {0, 1, 2}) {
    View v;
    v.quantity = kStellarMass;
    v.axis = axis;
    v.pixels = 128;
    const Picture p = render(g, v, cubic());
    const auto at = std::max_element(p.values.begin(), p.values.end()) - p.values.begin();
    const double dx = 1.0 / 128;
    const double x = (at % 128 + 0.5) * dx, y = (at / 128 + 0.5) * dx;
    const auto ax = image_axes(axis);
    const double off = std::max(std::abs(x - c[ax[0]]), std::abs(y - c[ax[1]])) / dx;
    worst = std::max(worst, off);
    EXPECT_LT(off, 1.5) << "axis " << axis << ": peak at (" << x << ", " << y << ")";
    // The whole periodic box holds every star once (measured at most 1.5e-8;
    // bound 1e-6).
    EXPECT_NEAR(map_mass(p) / total, 1.0, 1e-6) << axis;
    std::printf("axis %d: periodic map mass / stars - 1 = %.1e\n", axis, map_mass(p) / total - 1);
  }
  std::printf("cluster peak: at most %.2f pixels from the cluster's centre\n", worst);
}

// 20000 stars of a Plummer sphere (M = 1, a = 1) against Sigma(R) = M a^2 /
// (pi (a^2 + R^2)^2) in annuli from 0.1 a to 5 a (Sigma falls by 700; 250
// pixels over 10 a): measured worst annulus 2.9 % (0.2-0.3 a; the others
// 0.2-2.0 %: Poisson noise of the stars per annulus plus the 32-neighbour
// smoothing); bound 10 %. Smoothing each star over all the stars (k = N)
// instead fails.
TEST(StellarMass, PlummerStarsGiveTheProjectedPlummerProfile) {
  TempDir dir;
  const auto p = ics::plummer(100000, 9, 1.0, 1.0, 1.0, 100.0);
  Stars s;
  for (std::size_t i = 0; i < p.size(); ++i) {
    s.pos.push_back(p.pos[i]);
    s.mass.push_back(p.mass[i]);
  }
  const std::string path = dir.file("plummer.h5");
  write_stars(path, s);
  const GasInput g = read_stars(path, "");
  const int n = 250;
  const double width = 10.0, dx = width / n;
  const Picture pic = render(g, stellar_view(Vec<3>::Zero(), width, n), cubic());
  const std::vector<double> edges{0.1, 0.2, 0.3, 0.5, 0.8, 1.2, 1.8, 3.0, 5.0};
  double worst = 0;
  for (std::size_t b = 0; b + 1 < edges.size(); ++b) {
    double sum = 0, ref = 0;
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i) {
        const double R = std::hypot(-0.5 * width + (i + 0.5) * dx, -0.5 * width + (j + 0.5) * dx);
        if (R < edges[b] || R >= edges[b + 1]) continue;
        sum += pic.values[j * n + i];
        ref += test::plummer_sigma(R, 1.0, 1.0);
      }
    ASSERT_GT(ref, 0);
    std::printf("Plummer stars: annulus %.1f-%.1f a: map / Sigma(R) = %.3f\n", edges[b],
                edges[b + 1], sum / ref);
    worst = std::max(worst, std::abs(sum / ref - 1));
    EXPECT_NEAR(sum / ref, 1.0, 0.10) << "annulus " << edges[b] << "-" << edges[b + 1];
  }
  std::printf("Plummer stars: worst annulus %.3f\n", worst);
}

// Each star's h is the distance to its 32nd nearest star counting itself,
// read through the snapshot: equal to brute force for 300 random stars in
// open space (31 or 33 neighbours fail), and 2 a on a periodic 8^3 lattice
// of spacing a whose stars were written one box side away (the shells
// counting the star hold 1, 7, 19, 27, 33 stars; wrapped into the box, and
// minimum-image distances). Measured |h / h_ref - 1| < 1e-15; bound 1e-12.
TEST(StellarMass, StarsAreSmoothedOverTheirNearest32) {
  TempDir dir;
  Stars r;
  std::mt19937_64 rng(8);
  std::uniform_real_distribution<double> u(-1, 1);
  for (int i = 0; i < 300; ++i) {
    r.pos.emplace_back(u(rng), u(rng), 0.2 * u(rng));
    r.mass.push_back(1.0);
  }
  const std::string random_path = dir.file("random.h5");
  write_stars(random_path, r);
  const GasInput gr = read_stars(random_path, "");
  EXPECT_EQ(kStarNeighbours, 32);
  for (std::size_t i = 0; i < r.pos.size(); ++i) {
    std::vector<double> r2;
    for (const auto& q : r.pos) r2.push_back((r.pos[i] - q).squaredNorm());
    std::sort(r2.begin(), r2.end());
    ASSERT_NEAR(gr.h[i] / std::sqrt(r2[31]), 1.0, 1e-12) << i;
  }

  Stars s;
  const double L = 2.0, a = L / 8;
  for (int z = 0; z < 8; ++z)
    for (int y = 0; y < 8; ++y)
      for (int x = 0; x < 8; ++x) {
        s.pos.emplace_back((x + 0.5) * a - L, (y + 0.5) * a, (z + 0.5) * a + L);
        s.mass.push_back(1.0);
      }
  const std::string path = dir.file("lattice.h5");
  write_stars(path, s, Box<3>::cubic(L));
  const GasInput g = read_stars(path, "");
  for (std::size_t i = 0; i < g.h.size(); ++i) {
    ASSERT_NEAR(g.h[i] / (2 * a), 1.0, 1e-12) << i;
    for (int d = 0; d < 3; ++d) {
      ASSERT_GE(g.pos[i][d], 0.0) << i;
      ASSERT_LT(g.pos[i][d], L) << i;
    }
  }
}

// A set of three pieces (stars in the first and last, none in the middle
// one) reads as the same stars, smoothing lengths and map as one file, to
// the bit: h is taken over the whole set, in file order.
TEST(StellarMass, SnapshotSetGivesTheSameMapAsOneFile) {
  TempDir dir;
  Stars s;
  add_cluster(s, 250, Vec<3>(0.4, 0.5, 0.5), 0.05, 1e-3, 7);
  const std::string one = dir.file("one.h5");
  write_stars(one, s);
  const std::size_t cut = 90, n = s.pos.size();
  std::array<ParticleStore<3>, 3> parts{test::store_with_stars(s, 0, cut, 10, 1),
                                        test::store_with_stars(s, cut, cut, 10, 2),
                                        test::store_with_stars(s, cut, n, 10, 3)};
  io::FilePiece piece;
  piece.num_files = 3;
  piece.total[0] = 30;
  piece.total[4] = n;
  io::SnapshotMeta meta;
  meta.time = 0.5;
  const std::string stem = dir.file("set.hdf5");
  for (int i = 0; i < 3; ++i)
    io::write_snapshot_piece(io::written_piece_path(stem, i, 3), parts[i], Box<3>{}, meta, piece);
  const GasInput a = read_stars(one, "");
  const GasInput b = read_stars(io::written_piece_path(stem, 1, 3), "");
  ASSERT_EQ(b.pos.size(), n);
  for (std::size_t i = 0; i < n; ++i) {
    ASSERT_EQ(a.pos[i], b.pos[i]) << i;
    ASSERT_EQ(a.mass[i], b.mass[i]) << i;
    ASSERT_EQ(a.h[i], b.h[i]) << i;
  }
  const View v = stellar_view(Vec<3>(0.4, 0.5, 0.5), 0.6, 64);
  EXPECT_EQ(render(a, v, cubic()).values, render(b, v, cubic()).values);
}

// Input errors name the file and say what would work.
TEST(StellarMass, InputErrorsNameTheFileAndTheFix) {
  TempDir dir;
  Stars none;
  const std::string gas_only = dir.file("gas_only.h5");
  write_stars(gas_only, none);
  std::string m = message_of([&] { read_stars(gas_only, ""); });
  EXPECT_NE(m.find("gas_only.h5"), std::string::npos) << m;
  EXPECT_NE(m.find("has no stars (PartType4)"), std::string::npos) << m;
  EXPECT_NE(m.find("--quantity column-density"), std::string::npos) << m;

  Stars one;
  add_cluster(one, 1, Vec<3>(0, 0, 0), 0.1, 1.0, 1);
  const std::string single = dir.file("single.h5");
  write_stars(single, one);
  m = message_of([&] { read_stars(single, ""); });
  EXPECT_NE(m.find("single.h5"), std::string::npos) << m;
  EXPECT_NE(m.find("single star"), std::string::npos) << m;

  // Two stars are enough: each one's h is the distance to the other.
  Stars two;
  two.pos = {Vec<3>(0, 0, 0), Vec<3>(0.3, 0.4, 0)};
  two.mass = {1.0, 2.0};
  const std::string pair = dir.file("pair.h5");
  write_stars(pair, two);
  const GasInput g2 = read_stars(pair, "");
  EXPECT_DOUBLE_EQ(g2.h[0], 0.5);
  EXPECT_DOUBLE_EQ(g2.h[1], 0.5);

  Stars stacked;
  for (int i = 0; i < 40; ++i) {
    stacked.pos.emplace_back(0.1, 0.2, 0.3);
    stacked.mass.push_back(1.0);
  }
  const std::string same = dir.file("same.h5");
  write_stars(same, stacked);
  m = message_of([&] { read_stars(same, ""); });
  EXPECT_NE(m.find("same.h5"), std::string::npos) << m;
  EXPECT_NE(m.find("shares its position"), std::string::npos) << m;

  View slice = stellar_view(Vec<3>(0, 0, 0), 1.0, 16);
  slice.slice = true;
  m = message_of([&] { render(g2, slice, cubic()); });
  EXPECT_NE(m.find("stellar-mass is a projection"), std::string::npos) << m;
  EXPECT_NE(m.find("--slice"), std::string::npos) << m;
  EXPECT_NE(m.find("pair.h5"), std::string::npos) << m;
}

}  // namespace
}  // namespace virial::render
