// Tree gravity against direct summation on a Plummer sphere (accuracy table of
// docs/physics.md §14.5), exactness at theta = 0, thread independence, degenerate cases.
#include <gtest/gtest.h>
#include <omp.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "gravity/direct.hpp"
#include "gravity/tree_gravity.hpp"
#include "ics/plummer.hpp"
#include "tree/octree.hpp"

using namespace virial;

namespace {

struct Errors {
  double median, p99;
};

Errors accel_errors(const ParticleStore<3>& s, const std::vector<Vec<3>>& ref) {
  std::vector<double> e(s.size());
  for (std::size_t i = 0; i < s.size(); ++i) e[i] = (s.acc_grav[i] - ref[i]).norm() / ref[i].norm();
  std::sort(e.begin(), e.end());
  return {e[e.size() / 2], e[static_cast<std::size_t>(0.99 * e.size())]};
}

class TreeVsDirect : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    store_ = new ParticleStore<3>(ics::plummer(20000, 2026));
    tree_ = new tree::Octree<3>(tree::build(*store_, Box<3>::open(), tree::TreeParams{}));
    gravity::GravityParams p;
    p.softening = 0.0;  // the table of docs/physics.md §14.5 is unsoftened
    ParticleStore<3> d = *store_;
    gravity::direct_gravity(d, p);
    ref_acc_ = new std::vector<Vec<3>>(d.acc_grav);
    ref_epot_ = gravity::potential_energy(d);
  }
  static void TearDownTestSuite() {
    delete store_;
    delete tree_;
    delete ref_acc_;
  }
  static Errors run(double theta, bool quad, double eps = 0.0) {
    gravity::GravityParams p;
    p.softening = eps;
    p.theta = theta;
    p.quadrupole = quad;
    ParticleStore<3> s = *store_;
    gravity::tree_gravity(s, *tree_, p, gravity::GeometricOpening::from(p));
    return accel_errors(s, *ref_acc_);
  }
  static inline ParticleStore<3>* store_ = nullptr;
  static inline tree::Octree<3>* tree_ = nullptr;
  static inline std::vector<Vec<3>>* ref_acc_ = nullptr;
  static inline double ref_epot_ = 0.0;
};

}  // namespace

TEST_F(TreeVsDirect, DefaultAccuracy) {
  const Errors e = run(0.5, true);
  std::printf("default: median %.3g p99 %.3g\n", e.median, e.p99);
  // Measured p99 9.3e-4 (median 1.2e-4). Bound 1 %, the accuracy the default
  // settings promise (docs/benchmarks.md); the table test below is tighter.
  EXPECT_LT(e.p99, 0.01);
}

TEST_F(TreeVsDirect, MatchesOrBeatsPhysicsTable) {
  // docs/physics.md §14.5 (Plummer N = 2e4, no softening): median / 99th percentile.
  struct Row {
    double theta;
    bool quad;
    double median, p99;
  };
  const Row rows[] = {{0.5, false, 1.4e-3, 9.7e-3},
                      {0.7, false, 3.5e-3, 2.3e-2},
                      {0.5, true, 4.1e-4, 2.1e-3},
                      {0.7, true, 1.5e-3, 8.0e-3}};
  for (const Row& r : rows) {
    const Errors e = run(r.theta, r.quad);
    EXPECT_LT(e.median, 1.05 * r.median) << "theta " << r.theta << " quad " << r.quad;
    EXPECT_LT(e.p99, 1.05 * r.p99) << "theta " << r.theta << " quad " << r.quad;
    std::printf("theta %.1f %s: median %.3g  p99 %.3g\n", r.theta, r.quad ? "quad" : "mono",
                e.median, e.p99);
  }
}

