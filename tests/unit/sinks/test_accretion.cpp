// Absorption and accretion: what goes in, and mass, momentum and angular
// momentum (orbital + spin) conserved to round-off.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "sink_test_util.hpp"
#include "sinks/accretion.hpp"
#include "sinks/merge.hpp"

using namespace virial;
using namespace virial::sinks;
using namespace virial::sinks::testing;

TEST(Absorb, ConservesMassMomentumAngularMomentum) {
  // 200 random particles absorbed one by one into particle 0 (a sink).
  ParticleStore<3> s = gas_store(201);
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> U(-1, 1);
  for (std::size_t i = 0; i < s.size(); ++i) {
    s.pos[i] = Vec<3>(U(rng), U(rng), U(rng)) + Vec<3>(3, -2, 1);
    s.vel[i] = Vec<3>(U(rng), U(rng), U(rng));
    s.mass[i] = 1 + U(rng) * 0.5;
  }
  s.type[0] = ParticleType::Sink;
  s.spin[0] = Vec<3>(0.1, 0.2, -0.3);
  const Totals before = totals(s);
  std::vector<std::uint8_t> removed(s.size(), 0);
  for (std::size_t g = 1; g < s.size(); ++g) {
    absorb(s, Box<3>::open(), 0, g);
    removed[g] = 1;
  }
  EXPECT_EQ(remove_particles(s, removed), 200u);
  ASSERT_EQ(s.size(), 1u);
  const Totals after = totals(s);
  // Measured |dp| = 3.7e-15 and |dL| = 4.0e-14 for M ~ 200, |p| ~ 100, |L| ~ 400
  // (relative 1e-16 to 1e-17); the bounds allow 50-200 times that, round-off only.
  EXPECT_NEAR(after.mass, before.mass, 1e-14 * before.mass);
  EXPECT_LT((after.p - before.p).norm(), 1e-14 * before.mass * 1.0);
  EXPECT_LT((after.L - before.L).norm(), 1e-14 * before.mass * 4.0);
  EXPECT_GT(s.spin[0].norm(), 1.0);  // the orbital part of the absorbed gas went into spin
}

TEST(RemoveParticles, KeepsTheOthersInOrder) {
  ParticleStore<3> s = gas_store(6);
  const std::vector<std::uint8_t> rm{0, 1, 0, 1, 1, 0};
  EXPECT_EQ(remove_particles(s, rm), 3u);
  ASSERT_EQ(s.size(), 3u);
  EXPECT_EQ(s.id[0], 1u);
  EXPECT_EQ(s.id[1], 3u);
  EXPECT_EQ(s.id[2], 6u);
  EXPECT_EQ(s.rho.size(), 3u);
  EXPECT_EQ(s.spin.size(), 3u);
}

TEST(Accretion, OnlyBoundGasInsideTheRadius) {
  // Sink of mass 1 at the origin, r_acc = 0.1, G = 1.
  ParticleStore<3> s = gas_store(6);
  s.type[0] = ParticleType::Sink;
  s.mass[0] = 1;
  s.accretion_radius[0] = 0.1;
  for (std::size_t i = 1; i < 6; ++i) s.mass[i] = 1e-3;
  const double v_circ = std::sqrt(1.0 / 0.05);                           // at r = 0.05
  s.pos[1] = Vec<3>(0.05, 0, 0), s.vel[1] = Vec<3>(0, 0.5 * v_circ, 0);  // bound: in
  s.pos[2] = Vec<3>(0, 0.05, 0), s.vel[2] = Vec<3>(3 * v_circ, 0, 0);    // unbound: out
  s.pos[3] = Vec<3>(0.2, 0, 0), s.vel[3] = Vec<3>(0, 0, 0);              // outside r_acc
  // Bound (e < 0) but with more angular momentum than a circular orbit at r_acc:
  // j = 0.09 * 3.6 = 0.324 > sqrt(G m r_acc) = 0.316, e = 6.5 - 11.1 < 0.
  s.pos[4] = Vec<3>(0, 0, 0.09), s.vel[4] = Vec<3>(3.6, 0, 0);
  s.pos[5] = Vec<3>(-0.02, 0.01, 0), s.vel[5] = Vec<3>(0.3, 0.1, -0.2);  // bound: in
  const Totals before = totals(s);
  std::vector<std::uint8_t> removed;
  EXPECT_EQ(accrete(s, Box<3>::open(), physics(1.0, 0.0), {}, removed), 2u);
  EXPECT_EQ(removed, (std::vector<std::uint8_t>{0, 1, 0, 0, 0, 1}));
  remove_particles(s, removed);
  const Totals after = totals(s);
  // Measured |dp| = 3.5e-18, |dL| = 0 (round-off of sums of ~1e-3).
  EXPECT_NEAR(after.mass, before.mass, 1e-15);
  EXPECT_LT((after.p - before.p).norm(), 1e-16);
  EXPECT_LT((after.L - before.L).norm(), 1e-17);
  EXPECT_NEAR(s.mass[0], 1.002, 1e-15);
}

