// Friends-of-friends against the O(N^2) reference, group properties across
// the periodic boundary, and M200 of a singular isothermal sphere
// (docs/physics.md §20).
#include <gtest/gtest.h>
#include <omp.h>

#include <cmath>
#include <cstdio>
#include <random>

#include "halo/fof.hpp"
#include "halo/groups.hpp"

using namespace virial;
using namespace virial::halo;

namespace {

//! Deterministic uniform [0, 1).
struct Rng {
  std::mt19937_64 g;
  explicit Rng(std::uint64_t s) : g(s) {}
  double operator()() { return double(g() >> 11) * 0x1.0p-53; }
  double normal() {
    const double u1 = 1.0 - (*this)(), u2 = (*this)();
    return std::sqrt(-2.0 * std::log(u1)) * std::cos(2 * M_PI * u2);
  }
};

//! Gaussian clumps (one centred on the corner, so it straddles the periodic
//! boundary on all three axes) in a uniform background of a unit box.
std::vector<Vec<3>> clumps(std::uint64_t seed) {
  Rng r(seed);
  std::vector<Vec<3>> x;
  const Vec<3> centres[] = {
      {0.0, 0.0, 0.0}, {0.3, 0.6, 0.5}, {0.7, 0.2, 0.8}, {0.5, 0.5, 0.1}, {0.85, 0.85, 0.4}};
  const int counts[] = {600, 400, 300, 200, 100};
  const double widths[] = {0.03, 0.02, 0.04, 0.015, 0.01};
  for (int c = 0; c < 5; ++c)
    for (int i = 0; i < counts[c]; ++i) {
      Vec<3> p;
      for (int d = 0; d < 3; ++d) p[d] = centres[c][d] + widths[c] * r.normal();
      x.push_back(p);
    }
  for (int i = 0; i < 1500; ++i) x.push_back(Vec<3>(r(), r(), r()));
  return x;
}

}  // namespace

TEST(Fof, TreeEqualsBruteForcePeriodicAndOpen) {
  for (std::uint64_t seed : {1u, 2u, 3u}) {
    const auto x = clumps(seed);
    for (double link : {0.005, 0.01, 0.02, 0.04}) {
      const Box<3> box = Box<3>::cubic(1.0);
      const auto a = fof_labels(x, box, link), b = fof_labels_brute_force(x, box, link);
      EXPECT_EQ(a, b) << "periodic, seed " << seed << " link " << link;
      const auto c = fof_labels(x, Box<3>::open(), link);
      EXPECT_EQ(c, fof_labels_brute_force(x, Box<3>::open(), link)) << "open " << link;
    }
  }
}

TEST(Fof, ExactlyAtTheLinkingLengthLinks) {
  // A pair at exactly 0.25 (binary fractions: no rounding) links, a pair at
  // 0.25000001 does not, and a pair exactly 0.25 apart across the boundary links.
  const std::vector<Vec<3>> x = {{0.5, 0.5, 0.5},       {0.75, 0.5, 0.5},
                                 {0.5, 0.1, 0.9},       {0.5, 0.35000001, 0.9},
                                 {0.9375, 0.75, 0.125}, {0.1875, 0.75, 0.125}};
  const auto l = fof_labels(x, Box<3>::cubic(1.0), 0.25);
  EXPECT_EQ(l, (std::vector<std::uint32_t>{0, 0, 2, 3, 4, 4}));
  EXPECT_EQ(l, fof_labels_brute_force(x, Box<3>::cubic(1.0), 0.25));
}

TEST(Fof, LabelsDoNotDependOnThreads) {
  const auto x = clumps(7);
  const int saved = omp_get_max_threads();
  omp_set_num_threads(1);
  const auto a = fof_labels(x, Box<3>::cubic(1.0), 0.02);
  omp_set_num_threads(2);
  const auto b = fof_labels(x, Box<3>::cubic(1.0), 0.02);
  omp_set_num_threads(saved);
  EXPECT_EQ(a, b);
}