TEST_F(TreeVsDirect, QuadrupoleBeatsMonopoleAndErrorGrowsWithTheta) {
  const Errors m5 = run(0.5, false), q5 = run(0.5, true), q3 = run(0.3, true), q8 = run(0.8, true);
  std::printf("medians: mono 0.5 %.3g, quad 0.3 %.3g, 0.5 %.3g, 0.8 %.3g\n", m5.median, q3.median,
              q5.median, q8.median);
  // Measured medians: monopole theta 0.5 4.7e-4; quadrupole theta 0.3 2.4e-5,
  // 0.5 1.2e-4, 0.8 7.1e-4. Quadrupole at 0.5 is 0.26 of the monopole's
  // (bound 0.5: a broken quadrupole gives the monopole's error).
  EXPECT_LT(q5.median, 0.5 * m5.median);
  EXPECT_LT(q3.median, q5.median);
  EXPECT_LT(q5.median, q8.median);
  EXPECT_GT(q8.median, 1e-4);  // a walk that opened everything would be exact
}

TEST_F(TreeVsDirect, PotentialEnergy) {
  gravity::GravityParams p;
  p.softening = 0.0;
  ParticleStore<3> s = *store_;
  gravity::tree_gravity(s, *tree_, p, gravity::GeometricOpening::from(p));
  std::printf("E_pot tree / direct - 1 = %.3g\n", gravity::potential_energy(s) / ref_epot_ - 1);
  // Measured -8.6e-7 (the per-particle errors of 1e-4 average out). Bound
  // 1e-5, ten times that (N = 1e5: 4.7e-6 with quadrupoles, -3.4e-5
  // monopole only; docs/benchmarks.md).
  EXPECT_NEAR(gravity::potential_energy(s) / ref_epot_, 1.0, 1e-5);
}

TEST_F(TreeVsDirect, RelativeOpening) {
  gravity::GravityParams p;
  p.softening = 0.0;
  ParticleStore<3> s = *store_;
  s.acc_grav = *ref_acc_;  // a_old
  p.relative_tolerance = 0.0025;
  gravity::tree_gravity(s, *tree_, p, gravity::RelativeOpening::from(p));
  const Errors tight = accel_errors(s, *ref_acc_);
  s.acc_grav = *ref_acc_;
  p.relative_tolerance = 0.02;
  const auto st = gravity::tree_gravity(s, *tree_, p, gravity::RelativeOpening::from(p));
  const Errors loose = accel_errors(s, *ref_acc_);
  // Measured: alpha 0.0025 median 1.4e-4, p99 4.4e-4; alpha 0.02 median
  // 5.3e-4, p99 2.3e-3. Bound 1 % as for the default opening.
  EXPECT_LT(tight.p99, 0.01);
  EXPECT_LT(tight.median, loose.median);
  EXPECT_GT(st.node_interactions, 0u);
  std::printf("relative alpha 0.0025: median %.3g p99 %.3g; 0.02: %.3g %.3g\n", tight.median,
              tight.p99, loose.median, loose.p99);
}

TEST_F(TreeVsDirect, ThetaZeroIsDirectSummation) {
  gravity::GravityParams p;
  p.softening = 0.0;
  p.theta = 0.0;
  for (auto prec : {gravity::FarField::Double, gravity::FarField::Single}) {
    ParticleStore<3> s = *store_;
    const auto st = gravity::tree_gravity(s, *tree_, p, gravity::GeometricOpening::from(p), prec);
    EXPECT_EQ(st.node_interactions, 0u);
    EXPECT_EQ(st.particle_interactions, 20000ull * 19999ull);
    // Double: round-off only. Single: float far-field terms.
    const double tol = prec == gravity::FarField::Double ? 1e-11 : 2e-5;
    for (std::size_t i = 0; i < s.size(); ++i)
      ASSERT_LT((s.acc_grav[i] - (*ref_acc_)[i]).norm(), tol * (*ref_acc_)[i].norm()) << i;
  }
}

