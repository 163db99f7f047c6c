// The periodic gravity solvers (TreePM, Ewald) through make_gravity_solver,
// against the exact Ewald sum: clustered sets, lattices, the lone particle,
// bad input.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>

#include "core/errors.hpp"
#include "gravity/gravity_solver.hpp"
#include "gravity/periodic/ewald.hpp"
#include "periodic_sets.hpp"
#include "tree/octree.hpp"

using namespace virial;

namespace {

constexpr double kEps = 1e-4;  // a run needs softening > 0; the reference uses the same

gravity::GravityParams periodic_params(const std::string& method, int pm_grid = 0) {
  gravity::GravityParams p;
  p.softening = kEps;
  p.periodic_method = method;
  p.pm_grid = pm_grid;
  return p;
}

//! Forces of `method` on `s` (reordered by the tree build) and the exact Ewald sum.
struct Compared {
  ParticleStore<3> s, ref;
};
Compared compare(ParticleStore<3> s, double L, const gravity::GravityParams& p) {
  const Box<3> box = Box<3>::cubic(L);
  const auto tree = tree::build(s, box, tree::TreeParams{});
  ParticleStore<3> ref = s;
  gravity::ewald_gravity(ref, p.G, p.softening, L);
  const auto solver = gravity::make_gravity_solver(p, box);
  solver->accelerations(s, tree, true);
  return {std::move(s), std::move(ref)};
}

}  // namespace

class PeriodicSolvers : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    set_ = new ParticleStore<3>(virial::testing::clustered_box(4096, 1.0, 2026));
  }
  static void TearDownTestSuite() { delete set_; }
  static inline ParticleStore<3>* set_ = nullptr;
};

TEST_F(PeriodicSolvers, TreePmMeetsTheAccuracyGoalWithDefaults) {
  // Defaults: theta = 0.5 geometric, quadrupole, pm_grid 0 -> 32 for N = 4096.
  const Compared c = compare(*set_, 1.0, periodic_params("treepm"));
  const auto e = virial::testing::relative_errors(c.s.acc_grav, c.ref.acc_grav);
  double epot = 0, eref = 0;
  for (std::size_t i = 0; i < c.s.size(); ++i) {
    epot += 0.5 * c.s.mass[i] * c.s.potential[i];
    eref += 0.5 * c.s.mass[i] * c.ref.potential[i];
  }
  std::printf("TreePM: median %.2e p99 %.2e max %.2e, dE_pot/E_pot %.2e\n", e.median, e.p99, e.max,
              (epot - eref) / std::fabs(eref));
  // Goal (and measured): median < 2e-3, 99th percentile < 1e-2.
  EXPECT_LT(e.median, 2e-3);
  EXPECT_LT(e.p99, 1e-2);
  EXPECT_NEAR(epot, eref, 1e-3 * std::fabs(eref));
}

TEST_F(PeriodicSolvers, EwaldTreeMeetsTheAccuracyGoalWithDefaults) {
  const Compared c = compare(*set_, 1.0, periodic_params("ewald"));
  const auto e = virial::testing::relative_errors(c.s.acc_grav, c.ref.acc_grav);
  std::printf("Ewald tree: median %.2e p99 %.2e max %.2e\n", e.median, e.p99, e.max);
  EXPECT_LT(e.median, 2e-3);
  EXPECT_LT(e.p99, 1e-2);
}

namespace {

//! q^3 equal masses (total 1) on a cubic lattice in the unit box, offset by
//! `offset` spacings.
ParticleStore<3> lattice(int q, double offset) {
  ParticleStore<3> lat;
  lat.resize(q * q * q, false);
  for (int i = 0, k = 0; i < q; ++i)
    for (int j = 0; j < q; ++j)
      for (int l = 0; l < q; ++l, ++k) {
        lat.pos[k] = (Vec<3>(i, j, l) + Vec<3>::Constant(offset)) / q;
        lat.mass[k] = 1.0 / (q * q * q);
        lat.id[k] = k + 1;
      }
  return lat;
}

//! Typical force for n particles in the unit box: the median |a| of n
//! uniformly random particles (Ewald; 5.4 G m / a^2 for a = n^(-1/3)),
//! computed once per n.
double typical_force(std::size_t n) {
  static std::map<std::size_t, double> known;
  if (const auto it = known.find(n); it != known.end()) return it->second;
  ParticleStore<3> poisson = virial::testing::clustered_box(n, 1.0, 77, 0.0);
  gravity::ewald_gravity(poisson, 1.0, kEps, 1.0);
  std::vector<double> f;
  for (const auto& a : poisson.acc_grav) f.push_back(a.norm());
  std::nth_element(f.begin(), f.begin() + n / 2, f.end());
  return known[n] = f[n / 2];
}

//! max |a| / typical on `lat` with parameters p (the first force computation).
double lattice_residual(const ParticleStore<3>& lat, const gravity::GravityParams& p,
                        double typical) {
  ParticleStore<3> s = lat;
  const auto tree = tree::build(s, Box<3>::cubic(1.0), tree::TreeParams{});
  gravity::make_gravity_solver(p, Box<3>::cubic(1.0))->accelerations(s, tree, true);
  double worst = 0;
  for (const auto& a : s.acc_grav) worst = std::max(worst, a.norm());
  return worst / typical;
}

}  // namespace

