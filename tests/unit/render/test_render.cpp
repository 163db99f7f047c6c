//! Projections and slices against exact answers: a uniform periodic box
//! (column density rho L, slice density rho), mass conservation on the map,
//! the Plummer (1911) sphere's projected density, thread independence.
#include <gtest/gtest.h>
#include <omp.h>

#include <cmath>
#include <cstdio>
#include <random>

#include "render/deposit.hpp"
#include "render/render.hpp"
#include "render_test_util.hpp"

namespace virial::render {
namespace {

double map_mass(const Picture& p) {
  const double dx = (p.extent[1] - p.extent[0]) / p.n;
  double s = 0;
  for (double v : p.values) s += v;
  return s * dx * dx;
}

double rms_rel(const std::vector<double>& v, double ref) {
  double s = 0;
  for (double x : v) s += (x / ref - 1) * (x / ref - 1);
  return std::sqrt(s / v.size());
}

const KernelTables& cubic() {
  static const KernelTables k("cubic");
  return k;
}

// A 24^3 lattice, rho = 1, L = 1, h = 2.29 spacings (50 neighbours): the
// column density is rho L = 1. Pixels 12 (h = 1.1 dx: exact pixel
// integrals), 64 (h = 6.1 dx: centre sampling) and 300 (h = 29 dx), each
// line of sight. Measured rms 2e-15 (12), 1.0e-3 (64), 1.0e-3 (300): the
// lattice's own ripple; bound 3 %. Without periodic images
// the edge pixels drop to ~0.5 and the rms is 0.07-0.11 (checked). Mass: measured
// errors 6e-8 (12 pixels), 9e-9 (64); bound 1e-6.
TEST(Render, UniformBoxColumnDensityIsRhoL) {
  const GasInput g = test::lattice_box(24);
  for (int pixels : {12, 64, 300})
    for (int axis : {0, 1, 2}) {
      View v;
      v.axis = axis;
      v.pixels = pixels;
      const Picture p = render(g, v, cubic());
      const double rms = rms_rel(p.values, 1.0);
      EXPECT_LT(rms, 0.03) << "pixels " << pixels << " axis " << axis;
      EXPECT_NEAR(map_mass(p), 1.0, 1e-6) << "periodic: every particle lands in the window";
      if (axis == 2) std::printf("uniform box, %d pixels: rms %.2e\n", pixels, rms);
    }
}

// A window offset by half a box and wider than the box (periodic images
// repeat): still rho L everywhere. Measured rms 1.0e-3; mass 1.4e-5 relative
// above 1.7^2 (centre sampling at h = 5 dx); bound 1e-4.
TEST(Render, UniformBoxShiftedAndWiderWindow) {
  const GasInput g = test::lattice_box(24);
  View v;
  v.center = std::array<double, 3>{0.0, 1.0, 0.3};
  v.width = 1.7;
  v.pixels = 90;
  const Picture p = render(g, v, cubic());
  EXPECT_LT(rms_rel(p.values, 1.0), 0.03);
  EXPECT_NEAR(map_mass(p) / (1.7 * 1.7), 1.0, 1e-4);
  std::printf("shifted window: rms %.2e\n", rms_rel(p.values, 1.0));
}

// Slice through the lattice at z between and on lattice planes: the SPH
// density of a 50-neighbour lattice. Measured rms 1.6e-3 (z = 0.5) and 2.7e-3
// (z = 0.51); a wrong 3D norm or a column kernel used here is off by > 10 %.
// Temperature of constant u is exactly (gamma - 1) u (normalised slice).
TEST(Render, UniformBoxSliceGivesRho) {
  GasInput g = test::lattice_box(24);
  g.field.assign(g.pos.size(), 2.5);
  for (double z : {0.5, 0.51}) {
    View v;
    v.slice = true;
    v.quantity = "density";
    v.center = std::array<double, 3>{0.5, 0.5, z};
    v.pixels = 100;
    const Picture p = render(g, v, cubic());
    EXPECT_LT(rms_rel(p.values, 1.0), 0.01) << "z " << z;
    std::printf("slice z = %.2f: rms %.2e\n", z, rms_rel(p.values, 1.0));
    v.quantity = "temperature";
    const Picture t = render(g, v, cubic());
    for (double x : t.values) ASSERT_NEAR(x, 2.5, 1e-12);
  }
}

// Mass-weighted projections of a constant field are that constant.
TEST(Render, WeightedProjectionOfConstantField) {
  GasInput g = test::plummer_gas(20000);
  g.field.assign(g.pos.size(), 3.0);
  View v;
  v.quantity = "temperature";
  v.pixels = 64;
  v.width = 4.0;
  v.center = std::array<double, 3>{0, 0, 0};
  const Picture p = render(g, v, cubic());
  for (double x : p.values) ASSERT_NEAR(x, 3.0, 1e-12);
}

// Every kernel, and particles far smaller and far larger than a pixel: the
// map holds the particles' mass when the window covers them all. Measured
// relative errors (cubic): 4e-15 for h < 4 pixels (exact pixel integrals),
// 2e-8 for h = 15 pixels (centre sampling); every kernel: at most 4.5e-8.
// Bound 1e-3.
TEST(Render, MapHoldsTheMass) {
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> u(-1, 1);
  double worst = 0;
  for (const char* name : {"cubic", "quintic", "wendland-c2", "wendland-c4", "wendland-c6"}) {
    const KernelTables k(name);
    for (double h : {1e-4, 0.003, 0.02, 0.05, 0.3}) {
      GasInput g;
      g.path = "random";
      for (int i = 0; i < 2000; ++i) {
        g.pos.emplace_back(u(rng), u(rng), u(rng));
        g.mass.push_back(1e-3 * (1 + 0.5 * u(rng)));
        g.h.push_back(h * (1 + 0.3 * u(rng)));
        g.rho.push_back(1.0);
      }
      double m = 0;
      for (double x : g.mass) m += x;
      View v;
      v.pixels = 100;  // dx = 0.02 + 0.04 h
      v.width = 2.0 + 2.6 * h;
      v.center = std::array<double, 3>{0, 0, 0};
      const Picture p = render(g, v, k);
      EXPECT_NEAR(map_mass(p) / m, 1.0, 1e-3) << name << " h " << h;
      worst = std::max(worst, std::abs(map_mass(p) / m - 1));
    }
  }
  std::printf("mass on the map, every kernel and h: max relative error %.1e\n", worst);
}

// A window that cuts through the gas: the map's mass equals each particle's
// mass times the fraction of its column kernel inside the window, computed
// here independently by a 400 x 400 midpoint sum over the particle's support.
// Measured relative difference 9e-5 (mostly the reference's own midpoint
// error); bound 1e-3.
TEST(Render, MapHoldsTheMassInsideACutWindow) {
  const GasInput g = test::plummer_gas(3000);
  View v;
  v.pixels = 50;
  v.width = 1.0;
  v.center = std::array<double, 3>{0.2, -0.1, 0};
  const Picture p = render(g, v, cubic());
  const double x0 = -0.3, x1 = 0.7, y0 = -0.6, y1 = 0.4;
  double expect = 0;
  for (std::size_t i = 0; i < g.pos.size(); ++i) {
    const double x = g.pos[i][0], y = g.pos[i][1], h = g.h[i];
    if (x + h <= x0 || x - h >= x1 || y + h <= y0 || y - h >= y1) continue;
    if (x - h >= x0 && x + h <= x1 && y - h >= y0 && y + h <= y1) {
      expect += g.mass[i];
      continue;
    }
    constexpr int M = 400;
    double s = 0;
    for (int b = 0; b < M; ++b)
      for (int a = 0; a < M; ++a) {
        const double ux = -1 + (a + 0.5) * 2.0 / M, uy = -1 + (b + 0.5) * 2.0 / M;
        const double px = x + ux * h, py = y + uy * h;
        if (px >= x0 && px < x1 && py >= y0 && py < y1) s += cubic().column(ux * ux + uy * uy);
      }
    expect += g.mass[i] * s * (2.0 / M) * (2.0 / M);
  }
  EXPECT_NEAR(map_mass(p) / expect, 1.0, 1e-3);
  std::printf("cut window: map %.8f, expected %.8f\n", map_mass(p), expect);
}

// Plummer sphere, 4e5 particles: pixel averages binned in R (0.1 dex from
// 0.3 a to 4 a) against the analytic Sigma(R) = M a^2 / (pi (a^2 + R^2)^2)
// averaged over the same pixels. Measured max |error| 1.3 % (Poisson noise
// of ~3e3 particles per bin and the smoothing over h); bound 5 % (issue).
// A 2D kernel norm or a missing line-of-sight integral fails by > 20 %.
TEST(Render, PlummerSigma) {
  const GasInput g = test::plummer_gas(400000);
  View v;
  v.pixels = 200;
  v.width = 10.0;
  v.center = std::array<double, 3>{0, 0, 0};
  for (int axis : {2, 0}) {
    v.axis = axis;
    const Picture p = render(g, v, cubic());
    const double dx = 10.0 / 200;
    const int nb = 12;
    std::vector<double> sm(nb, 0), sa(nb, 0);
    std::vector<int> cnt(nb, 0);
    for (int j = 0; j < 200; ++j)
      for (int i = 0; i < 200; ++i) {
        const double x = -5 + (i + 0.5) * dx, y = -5 + (j + 0.5) * dx;
        const double R = std::hypot(x, y);
        const int b = static_cast<int>(std::floor((std::log10(R) - std::log10(0.3)) / 0.1));
        if (b < 0 || b >= nb || R > 4.0) continue;
        sm[b] += p.values[j * 200 + i];
        sa[b] += test::plummer_sigma(R, 1.0, 1.0);
        ++cnt[b];
      }
    double worst = 0;
    for (int b = 0; b < nb; ++b) {
      if (cnt[b] == 0) continue;
      const double err = sm[b] / sa[b] - 1;
      worst = std::max(worst, std::abs(err));
      EXPECT_LT(std::abs(err), 0.05) << "bin " << b << " axis " << axis;
    }
    std::printf("Plummer, axis %d: max |Sigma error| %.2e\n", axis, worst);
  }
}

// One thread or two: the same map to round-off (per-thread buffers).
// Measured max relative difference 4.4e-15; bound 1e-12.
TEST(Render, ThreadCountDoesNotMatter) {
  const GasInput g = test::plummer_gas(50000);
  View v;
  v.pixels = 128;
  v.width = 6.0;
  v.center = std::array<double, 3>{0, 0, 0};
  const int before = omp_get_max_threads();
  omp_set_num_threads(1);
  const Picture a = render(g, v, cubic());
  omp_set_num_threads(2);
  const Picture b = render(g, v, cubic());
  omp_set_num_threads(before);
  double worst = 0;
  for (std::size_t k = 0; k < a.values.size(); ++k)
    if (a.values[k] > 0) worst = std::max(worst, std::abs(b.values[k] / a.values[k] - 1));
  EXPECT_LT(worst, 1e-12);
  std::printf("threads 1 vs 2: max relative difference %.1e\n", worst);
}

// Image axes: --axis z shows (x, y), y shows (x, z), x shows (y, z); pixel
// (i, j) sits at first-axis index i. Gas only at small x and large z.
TEST(Render, AxisConventions) {
  EXPECT_EQ(image_axes(2), (std::array<int, 2>{0, 1}));
  EXPECT_EQ(image_axes(1), (std::array<int, 2>{0, 2}));
  EXPECT_EQ(image_axes(0), (std::array<int, 2>{1, 2}));
  GasInput g;
  g.path = "blob";
  g.pos.emplace_back(-0.8, 0.0, 0.8);
  g.mass.push_back(1);
  g.h.push_back(0.1);
  g.rho.push_back(1);
  g.pos.emplace_back(0.9, 0.9, -0.9);  // keeps the default window at [-1, 1]
  g.mass.push_back(1);
  g.h.push_back(0.1);
  g.rho.push_back(1);
  View v;
  v.axis = 1;  // shows (x, z): the blob at i = small, j = large
  v.pixels = 20;
  v.center = std::array<double, 3>{0, 0, 0};
  v.width = 2.0;
  const Picture p = render(g, v, cubic());
  EXPECT_GT(p.values[18 * 20 + 2], 0.0);
  EXPECT_EQ(p.values[2 * 20 + 18], 0.0);
  EXPECT_GT(p.values[1 * 20 + 19], 0.0);  // the other one at x = 0.9, z = -0.9
}

}  // namespace
}  // namespace virial::render
