//! A run holds the store's field groups its physics uses and no others
//! (Simulation::hold_field_groups, docs/notes/memory.md): a gravity-only run
//! carries no gas, sink, star or long-range fields, TreePM holds the
//! long-range field, sinks and stars in the ICs keep theirs with their values.
#include <gtest/gtest.h>

#include "integrate/simulation.hpp"

namespace virial::integrate {
namespace {

//! Eight collisionless bodies on a cube's corners, every field group held
//! (as a snapshot with gas and sinks would give), sink and star fields set.
ParticleStore<3> bodies_with_every_group() {
  ParticleStore<3> s;
  s.resize(8, FieldGroups{FieldGroup::LongRange, FieldGroup::Sinks, FieldGroup::Stars});
  for (int i = 0; i < 8; ++i) {
    s.pos[i] = Vec<3>(1 + (i & 1), 1 + (i >> 1 & 1), 1 + (i >> 2 & 1));
    s.vel[i].setZero();
    s.mass[i] = 0.125;
    s.id[i] = i + 1;
    s.type[i] = ParticleType::Collisionless;
    s.accretion_radius[i] = 0;
    s.spin[i].setZero();
    s.formation_time[i] = 0;
    s.initial_mass[i] = 0;
    s.acc_long[i].setZero();
    s.potential_long[i] = 0;
    s.drift_since_pm[i].setZero();
  }
  return s;
}

SimulationParams gravity_only() {
  SimulationParams p;
  p.hydro.enabled = false;
  p.gravity.softening = 0.05;
  return p;
}

TEST(FieldGroups, AGravityOnlyRunReleasesWhatItsPhysicsDoesNotUse) {
  // Mutation: not calling hold_field_groups in the constructor keeps all
  // three groups (their 104 B per particle: docs/notes/memory.md).
  const Simulation<3> sim(gravity_only(), bodies_with_every_group(), Box<3>::open(), 0.0);
  const ParticleStore<3>& s = sim.store();
  EXPECT_EQ(s.groups(), FieldGroups{});
  EXPECT_TRUE(s.acc_long.empty());
  EXPECT_TRUE(s.accretion_radius.empty());
  EXPECT_TRUE(s.formation_time.empty());
  EXPECT_TRUE(s.h.empty());
  EXPECT_EQ(s.pos.size(), 8u);
}

TEST(FieldGroups, TreePmHoldsTheLongRangeField) {
  // A periodic box with TreePM splits gravity: the mesh's field between PM
  // steps needs acc_long, potential_long and drift_since_pm for every
  // particle (zeros until the first mesh solve). Mutation: holding
  // LongRange only for open boxes fails.
  ParticleStore<3> ic;
  ic.resize(8, false);
  const ParticleStore<3> full = bodies_with_every_group();
  ic.pos = full.pos;
  ic.vel = full.vel;
  ic.mass = full.mass;
  ic.id = full.id;
  ic.type = full.type;
  const Simulation<3> sim(gravity_only(), ic, Box<3>::cubic(4.0), 0.0);
  const ParticleStore<3>& s = sim.store();
  EXPECT_TRUE(s.holds(FieldGroup::LongRange));
  ASSERT_EQ(s.acc_long.size(), 8u);
  for (std::size_t i = 0; i < 8; ++i) EXPECT_EQ(s.acc_long[i], Vec<3>::Zero());
  EXPECT_FALSE(s.holds(FieldGroup::Sinks));
  EXPECT_FALSE(s.holds(FieldGroup::Stars));
}

TEST(FieldGroups, SinksAndStarsInTheInitialConditionsKeepTheirFields) {
  // Without [sinks] or [star_formation], a sink and a star of the ICs still
  // need theirs (snapshots write AccretionRadius and StellarFormationTime),
  // with the values they came with. Mutation: deciding the groups by the
  // parameters alone drops them (and the snapshot writer then refuses).
  ParticleStore<3> ic = bodies_with_every_group();
  ic.type[2] = ParticleType::Sink;
  ic.accretion_radius[2] = 0.3;
  ic.spin[2] = Vec<3>(0, 0, 1e-3);
  ic.type[5] = ParticleType::Star;
  ic.formation_time[5] = 0.25;
  ic.initial_mass[5] = 0.2;
  const Simulation<3> sim(gravity_only(), ic, Box<3>::open(), 0.0);
  const ParticleStore<3>& s = sim.store();
  EXPECT_TRUE(s.holds(FieldGroup::Sinks));
  EXPECT_TRUE(s.holds(FieldGroup::Stars));
  EXPECT_FALSE(s.holds(FieldGroup::LongRange));
  EXPECT_EQ(s.accretion_radius[2], 0.3);
  EXPECT_EQ(s.spin[2], Vec<3>(0, 0, 1e-3));
  EXPECT_EQ(s.formation_time[5], 0.25);
  EXPECT_EQ(s.initial_mass[5], 0.2);
}

TEST(FieldGroups, SetGroupsZeroesWhatIsGainedAndKeepsTheRest) {
  // Mutation: gaining a group with resize (unset Eigen vectors) or clearing
  // the kept groups' values fails.
  ParticleStore<3> s = bodies_with_every_group();
  s.set_groups(FieldGroups{FieldGroup::Stars});
  EXPECT_TRUE(s.spin.empty());
  EXPECT_EQ(s.spin.capacity(), 0u);  // released, not only cleared
  s.formation_time[3] = 0.5;
  s.set_groups(FieldGroups{FieldGroup::Stars, FieldGroup::Sinks});
  ASSERT_EQ(s.spin.size(), 8u);
  for (const auto& L : s.spin) EXPECT_EQ(L, Vec<3>::Zero());
  EXPECT_EQ(s.formation_time[3], 0.5);
  EXPECT_EQ(s.pos[7], Vec<3>(2, 2, 2));
}

}  // namespace
}  // namespace virial::integrate
