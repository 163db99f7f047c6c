//! `virial forces` on a periodic file (BoxSize > 0), end to end: --direct
//! (the Ewald sum) agrees with an independent lattice sum done here and, for
//! a lone particle, with the simple cubic lattice's published constant; the
//! TreePM and Ewald-table methods meet the accuracy goal against --direct
//! (median < 2e-3, 99th percentile < 1e-2), rows of OUT.h5 stay the rows of
//! IN.h5, and bad options are input errors (exit 2).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "io/snapshot.hpp"
#include "run_util.hpp"

namespace virial::validation {
namespace {

//! 3000 equal masses in a box of side 2: 60 % in four clumps, the rest uniform.
ParticleStore<3> clustered(std::size_t n, double L) {
  ParticleStore<3> s;
  s.resize(n, false);
  std::mt19937_64 rng(12);
  std::uniform_real_distribution<double> U(0.0, 1.0);
  std::vector<Vec<3>> c(4);
  for (auto& x : c) x = L * Vec<3>(U(rng), U(rng), U(rng));
  for (std::size_t i = 0; i < n; ++i) {
    Vec<3> x = L * Vec<3>(U(rng), U(rng), U(rng));
    if (U(rng) < 0.6) {
      const double X = std::min(U(rng), 0.99);
      const double r = std::min(0.04 * L / std::sqrt(std::pow(X, -2.0 / 3.0) - 1.0), 0.3 * L);
      const double ct = 2 * U(rng) - 1, ph = 6.283185307179586 * U(rng),
                   st = std::sqrt(1 - ct * ct);
      x = c[i % 4] + r * Vec<3>(st * std::cos(ph), st * std::sin(ph), ct);
    }
    for (int d = 0; d < 3; ++d) x[d] -= L * std::floor(x[d] / L);
    s.pos[i] = x;
    s.mass[i] = 2.0 / static_cast<double>(n);
    s.id[i] = 1000 + 7 * i;  // not the row index: the output must keep the file's order
    s.type[i] = ParticleType::Collisionless;
  }
  return s;
}

//! The periodic potential and acceleration (G = 1, per unit source mass)
//! at displacement d from a source in a box of side L, in GADGET-2's
//! convention (zero-mean potential: a uniform background of density -1/L^3),
//! by a direct sum over the source's images n L with weights w(|n L|) and a
//! background of density -w(|y|) / L^3, w = erfc((r - R0) / s) / 2 (R0 =
//! 14 L, s = 2 L; w = 1 within 1e-20 out to |d| < L). By Poisson's summation
//! formula the weighted sum differs from the periodic one by terms of order
//! exp(-(2 pi s / L)^2 / 4) ~ 1e-17; the background's part is, within the
//! flat core, the potential 4 pi int r w dr / L^3 - 2 pi |d|^2 / (3 L^3) and
//! the acceleration (4 pi / 3) d / L^3. `self`: the source's own images
//! (d = 0, the n = 0 term left out). Shares nothing with the Ewald code.
struct Periodic {
  double phi;
  Vec<3> acc;
};
Periodic lattice_sum(const Vec<3>& d, double L, bool self) {
  const double R0 = 14 * L, s = 2 * L, rmax = R0 + 7 * s;
  auto w = [&](double r) { return 0.5 * std::erfc((r - R0) / s); };
  const int nmax = static_cast<int>(std::ceil(rmax / L)) + 1;
  long double phi = 0, ax = 0, ay = 0, az = 0;
  for (int i = -nmax; i <= nmax; ++i)
    for (int j = -nmax; j <= nmax; ++j)
      for (int k = -nmax; k <= nmax; ++k) {
        if (self && i == 0 && j == 0 && k == 0) continue;
        const Vec<3> n = L * Vec<3>(i, j, k);
        const double wn = w(n.norm());
        if (wn < 1e-30) continue;
        const Vec<3> r = d - n;  // from the image to the target
        const double r1 = r.norm(), r3 = r1 * r1 * r1;
        phi -= wn / r1;
        ax -= wn * r[0] / r3;
        ay -= wn * r[1] / r3;
        az -= wn * r[2] / r3;
      }
  // int_0^rmax 4 pi r w(r) dr by Simpson's rule (smooth integrand).
  const int steps = 200000;
  const double hstep = rmax / steps;
  long double I = 0;
  for (int q = 0; q <= steps; ++q) {
    const double r = q * hstep;
    const double f = 4 * M_PI * r * w(r);
    I += (q == 0 || q == steps ? 1 : (q % 2 ? 4 : 2)) * f;
  }
  I *= hstep / 3;
  const double L3 = L * L * L;
  phi += I / L3 - 2 * M_PI / 3 * d.squaredNorm() / L3;
  const Vec<3> acc =
      Vec<3>(static_cast<double>(ax), static_cast<double>(ay), static_cast<double>(az)) +
      (4 * M_PI / 3) * d / L3;
  return {static_cast<double>(phi), acc};
}

//! d wrapped to the nearest image (each component in [-L/2, L/2]).
Vec<3> nearest(Vec<3> d, double L) {
  for (int k = 0; k < 3; ++k) d[k] -= L * std::round(d[k] / L);
  return d;
}

struct Errors {
  double median, p99;
};
Errors errors(const ParticleStore<3>& a, const ParticleStore<3>& ref) {
  std::vector<double> e(a.size());
  for (std::size_t i = 0; i < a.size(); ++i)
    e[i] = (a.acc[i] - ref.acc[i]).norm() / ref.acc[i].norm();
  std::sort(e.begin(), e.end());
  return {e[e.size() / 2], e[static_cast<std::size_t>(0.99 * (e.size() - 1))]};
}

}  // namespace

TEST(PeriodicForces, LatticeSumGivesTheSimpleCubicConstant) {
  // The reference itself: a lone particle's own images and background give
  // Phi = +2.8372974795 G m / L (the simple cubic lattice's constant;
  // Hernquist, Bouchet & Suto 1991). Measured: 2.837297479481 (difference
  // < 1e-12 from the 11-digit value); bound 1e-9.
  const Periodic p = lattice_sum(Vec<3>::Zero(), 2.0, true);
  std::printf("lattice sum, lone particle: Phi L / (G m) = %.12f\n", p.phi * 2.0);
  EXPECT_NEAR(p.phi * 2.0, 2.8372974795, 1e-9);
  EXPECT_LT(p.acc.norm(), 1e-12);
}

TEST(PeriodicForces, DirectIsThePeriodicSum) {
  // `virial forces --direct` against the lattice sum above, for 12 unequal
  // masses in a box of side 2 (all pairs farther apart than the softened
  // range 2.8 eps on every image) and for a lone particle. Measured: largest
  // relative difference 3.3e-14 in the accelerations, 2.6e-14 of the largest
  // |Phi| in the potentials; the lone particle 2.837297479481. Bounds 1e-9
  // (and 1e-9 relative for the lone particle): alpha 1 % larger in the
  // real-space erfc gives 4.6e-5 (forces) and 1.4e-5 (potentials), the
  // k-space force left out 1.0, the constant -pi / (alpha^2 L^3) left out
  // 3.6e-2 in the potentials and 2.8155 for the lone particle.
  const std::string dir = fresh_dir("periodic_forces_exact");
  const double L = 2.0, G = 0.5, eps = 1e-4;
  ParticleStore<3> s;
  const std::size_t n = 12;
  s.resize(n, false);
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> U(0.0, 1.0);
  for (std::size_t i = 0; i < n; ++i) {
    s.pos[i] = L * Vec<3>(U(rng), U(rng), U(rng));
    s.vel[i] = Vec<3>::Zero();
    s.mass[i] = 0.5 + U(rng);
    s.id[i] = 10 + i;
    s.type[i] = ParticleType::Collisionless;
  }
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = 0; j < i; ++j)
      ASSERT_GT(nearest(s.pos[i] - s.pos[j], L).norm(), 100 * eps) << "the set-up needs far pairs";
  io::SnapshotMeta meta;
  meta.softening = eps;
  io::write_snapshot(dir + "/in.h5", s, Box<3>::cubic(L), meta);
  ASSERT_EQ(virial("forces " + dir + "/in.h5 -o " + dir + "/direct.h5 --direct --G 0.5"), 0);
  const auto direct = io::read_particles<3>(dir + "/direct.h5");
  ASSERT_EQ(direct.store.size(), n);
  double worst_acc = 0, worst_phi = 0, phi_scale = 0;
  for (std::size_t i = 0; i < n; ++i) {
    ASSERT_EQ(direct.store.id[i], s.id[i]);
    double phi = 0;
    Vec<3> acc = Vec<3>::Zero();
    for (std::size_t j = 0; j < n; ++j) {
      const Periodic p = lattice_sum(nearest(s.pos[i] - s.pos[j], L), L, i == j);
      phi += G * s.mass[j] * p.phi;
      acc += G * s.mass[j] * p.acc;
    }
    worst_acc = std::max(worst_acc, (direct.store.acc[i] - acc).norm() / acc.norm());
    worst_phi = std::max(worst_phi, std::fabs(direct.store.potential[i] - phi));
    phi_scale = std::max(phi_scale, std::fabs(phi));
  }
  std::printf("--direct vs lattice sum: acceleration %.2e, potential %.2e (relative)\n", worst_acc,
              worst_phi / phi_scale);
  EXPECT_LT(worst_acc, 1e-9);
  EXPECT_LT(worst_phi / phi_scale, 1e-9);