TEST(Accretion, InactiveGasOrSinksWait) {
  ParticleStore<3> s = gas_store(2);
  s.type[0] = ParticleType::Sink;
  s.mass[0] = 1;
  s.accretion_radius[0] = 0.1;
  s.pos[1] = Vec<3>(0.05, 0, 0);
  std::vector<std::uint8_t> removed;
  EXPECT_EQ(accrete(s, Box<3>::open(), physics(1.0, 0.0), std::vector<std::uint8_t>{1, 0}, removed),
            0u);
  removed.clear();
  EXPECT_EQ(accrete(s, Box<3>::open(), physics(1.0, 0.0), std::vector<std::uint8_t>{0, 1}, removed),
            0u);
  removed.clear();
  EXPECT_EQ(accrete(s, Box<3>::open(), physics(1.0, 0.0), std::vector<std::uint8_t>{1, 1}, removed),
            1u);
}

TEST(Accretion, GoesToTheSinkItIsMostBoundTo) {
  ParticleStore<3> s = gas_store(3);
  for (int k : {0, 1}) {
    s.type[k] = ParticleType::Sink;
    s.accretion_radius[k] = 0.1;
  }
  s.mass[0] = 1, s.mass[1] = 3;
  s.pos[0] = Vec<3>(-0.04, 0, 0), s.pos[1] = Vec<3>(0.05, 0, 0);
  s.mass[2] = 1e-3;
  const auto t = accretion_targets(s, Box<3>::open(), physics(1.0, 0.0), {}, {});
  EXPECT_EQ(t[2], 1);  // -3.001/0.05 < -1.001/0.04
}

TEST(Accretion, AcrossAPeriodicBoundary) {
  // Box of side 1: a sink of mass 1 at x = 0.01 and bound gas at x = 0.98,
  // 0.03 away through the boundary (0.97 directly). It is accreted, and the
  // sink moves to the centre of mass of the pair at the gas's near image,
  // x = (0.01 - 1e-3 0.02) / 1.001, inside the box; the momentum is the sum.
  const Box<3> box = Box<3>::cubic(1.0);
  ParticleStore<3> s = gas_store(2);
  s.type[0] = ParticleType::Sink;
  s.mass[0] = 1;
  s.accretion_radius[0] = 0.05;
  s.pos[0] = Vec<3>(0.01, 0.5, 0.5);
  s.mass[1] = 1e-3;
  s.pos[1] = Vec<3>(0.98, 0.5, 0.5), s.vel[1] = Vec<3>(0.1, 0.2, 0);
  const Vec<3> p0 = s.mass[0] * s.vel[0] + s.mass[1] * s.vel[1];
  EXPECT_EQ(accretion_targets(s, Box<3>::open(), physics(1.0, 0.0), {}, {})[1],
            -1);  // 0.97 away: not in
  std::vector<std::uint8_t> removed;
  ASSERT_EQ(accrete(s, box, physics(1.0, 0.0), {}, removed), 1u);
  remove_particles(s, removed);
  ASSERT_EQ(s.size(), 1u);
  EXPECT_NEAR(s.pos[0][0], (0.01 - 1e-3 * 0.02) / 1.001, 1e-15);
  EXPECT_NEAR(s.pos[0][1], 0.5, 1e-15);
  EXPECT_LT((s.mass[0] * s.vel[0] - p0).norm(), 1e-18);
  // The spin is the pair's angular momentum about its centre of mass at the
  // near image: m_g (x_g - x_c) x (v_g - v_c) + m_s (...), |S| = 1e-3 x 0.03 x
  // 0.2 / 1.001 (reduced mass times lever times the transverse velocity).
  EXPECT_NEAR(s.spin[0].norm(), 1e-3 * 0.03 * 0.2 / 1.001, 1e-12);
}

