// GravitySolver::set_softening (comoving runs' capped softening): the forces
// after it are a fresh solver's with that softening, and the solver keeps
// its Ewald table and TreePM mesh.
#include <gtest/gtest.h>

#include <stdexcept>

#include "gravity/gravity_solver.hpp"
#include "periodic_sets.hpp"
#include "tree/octree.hpp"

using namespace virial;

namespace {

//! Accelerations and potentials of `solver` on `s`.
ParticleStore<3> forces_of(const gravity::GravitySolver& solver, ParticleStore<3> s,
                           const tree::Octree<3>& tree) {
  solver.accelerations(s, tree, true);
  return s;
}

void expect_same_forces(const ParticleStore<3>& a, const ParticleStore<3>& b) {
  for (std::size_t i = 0; i < a.size(); ++i) {
    ASSERT_EQ(a.acc_grav[i], b.acc_grav[i]) << "particle " << i;
    ASSERT_EQ(a.potential[i], b.potential[i]) << "particle " << i;
  }
}

}  // namespace

TEST(SetSoftening, ForcesAreAFreshSolversAndTheTablesAreKept) {
  // A clustered set with close pairs: the softening of 0.05 (spline radius
  // 0.14 of a unit box) changes the forces of most particles, so a solver
  // that ignored set_softening would fail the comparison at the first pair.
  const Box<3> box = Box<3>::cubic(1.0);
  ParticleStore<3> s = virial::testing::clustered_box(512, 1.0, 7);
  const auto tree = tree::build(s, box, tree::TreeParams{});
  for (const char* method : {"ewald", "treepm"}) {
    SCOPED_TRACE(method);
    gravity::GravityParams p;
    p.periodic_method = method;
    p.softening = 0.01;
    const auto solver = gravity::make_gravity_solver(p, box);
    const ParticleStore<3> before = forces_of(*solver, s, tree);
    EXPECT_EQ(solver->tables_built(), 1u);
    solver->set_softening(0.05);
    EXPECT_EQ(solver->params().softening, 0.05);
    const ParticleStore<3> after = forces_of(*solver, s, tree);
    // The table (Ewald) or mesh (TreePM) of the first computation is reused.
    EXPECT_EQ(solver->tables_built(), 1u);
    p.softening = 0.05;
    expect_same_forces(after, forces_of(*gravity::make_gravity_solver(p, box), s, tree));
    // The softening mattered: the first forces differ.
    double changed = 0;
    for (std::size_t i = 0; i < s.size(); ++i)
      changed = std::max(changed, (after.acc_grav[i] - before.acc_grav[i]).norm());
    EXPECT_GT(changed, 0.0);
  }
  gravity::GravityParams open;
  open.softening = 0.01;
  const auto tree_solver = gravity::make_gravity_solver(open, Box<3>::open());
  tree_solver->set_softening(0.02);
  EXPECT_EQ(tree_solver->params().softening, 0.02);
  EXPECT_THROW(tree_solver->set_softening(0.0), std::invalid_argument);
}