  // One particle: Phi = 2.8372974795 G m / L, no force.
  ParticleStore<3> one;
  one.resize(1, false);
  one.pos[0] = Vec<3>(0.3, 1.1, 1.7);
  one.vel[0] = Vec<3>::Zero();
  one.mass[0] = 3.0;
  one.id[0] = 1;
  one.type[0] = ParticleType::Collisionless;
  io::write_snapshot(dir + "/one.h5", one, Box<3>::cubic(L), meta);
  ASSERT_EQ(virial("forces " + dir + "/one.h5 -o " + dir + "/one_direct.h5 --direct --G 0.5"), 0);
  const auto lone = io::read_particles<3>(dir + "/one_direct.h5");
  const double expected = 2.8372974795 * G * 3.0 / L;
  std::printf("--direct, lone particle: Phi L / (G m) = %.12f\n",
              lone.store.potential[0] * L / (G * 3.0));
  EXPECT_NEAR(lone.store.potential[0], expected, 1e-9 * expected);
  EXPECT_LT(lone.store.acc[0].norm(), 1e-12);
}

TEST(PeriodicForces, MethodsMeetTheGoalAgainstDirect) {
  const std::string dir = fresh_dir("periodic_forces");
  const double L = 2.0, eps = 1e-3;
  ParticleStore<3> s = clustered(3000, L);
  io::SnapshotMeta meta;
  meta.softening = eps;
  io::write_snapshot(dir + "/in.h5", s, Box<3>::cubic(L), meta);
  ASSERT_EQ(virial("forces " + dir + "/in.h5 -o " + dir + "/direct.h5 --direct --G 0.5"), 0);
  ASSERT_EQ(virial("forces " + dir + "/in.h5 -o " + dir + "/treepm.h5 --G 0.5"), 0);
  ASSERT_EQ(
      virial("forces " + dir + "/in.h5 -o " + dir + "/ewald.h5 --G 0.5 --periodic-method ewald"),
      0);
  ASSERT_EQ(virial("forces " + dir + "/in.h5 -o " + dir + "/pm48.h5 --G 0.5 --pm-grid 48"), 0);
  const auto direct = io::read_particles<3>(dir + "/direct.h5");
  for (std::size_t i = 0; i < s.size(); ++i) ASSERT_EQ(direct.store.id[i], s.id[i]);
  for (const char* m : {"treepm", "ewald", "pm48"}) {
    const auto r = io::read_particles<3>(dir + "/" + m + ".h5");
    for (std::size_t i = 0; i < s.size(); ++i) ASSERT_EQ(r.store.id[i], s.id[i]);
    const Errors e = errors(r.store, direct.store);
    std::printf("%s: median %.2e p99 %.2e\n", m, e.median, e.p99);
    EXPECT_LT(e.median, 2e-3);
    EXPECT_LT(e.p99, 1e-2);
  }
  // Bad options: exit status 2.
  EXPECT_EQ(virial("forces " + dir + "/in.h5 -o " + dir + "/x.h5 --pm-grid 8"), 2);
  EXPECT_EQ(virial("forces " + dir + "/in.h5 -o " + dir + "/x.h5 --pm-grid -4"), 2);
  EXPECT_EQ(virial("forces " + dir + "/in.h5 -o " + dir + "/x.h5 --periodic-method pm"), 2);
}

}  // namespace virial::validation