TEST_F(TreeVsDirect, SingleFarFieldMatchesDoubleTwin) {
  gravity::GravityParams p;
  p.softening = 0.01;
  for (bool quad : {true, false}) {
    p.quadrupole = quad;
    ParticleStore<3> a = *store_, b = *store_;
    const auto sa = gravity::tree_gravity(a, *tree_, p, gravity::GeometricOpening::from(p),
                                          gravity::FarField::Single);
    const auto sb = gravity::tree_gravity(b, *tree_, p, gravity::GeometricOpening::from(p),
                                          gravity::FarField::Double);
    EXPECT_EQ(sa.node_interactions, sb.node_interactions);
    double worst_a = 0, worst_p = 0;
    for (std::size_t i = 0; i < a.size(); ++i) {
      worst_a = std::max(worst_a, (a.acc_grav[i] - b.acc_grav[i]).norm() / b.acc_grav[i].norm());
      worst_p = std::max(worst_p, std::abs(a.potential[i] / b.potential[i] - 1));
    }
    EXPECT_LT(worst_a, 2e-5) << quad;
    EXPECT_LT(worst_p, 2e-6) << quad;
    EXPECT_GT(worst_a, 0.0);  // the two paths really differ in precision
  }
}

TEST_F(TreeVsDirect, SoftenedMatchesSoftenedDirect) {
  gravity::GravityParams p;
  p.softening = 0.05;  // h_s = 0.14: many near nodes and near particles
  ParticleStore<3> d = *store_, s = *store_;
  gravity::direct_gravity(d, p);
  gravity::tree_gravity(s, *tree_, p, gravity::GeometricOpening::from(p));
  const Errors e = accel_errors(s, d.acc_grav);
  double worst_phi = 0;
  for (std::size_t i = 0; i < s.size(); ++i)
    worst_phi = std::max(worst_phi, std::abs(s.potential[i] / d.potential[i] - 1));
  std::printf("softened: median %.3g p99 %.3g, E_pot - 1 = %.3g, worst potential %.3g\n", e.median,
              e.p99, gravity::potential_energy(s) / gravity::potential_energy(d) - 1, worst_phi);
  // Measured: median 1.2e-4, p99 9.7e-4, E_pot -8.5e-7, worst potential
  // 1.3e-4 (bound 2e-3 per particle). Bounds as for the unsoftened tree.
  EXPECT_LT(e.p99, 0.01);
  EXPECT_NEAR(gravity::potential_energy(s) / gravity::potential_energy(d), 1.0, 1e-5);
  for (std::size_t i = 0; i < s.size(); ++i)
    ASSERT_NEAR(s.potential[i], d.potential[i], 2e-3 * std::abs(d.potential[i])) << i;
  // theta = 0: every pair exact, so the SIMD softened kernel (near particles
  // and the group's own pairs, in float or double) must reproduce the scalar
  // double one of the direct sum to round-off.
  p.theta = 0.0;
  for (auto prec : {gravity::FarField::Double, gravity::FarField::Single}) {
    ParticleStore<3> t = *store_;
    const auto st = gravity::tree_gravity(t, *tree_, p, gravity::GeometricOpening::from(p), prec);
    EXPECT_EQ(st.particle_interactions, 20000ull * 19999ull);
    // Each particle's cost (the decomposition's weight): every other particle.
    for (std::size_t i = 0; i < t.size(); ++i) ASSERT_EQ(t.force_cost[i], 19999.0) << i;
    const double tol = prec == gravity::FarField::Double ? 1e-11 : 2e-5;
    for (std::size_t i = 0; i < t.size(); ++i) {
      ASSERT_LT((t.acc_grav[i] - d.acc_grav[i]).norm(), tol * d.acc_grav[i].norm()) << i;
      ASSERT_NEAR(t.potential[i], d.potential[i], tol * std::abs(d.potential[i])) << i;
    }
  }
}