TEST(Fof, GroupsAcrossTheBoundaryAndTheirOrder) {
  const auto x = clumps(1);
  Particles p;
  p.pos = x;
  for (std::size_t i = 0; i < x.size(); ++i) {
    p.vel.push_back(Vec<3>(1.0, -2.0, 0.5));
    p.mass.push_back(1.0);
    p.potential.push_back(0.0);
    p.id.push_back(1000 + i);
  }
  const Box<3> box = Box<3>::cubic(1.0);
  const auto labels = fof_labels(x, box, 0.02);
  GroupOptions o;
  o.min_members = 20;
  o.vel_factor = 0.5;
  o.softening = 0.002;
  std::vector<double> mass(x.size(), 1.0);
  const auto groups = measure_groups(p, labels, box, o, x, mass);
  ASSERT_GE(groups.size(), 4u);
  // The corner clump (600 particles, width 0.03) is the largest: its centre of
  // mass and potential minimum near (0, 0, 0) by minimum image, inside [0, 1).
  const Group& g = groups[0];
  EXPECT_GT(g.len, 500u);
  EXPECT_LT(g.len, 620u);
  for (int d = 0; d < 3; ++d) {
    EXPECT_GE(g.pos[d], 0.0);
    EXPECT_LT(g.pos[d], 1.0);
  }
  // Measured offsets 2e-3 (com) and 4e-3 (potential minimum): sigma / sqrt(N) ~ 1e-3 and the core
  // noise.
  std::printf("corner clump: %u members, com offset %.4f, centre offset %.4f\n", g.len,
              box.separation(g.pos, Vec<3>::Zero()).norm(),
              box.separation(g.centre, Vec<3>::Zero()).norm());
  EXPECT_LT(box.separation(g.pos, Vec<3>::Zero()).norm(), 0.01);
  EXPECT_LT(box.separation(g.centre, Vec<3>::Zero()).norm(), 0.015);
  EXPECT_NEAR(g.vel[0], 0.5, 1e-12);
  EXPECT_NEAR(g.vel[1], -1.0, 1e-12);
  for (std::size_t k = 1; k < groups.size(); ++k) {
    EXPECT_GE(groups[k - 1].mass, groups[k].mass);
    if (groups[k - 1].mass == groups[k].mass) {
      EXPECT_LT(groups[k - 1].min_id, groups[k].min_id);
    }
    EXPECT_GE(groups[k].len, 20u);
  }
  std::size_t members = 0;
  for (const Group& G : groups) members += G.ids.size();
  EXPECT_LE(members, x.size());
}

TEST(Fof, SphericalOverdensityOfAList) {
  // Unit masses at r = 1, 2, 3, 4: mean densities 3 / (4 pi) k / r^3. With
  // threshold 3 / (4 pi) * 0.2: M(<r) = 0.2 r^3 first fails at r = 3 (3 < 5.4),
  // so M200 = 2 and R200 = (2 / 0.2)^(1/3).
  const double rho = 3.0 / (4.0 * M_PI) * 0.2;
  const auto [r, m] = spherical_overdensity({{3, 1}, {1, 1}, {4, 1}, {2, 1}}, rho);
  EXPECT_DOUBLE_EQ(m, 2.0);
  EXPECT_NEAR(r, std::cbrt(10.0), 1e-12);
  EXPECT_LT(spherical_overdensity({{1, 1}, {2, 1}}, 1e-6).first, 0.0);  // never below
  EXPECT_EQ(spherical_overdensity({{10, 1}}, 1.0).second, 0.0);
}