TEST(Accretion, BindingInTheSoftenedPotential) {
  // Sink of mass 1 at the origin, softening eps = 0.1 (spline radius h_s =
  // 0.28), r_acc = 0.2, G = 1; two gas particles of mass 1e-3 at r = 1.5 eps
  // = 0.15 moving radially outwards (no angular momentum). There the pair
  // potential per G M is w(0.536) / h_s = -6.349 (softened, what gravity
  // moves them in) and -1 / r = -6.667 (unsoftened). Particle 1 has
  // v^2 / 2 = 6.5 M: bound without softening (e = -0.17), unbound with it
  // (e = +0.15): it stays. Particle 2 has v^2 / 2 = 6.2 M: bound in both
  // (e = -0.15): it is accreted. Mutation: the unsoftened -G M / r takes both.
  ParticleStore<3> s = gas_store(3);
  s.type[0] = ParticleType::Sink;
  s.mass[0] = 1;
  s.accretion_radius[0] = 0.2;
  s.mass[1] = s.mass[2] = 1e-3;
  const double M = 1.001;
  s.pos[1] = Vec<3>(0.15, 0, 0), s.vel[1] = Vec<3>(std::sqrt(2 * 6.5 * M), 0, 0);
  s.pos[2] = Vec<3>(0, -0.15, 0), s.vel[2] = Vec<3>(0, -std::sqrt(2 * 6.2 * M), 0);
  const Physics g = physics(1.0, 0.1);
  EXPECT_NEAR(g.pair_potential(0.15), -6.3489, 1e-4);
  const auto t = accretion_targets(s, Box<3>::open(), g, {}, {});
  EXPECT_EQ(t[1], -1);
  EXPECT_EQ(t[2], 0);
  // Unsoftened, both are bound (the test's premise).
  const auto t0 = accretion_targets(s, Box<3>::open(), physics(1.0, 0.0), {}, {});
  EXPECT_EQ(t0[1], 0);
  EXPECT_EQ(t0[2], 0);
}

TEST(Accretion, CircularOrbitInTheSoftenedPotential) {
  // r_acc = 0.2 inside the spline radius h_s = 0.28: the circular orbit at
  // r_acc has j^2 = G M g(r_acc) r_acc^4 = 0.1873 M (softened force factor
  // g(0.2) = 117.0), below the Keplerian G M r_acc = 0.2 M. A bound particle
  // (e = -2.5 M) at r = 0.19 moving tangentially with j^2 = 0.195 M (between
  // the two) is not accreted; with j^2 = 0.18 M it is. Mutation: the
  // Keplerian threshold takes the first.
  ParticleStore<3> s = gas_store(2);
  s.type[0] = ParticleType::Sink;
  s.mass[0] = 1;
  s.accretion_radius[0] = 0.2;
  s.mass[1] = 1e-3;
  const double M = 1.001, v = std::sqrt(0.195 * M) / 0.19;
  s.pos[1] = Vec<3>(0.19, 0, 0), s.vel[1] = Vec<3>(0, v, 0);
  const Physics g = physics(1.0, 0.1);
  EXPECT_NEAR(g.circular_j2(M, 0.2) / M, 0.18726, 1e-4);
  ASSERT_LT(0.5 * v * v + M * g.pair_potential(0.19), 0);  // bound
  EXPECT_EQ(accretion_targets(s, Box<3>::open(), g, {}, {})[1], -1);
  s.vel[1] *= std::sqrt(0.18 / 0.195);
  EXPECT_EQ(accretion_targets(s, Box<3>::open(), g, {}, {})[1], 0);
}