TEST_F(TreeVsDirect, ThreadCountIndependent) {
  gravity::GravityParams p;
  ParticleStore<3> s1 = *store_, s2 = *store_;
  const int nt = omp_get_max_threads();
  omp_set_num_threads(1);
  const auto a = gravity::tree_gravity(s1, *tree_, p, gravity::GeometricOpening::from(p));
  omp_set_num_threads(2);
  const auto b = gravity::tree_gravity(s2, *tree_, p, gravity::GeometricOpening::from(p));
  omp_set_num_threads(nt);
  EXPECT_EQ(a.particle_interactions, b.particle_interactions);
  EXPECT_EQ(a.node_interactions, b.node_interactions);
  // The per-particle costs (store.force_cost) too, and they add up to the
  // walk's counts.
  double cost = 0;
  for (std::size_t i = 0; i < s1.size(); ++i) {
    ASSERT_EQ(s1.acc_grav[i], s2.acc_grav[i]);
    ASSERT_EQ(s1.potential[i], s2.potential[i]);
    ASSERT_EQ(s1.force_cost[i], s2.force_cost[i]);
    cost += s1.force_cost[i];
  }
  EXPECT_EQ(cost, static_cast<double>(a.particle_interactions + a.node_interactions));
}

// The exact answers below hold to round-off in the double twin and to float
// precision (a few 1e-7, summed in float) in the default single path.
double precision_tolerance(gravity::FarField prec) {
  return prec == gravity::FarField::Double ? 1e-14 : 1e-6;
}

TEST(TreeGravity, OneAndTwoParticles) {
  for (auto prec : {gravity::FarField::Double, gravity::FarField::Single}) {
    const double tol = precision_tolerance(prec);
    gravity::GravityParams p;
    p.softening = 0.01;
    ParticleStore<3> s;
    s.resize(1, false);
    s.pos[0] = Vec<3>(1, 2, 3);
    s.mass[0] = 1;
    auto t = tree::build(s, Box<3>::open(), tree::TreeParams{});
    gravity::tree_gravity(s, t, p, gravity::GeometricOpening::from(p), prec);
    EXPECT_EQ(s.acc_grav[0], Vec<3>::Zero());
    EXPECT_EQ(s.potential[0], 0.0);
    s.resize(2, false);
    s.pos[0] = Vec<3>(0, 0, 0);
    s.pos[1] = Vec<3>(2, 0, 0);
    s.mass[0] = 1;
    s.mass[1] = 3;
    t = tree::build(s, Box<3>::open(), tree::TreeParams{});
    gravity::tree_gravity(s, t, p, gravity::GeometricOpening::from(p), prec);
    for (std::size_t i = 0; i < 2; ++i) {
      const std::size_t j = 1 - i;
      const Vec<3> d = s.pos[j] - s.pos[i];
      const Vec<3> exact = s.mass[j] * d / 8;
      EXPECT_LT((s.acc_grav[i] - exact).norm(), tol * exact.norm());
      EXPECT_NEAR(s.potential[i], -s.mass[j] / 2, tol * s.mass[j] / 2);
    }
  }
}

TEST(TreeGravity, AllParticlesAtOnePoint) {
  for (auto prec : {gravity::FarField::Double, gravity::FarField::Single}) {
    gravity::GravityParams p;
    p.softening = 0.05;
    ParticleStore<3> s;
    s.resize(100, false);
    for (std::size_t i = 0; i < s.size(); ++i) {
      s.pos[i] = Vec<3>(0.5, -0.25, 1.0);
      s.mass[i] = 0.01;
      s.id[i] = i + 1;
    }
    auto t = tree::build(s, Box<3>::open(), tree::TreeParams{});
    gravity::tree_gravity(s, t, p, gravity::GeometricOpening::from(p), prec);
    const double exact = -99 * 0.01 / 0.05;  // the Plummer-equivalent centre value
    for (std::size_t i = 0; i < s.size(); ++i) {
      EXPECT_EQ(s.acc_grav[i], Vec<3>::Zero());
      EXPECT_NEAR(s.potential[i], exact, precision_tolerance(prec) * std::abs(exact));
    }
  }
}

