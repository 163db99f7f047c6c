// Direct summation: two-body analytic, an independent double loop, thread
// count independence, degenerate inputs.
#include <gtest/gtest.h>
#include <omp.h>

#include <cmath>
#include <random>

#include "core/errors.hpp"
#include "gravity/direct.hpp"
#include "gravity/tree_gravity.hpp"

using namespace virial;

namespace {

ParticleStore<3> random_store(std::size_t n, unsigned seed) {
  ParticleStore<3> s;
  s.resize(n, false);
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> U(-1, 1), Um(0.1, 2);
  for (std::size_t i = 0; i < n; ++i) {
    s.pos[i] = Vec<3>(U(rng), U(rng), U(rng));
    s.mass[i] = Um(rng);
    s.id[i] = i + 1;
    s.type[i] = i % 3 ? ParticleType::Collisionless : ParticleType::Gas;
  }
  return s;
}

// The spline softening of docs/physics.md §9, written independently of softening.hpp.
void ref_kernel(double r, double eps, double& g, double& w) {
  const double h = 2.8 * eps, u = r / h;
  if (eps == 0 || u >= 1) {
    g = 1 / (r * r * r);
    w = -1 / r;
  } else if (u < 0.5) {
    g = (10.666666666667 + u * u * (32 * u - 38.4)) / (h * h * h);
    w = (-2.8 + u * u * (5.333333333333 + u * u * (6.4 * u - 9.6))) / h;
  } else {
    g = (21.333333333333 - 48 * u + 38.4 * u * u - 10.666666666667 * u * u * u -
         0.066666666667 / (u * u * u)) /
        (h * h * h);
    w = (-3.2 + 0.066666666667 / u +
         u * u * (10.666666666667 + u * (-16 + u * (9.6 - 2.133333333333 * u)))) /
        h;
  }
}

}  // namespace

TEST(DirectGravity, TwoBodyAnalytic) {
  ParticleStore<3> s;
  s.resize(2, false);
  s.pos[0] = Vec<3>(0, 0, 0);
  s.pos[1] = Vec<3>(0, 3, 4);  // r = 5
  s.mass[0] = 2;
  s.mass[1] = 3;
  gravity::GravityParams p;
  p.G = 1.5;
  p.softening = 0.1;  // h_s = 0.28 < 5: Newtonian
  gravity::direct_gravity(s, p);
  // a_0 = G m_1 / r^2 towards particle 1.
  EXPECT_NEAR(s.acc_grav[0][1], 1.5 * 3 / 25 * 0.6, 1e-15);
  EXPECT_NEAR(s.acc_grav[0][2], 1.5 * 3 / 25 * 0.8, 1e-15);
  EXPECT_EQ(s.acc_grav[0][0], 0.0);
  EXPECT_NEAR(s.acc_grav[1][2], -1.5 * 2 / 25 * 0.8, 1e-15);
  EXPECT_NEAR(s.potential[0], -1.5 * 3 / 5, 1e-15);
  EXPECT_NEAR(s.potential[1], -1.5 * 2 / 5, 1e-15);
  EXPECT_NEAR(gravity::potential_energy(s), -1.5 * 2 * 3 / 5, 1e-14);
  // Inside the softening: r = 5 < h_s = 14, u = 5/14 in the inner branch.
  p.softening = 5.0;
  gravity::direct_gravity(s, p);
  const double h = 14.0, u = 5.0 / h;
  const double g = (10.666666666667 + u * u * (32 * u - 38.4)) / (h * h * h);
  EXPECT_NEAR(s.acc_grav[0][2], 1.5 * 3 * g * 4, 1e-15);
  EXPECT_NEAR(s.potential[1],
              1.5 * 2 * (-2.8 + u * u * (5.333333333333 + u * u * (6.4 * u - 9.6))) / h, 1e-15);
}