TEST(PeriodicSolversLattice, PerfectLatticeFeelsNoForceWithDefaults) {
  // Required: below 1e-3 of typical forces, round-off when the mesh
  // is commensurate. TreePM with every default (theta = 0.5 geometric).
  // 16^3: commensurate with the default 32^3 mesh and with the octree;
  // measured 1.2e-7 (the float sums of the walk), bound 1e-6 (8x). A walk
  // that does not open nodes larger than r_s within the cut (short_range.hpp,
  // kMaxNodeOverSplit) gives 2.4e-2: 8-particle nodes (l = a = 1.6 r_s) accepted
  // at d = 2 l, whose hexadecapole error nothing cancels on a lattice.
  const ParticleStore<3> lat16 = lattice(16, 0.5);
  const double r16 = lattice_residual(lat16, periodic_params("treepm"), typical_force(4096));
  std::printf("treepm defaults, 16^3 lattice: max |a| = %.2e of typical\n", r16);
  EXPECT_LT(r16, 1e-6);
  // 12^3 (default mesh 32^3): commensurate with neither mesh nor octree. The
  // mesh's aliasing is what is left: measured 3.9e-4 (2.7e-2 without the
  // opening of nodes larger than r_s), bound 1e-3 (2.6x).
  const double r12 =
      lattice_residual(lattice(12, 0.5), periodic_params("treepm"), typical_force(1728));
  std::printf("treepm defaults, 12^3 lattice: max |a| = %.2e of typical\n", r12);
  EXPECT_LT(r12, 1e-3);
}

TEST(PeriodicSolversLattice, OtherOpeningsAndTheEwaldTree) {
  // The 16^3 lattice of the test above (typical force 5.4 G m / a^2).
  // Measured max |a| / typical:
  //   TreePM theta = 0.3:         1.2e-7 (within r_cut every node opened)
  //   Ewald tree theta = 0.3:     2.1e-4
  //   Ewald tree theta = 0.5:     2.3e-2 (no cut: 8-particle nodes accepted
  //                               at d = 2 l everywhere, the hexadecapole)
  const ParticleStore<3> lat = lattice(16, 0.5);
  const double typical = typical_force(lat.size());
  struct Case {
    const char* method;
    double theta, bound;  // bound on max |a| / typical: measured x ~2
  };
  for (const Case c :
       {Case{"treepm", 0.3, 1e-6}, Case{"ewald", 0.3, 5e-4}, Case{"ewald", 0.5, 5e-2}}) {
    auto p = periodic_params(c.method);
    p.theta = c.theta;
    const double r = lattice_residual(lat, p, typical);
    std::printf("%s lattice, theta %.1f: max |a| = %.2e of typical\n", c.method, c.theta, r);
    EXPECT_LT(r, c.bound);
  }
}

TEST(PeriodicSolversLone, LoneParticleHasTheEwaldPotential) {
  for (const std::string m : {"treepm", "ewald"}) {
    ParticleStore<3> s;
    s.resize(1, false);
    s.pos[0] = Vec<3>(0.3, 0.61, 0.77);
    s.mass[0] = 1.0;
    s.id[0] = 1;
    const auto tree = tree::build(s, Box<3>::cubic(1.0), tree::TreeParams{});
    gravity::make_gravity_solver(periodic_params(m), Box<3>::cubic(1.0))
        ->accelerations(s, tree, true);
    std::printf("%s lone particle: Phi = %.5f G m / L\n", m.c_str(), s.potential[0]);
    EXPECT_NEAR(s.potential[0], gravity::kLoneParticlePotential, 0.02);
    EXPECT_LT(s.acc_grav[0].norm(), 1e-10);
  }
}

TEST(PeriodicSolversInput, BadInputNamesTheKey) {
  auto expect_error = [](const gravity::GravityParams& p, const Box<3>& box, const char* what) {
    try {
      gravity::make_gravity_solver(p, box);
      ADD_FAILURE() << "no error for " << what;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(what), std::string::npos) << e.what();
    }
  };
  expect_error(periodic_params("treepm", 8), Box<3>::cubic(1.0), "gravity.pm_grid");
  expect_error(periodic_params("treepm", -1), Box<3>::cubic(1.0), "gravity.pm_grid");
  expect_error(periodic_params("pm"), Box<3>::cubic(1.0), "gravity.periodic_method");
  Box<3> slab = Box<3>::cubic(1.0);
  slab.size[2] = 2.0;
  expect_error(periodic_params("treepm"), slab, "cubic");
}