TEST(TreeGravity, TwoDistantClustersUseNodes) {
  // Two tight clusters far apart: the far cluster must enter as a node.
  ParticleStore<3> s = ics::plummer(2000, 9, 1.0, 1.0, 0.01);
  for (std::size_t i = 1000; i < 2000; ++i) s.pos[i] += Vec<3>(10, 0, 0);
  gravity::GravityParams p;
  p.softening = 0.001;
  ParticleStore<3> d = s;
  auto t = tree::build(s, Box<3>::open(), tree::TreeParams{});
  const auto st = gravity::tree_gravity(s, t, p, gravity::GeometricOpening::from(p));
  gravity::direct_gravity(d, p);
  EXPECT_GT(st.node_interactions, 0u);
  EXPECT_LT(st.particle_interactions, 2000ull * 1999ull);
  std::printf("two clusters: E_pot - 1 = %.3g\n",
              gravity::potential_energy(s) / gravity::potential_energy(d) - 1);
  // Measured -9.9e-7. Bound 1e-5: the clusters' mutual energy is 1.7e-3 of
  // E_pot, so a far node 1 % wrong in mass is caught.
  EXPECT_NEAR(gravity::potential_energy(s) / gravity::potential_energy(d), 1.0, 1e-5);
}

TEST(TreeGravity, AccurateAfterRefitWithDrift) {
  // Particles drift out of their cells; the refitted tree must stay accurate.
  ParticleStore<3> s = ics::plummer(5000, 12);
  auto t = tree::build(s, Box<3>::open(), tree::TreeParams{});
  for (std::size_t i = 0; i < s.size(); ++i) s.pos[i] += 0.05 * s.vel[i];
  tree::refit(t, s);
  gravity::GravityParams p;
  p.softening = 0.01;
  ParticleStore<3> d = s;
  gravity::direct_gravity(d, p);
  gravity::tree_gravity(s, t, p, gravity::GeometricOpening::from(p));
  const Errors e = accel_errors(s, d.acc_grav);
  std::printf("refit: median %.3g p99 %.3g\n", e.median, e.p99);
  // Measured median 1.1e-4, p99 9.1e-4, as without the drift. Bounds those
  // of the freshly built tree.
  EXPECT_LT(e.p99, 0.01);
  EXPECT_LT(e.median, 1e-3);
}

TEST(TreeGravity, CgsScaleIsAccurate) {
  // A solar-mass Plummer sphere in cgs: float far-field terms must not overflow.
  const double G = 6.674e-8, M = 1.989e33, a = 1.2e11;
  ParticleStore<3> s = ics::plummer(4000, 21, G, M, a);
  gravity::GravityParams p;
  p.G = G;
  p.softening = 1e-3 * a;
  ParticleStore<3> d = s;
  auto t = tree::build(s, Box<3>::open(), tree::TreeParams{});
  gravity::tree_gravity(s, t, p, gravity::GeometricOpening::from(p));
  gravity::direct_gravity(d, p);
  // Compare by ID (the build reordered s).
  std::vector<double> e;
  for (std::size_t i = 0; i < s.size(); ++i) {
    const std::size_t j = s.id[i] - 1;
    ASSERT_TRUE(std::isfinite(s.acc_grav[i].norm()));
    e.push_back((s.acc_grav[i] - d.acc_grav[j]).norm() / d.acc_grav[j].norm());
  }
  std::sort(e.begin(), e.end());
  std::printf("cgs: median %.3g p99 %.3g, E_pot - 1 = %.3g\n", e[e.size() / 2],
              e[e.size() * 99 / 100],
              gravity::potential_energy(s) / gravity::potential_energy(d) - 1);
  // Measured median 1.2e-4, p99 1.3e-3, E_pot -2.6e-6: the accuracy of code
  // units. Bounds as there (E_pot 1e-5); overflowing float terms give inf
  // (asserted finite above).
  EXPECT_LT(e[e.size() / 2], 1e-3);
  EXPECT_LT(e[e.size() * 99 / 100], 1e-2);
  EXPECT_NEAR(gravity::potential_energy(s) / gravity::potential_energy(d), 1.0, 1e-5);
}