TEST(DirectGravity, MatchesIndependentDoubleLoop) {
  for (double eps : {0.0, 0.05, 0.5}) {
    ParticleStore<3> s = random_store(200, 11);
    gravity::GravityParams p;
    p.G = 0.7;
    p.softening = eps;
    gravity::direct_gravity(s, p);
    for (std::size_t i = 0; i < s.size(); ++i) {
      Vec<3> a = Vec<3>::Zero();
      double phi = 0;
      for (std::size_t j = 0; j < s.size(); ++j) {
        if (j == i) continue;
        const Vec<3> d = s.pos[i] - s.pos[j];
        double g, w;
        ref_kernel(d.norm(), eps, g, w);
        a -= p.G * s.mass[j] * g * d;
        phi += p.G * s.mass[j] * w;
      }
      EXPECT_LT((a - s.acc_grav[i]).norm(), 1e-12 * a.norm()) << i << " eps " << eps;
      EXPECT_NEAR(s.potential[i], phi, 1e-12 * std::abs(phi)) << i << " eps " << eps;
    }
  }
}

TEST(DirectGravity, ThreadCountIndependent) {
  ParticleStore<3> s1 = random_store(1000, 5), s2 = s1;
  gravity::GravityParams p;
  const int nt = omp_get_max_threads();
  omp_set_num_threads(1);
  gravity::direct_gravity(s1, p);
  omp_set_num_threads(2);
  gravity::direct_gravity(s2, p);
  omp_set_num_threads(nt);
  for (std::size_t i = 0; i < s1.size(); ++i) {
    EXPECT_EQ(s1.acc_grav[i], s2.acc_grav[i]);
    EXPECT_EQ(s1.potential[i], s2.potential[i]);
  }
}

TEST(DirectGravity, DegenerateInputs) {
  gravity::GravityParams p;
  ParticleStore<3> s;
  gravity::direct_gravity(s, p);  // N = 0
  EXPECT_EQ(s.acc_grav.size(), 0u);
  s = random_store(1, 1);
  gravity::direct_gravity(s, p);  // N = 1: nothing but itself
  EXPECT_EQ(s.acc_grav[0], Vec<3>::Zero());
  EXPECT_EQ(s.potential[0], 0.0);
  // All particles at one point: zero force, potential of the softened core.
  s = random_store(10, 2);
  for (auto& x : s.pos) x = Vec<3>(0.3, 0.3, 0.3);
  for (auto& m : s.mass) m = 0.1;
  p.softening = 0.02;
  gravity::direct_gravity(s, p);
  for (std::size_t i = 0; i < s.size(); ++i) {
    EXPECT_EQ(s.acc_grav[i], Vec<3>::Zero());
    EXPECT_NEAR(s.potential[i], -9 * 0.1 / 0.02, 1e-12);
  }
  p.softening = -1;
  EXPECT_THROW(gravity::direct_gravity(s, p), InputError);
}

// The sampled reference of bench_gravity --sampled-accuracy: the same sums in
// the same order as the full direct sum at the chosen particles, so equal to
// the last bit (a changed summation order or a dropped pair term fails it).
TEST(DirectGravity, AtTargetsIsTheFullSumAtThoseParticles) {
  ParticleStore<3> s = random_store(300, 11);
  gravity::GravityParams p;
  p.softening = 0.05;
  p.G = 1.3;
  const std::vector<std::size_t> targets = {0, 17, 299, 150, 17};
  const std::vector<Vec<3>> at = gravity::direct_gravity_at(s, p, targets);
  gravity::direct_gravity(s, p);
  ASSERT_EQ(at.size(), targets.size());
  for (std::size_t k = 0; k < targets.size(); ++k)
    for (int d = 0; d < 3; ++d) EXPECT_EQ(at[k][d], s.acc_grav[targets[k]][d]) << k;
  const std::vector<std::size_t> beyond = {300};
  EXPECT_THROW(gravity::direct_gravity_at(s, p, beyond), RuntimeFailure);
}