TEST(Fof, M200OfASingularIsothermalSphere) {
  // rho proportional to r^-2 out to R = 1, total mass 1: M(<r) = r, mean density
  // 3 / (4 pi r^2); with so_density = 3 / (4 pi 0.25) the analytic R200 = 0.5
  // and M200 = 0.5. 50 000 particles (radius uniform in [0, 1], isotropic) in
  // a periodic box of side 8.
  Rng r(5);
  const int n = 50000;
  Particles p;
  const Vec<3> c(4.0, 4.0, 4.0);
  for (int i = 0; i < n; ++i) {
    const double rad = r(), mu = 2 * r() - 1, phi = 2 * M_PI * r();
    const double s = std::sqrt(1 - mu * mu);
    p.pos.push_back(c + rad * Vec<3>(s * std::cos(phi), s * std::sin(phi), mu));
    p.vel.push_back(Vec<3>::Zero());
    p.mass.push_back(1.0 / n);
    p.potential.push_back(0.0);
    p.id.push_back(i + 1);
  }
  const Box<3> box = Box<3>::cubic(8.0);
  const auto labels = fof_labels(p.pos, box, 0.2 * std::cbrt(512.0 / n));
  GroupOptions o;
  o.so_density = 3.0 / (4.0 * M_PI * 0.25);
  o.softening = 0.01;
  const auto groups = measure_groups(p, labels, box, o, p.pos, p.mass);
  ASSERT_GE(groups.size(), 1u);
  const Group& g = groups[0];
  std::printf("SIS: M200 %.5f R200 %.5f (analytic 0.5, 0.5), centre offset %.4f, len %u\n", g.m200,
              g.r200, (g.centre - c).norm(), g.len);
  // Measured M200 0.4963, R200 0.4988 (centre offset 2e-4): Poisson noise of
  // M(<0.5) is 1 / sqrt(25000) = 0.6 %; tolerance 2 % (3 sigma).
  EXPECT_NEAR(g.m200, 0.5, 0.01);
  EXPECT_NEAR(g.r200, 0.5, 0.01);
  EXPECT_LT((g.centre - c).norm(), 0.02);
}

TEST(Fof, M200OfAnNfwHalo) {
  // NFW (Navarro, Frenk & White 1997) with r_s = 0.2 truncated at 2 (x = 10):
  // M(<r) = mu(r / r_s) / mu(10), mu(x) = ln(1 + x) - x / (1 + x). With the
  // threshold 3 M(<1) / (4 pi) the analytic R200 = 1 and M200 = mu(5) / mu(10)
  // = 0.64376. 50 000 particles (radii by inverting M(<r) by bisection).
  const auto mu = [](double x) { return std::log(1 + x) - x / (1 + x); };
  const double rs = 0.2, m200 = mu(5.0) / mu(10.0);
  Rng r(9);
  const int n = 50000;
  Particles p;
  const Vec<3> c(3.0, 3.0, 3.0);
  for (int i = 0; i < n; ++i) {
    const double target = r() * mu(10.0);
    double lo = 0, hi = 10;
    for (int it = 0; it < 60; ++it) (mu(0.5 * (lo + hi)) < target ? lo : hi) = 0.5 * (lo + hi);
    const double rad = rs * 0.5 * (lo + hi), cz = 2 * r() - 1, phi = 2 * M_PI * r();
    const double s = std::sqrt(1 - cz * cz);
    p.pos.push_back(c + rad * Vec<3>(s * std::cos(phi), s * std::sin(phi), cz));
    p.vel.push_back(Vec<3>::Zero());
    p.mass.push_back(1.0 / n);
    p.potential.push_back(0.0);
    p.id.push_back(i + 1);
  }
  const Box<3> box = Box<3>::cubic(6.0);
  const auto labels = fof_labels(p.pos, box, 0.2 * std::cbrt(216.0 / n));
  GroupOptions o;
  o.so_density = 3.0 * m200 / (4.0 * M_PI);
  o.softening = 0.005;
  const auto groups = measure_groups(p, labels, box, o, p.pos, p.mass);
  ASSERT_GE(groups.size(), 1u);
  const Group& g = groups[0];
  std::printf("NFW: M200 %.5f R200 %.5f (analytic %.5f, 1), centre offset %.4f\n", g.m200, g.r200,
              m200, (g.centre - c).norm());
  // Measured M200 0.64328 (-0.07 %), R200 0.99975; Poisson noise of M(<1) 0.6 %;
  // tolerance 2 %.
  EXPECT_NEAR(g.m200 / m200, 1.0, 0.02);
  EXPECT_NEAR(g.r200, 1.0, 0.02);
  EXPECT_LT((g.centre - c).norm(), 0.02);
}
