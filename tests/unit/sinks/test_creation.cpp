// Sink creation: each of Bate, Bonnell & Price's (1995) tests, and the
// conservation of mass, momentum and angular momentum when a group becomes a sink.
#include <gtest/gtest.h>

#include <algorithm>
#include <numeric>

#include "sink_test_util.hpp"
#include "sinks/creation.hpp"
#include "sinks/merge.hpp"
#include "tree/octree.hpp"

using namespace virial;
using namespace virial::sinks;
using namespace virial::sinks::testing;

namespace {

// The group of particle i: every gas particle within r of it (i first).
std::vector<std::uint32_t> group(const ParticleStore<3>& s, std::size_t i, double r) {
  std::vector<std::uint32_t> m{static_cast<std::uint32_t>(i)};
  for (std::size_t j = 0; j < s.size(); ++j)
    if (j != i && s.type[j] == ParticleType::Gas && (s.pos[j] - s.pos[i]).norm() < r)
      m.push_back(static_cast<std::uint32_t>(j));
  return m;
}

// The particle with the lowest potential.
std::size_t deepest(const ParticleStore<3>& s) {
  std::size_t k = 0;
  for (std::size_t i = 1; i < s.size(); ++i)
    if (s.potential[i] < s.potential[k]) k = i;
  return k;
}

SinkParams params() {
  SinkParams p;
  p.enabled = true;
  p.density_threshold = 1;
  p.accretion_radius = 0.6;
  return p;
}

}  // namespace

TEST(SinkCreation, GroupEnergies) {
  // Two particles of mass 1/2 at distance 1 (unsoftened), moving apart at +-v
  // along the line (no rotation), u = 0.1: E_grav = -1/4, E_kin = 2 (m v^2 / 2) = 0.02.
  ParticleStore<3> s = gas_store(2);
  s.mass[0] = s.mass[1] = 0.5;
  s.pos[0] = Vec<3>(-0.5, 0, 0), s.pos[1] = Vec<3>(0.5, 0, 0);
  s.vel[0] = Vec<3>(-0.2, 0, 0), s.vel[1] = Vec<3>(0.2, 0, 0);
  s.u[0] = s.u[1] = 0.1;
  const std::vector<std::uint32_t> m{0, 1};
  GroupEnergies e = group_energies(s, m, 1.0, 0.0);
  EXPECT_DOUBLE_EQ(e.grav, -0.25);
  EXPECT_DOUBLE_EQ(e.kin, 0.02);
  EXPECT_DOUBLE_EQ(e.therm, 0.1);
  EXPECT_NEAR(e.rot, 0.0, 1e-18);
  // Rotating instead: all of E_kin is rotational.
  s.vel[0] = Vec<3>(0, -0.2, 0), s.vel[1] = Vec<3>(0, 0.2, 0);
  e = group_energies(s, m, 1.0, 0.0);
  EXPECT_DOUBLE_EQ(e.rot, 0.02);
}

TEST(SinkCreation, EachTestCanRefuse) {
  const SinkParams p = params();
  const Gravity g{1.0, 0.01};
  // Cold collapsing ball (R = 0.5): E_grav ~ -3/5 G M^2 / R = -1.2, u = 0.01: alpha ~ 0.01.
  ParticleStore<3> s = collapsing_ball(300, 0.5, 1.0, 0.1, 0.01, 0.01, 3);
  const std::size_t i = deepest(s);
  const auto m = group(s, i, p.accretion_radius);
  EXPECT_EQ(judge(s, i, m, p, g, {}), Verdict::Formed);
  {
    auto t = s;
    t.rho[i] = 0.5;  // threshold 1
    EXPECT_EQ(judge(t, i, m, p, g, {}), Verdict::NotDense);
  }
  {
    auto t = s;
    t.div_v[i] = 0.1;
    EXPECT_EQ(judge(t, i, m, p, g, {}), Verdict::Diverging);
  }
  {
    std::vector<std::uint8_t> active(s.size(), 1);
    active[m.back()] = 0;
    EXPECT_EQ(judge(s, i, m, p, g, active), Verdict::NotActive);
  }
  {
    // Hot: alpha = E_therm / |E_grav| ~ 1 / 1.2 > 1/2 for u = 1.
    auto t = s;
    for (auto& u : t.u) u = 1.0;
    EXPECT_EQ(judge(t, i, m, p, g, {}), Verdict::Hot);
  }
  {
    // Fast solid rotation: beta > 1 (E_rot = Omega^2 I_z / 2 = 0.05 Omega^2 = 3.2 for Omega = 8).
    auto t = s;
    for (std::size_t j = 0; j < t.size(); ++j)
      t.vel[j] = 8.0 * Vec<3>(-t.pos[j][1], t.pos[j][0], 0);
    EXPECT_EQ(judge(t, i, m, p, g, {}), Verdict::Rotating);
  }
  {
    // Unbound: fast radial expansion (no rotation; E_kin = 0.5 64 0.15 = 4.8) with
    // div v still < 0 at i.
    auto t = s;
    for (std::size_t j = 0; j < t.size(); ++j) t.vel[j] = 8.0 * t.pos[j];
    EXPECT_EQ(judge(t, i, m, p, g, {}), Verdict::Unbound);
  }
  {
    auto t = s;
    t.potential[m.back()] = t.potential[i] - 1;
    EXPECT_EQ(judge(t, i, m, p, g, {}), Verdict::NotMinimum);
  }
  {
    auto t = s;
    const std::size_t k = m.back();
    t.type[k] = ParticleType::Sink;
    t.accretion_radius[k] = 0.6;
    auto mm = group(t, i, p.accretion_radius);
    EXPECT_EQ(judge(t, i, mm, p, g, {}), Verdict::InsideSink);
  }
}

TEST(SinkCreation, FormsOneSinkAndConserves) {
  ParticleStore<3> s = collapsing_ball(400, 0.5, 1.0, 0.1, 0.01, 0.01, 4);
  // Some angular momentum too, so that spin is tested.
  for (std::size_t j = 0; j < s.size(); ++j)
    s.vel[j] += 0.3 * Vec<3>(-s.pos[j][1], s.pos[j][0], 0) + Vec<3>(0.1, -0.05, 0.02);
  // Dense (above the threshold 1): the 20 particles of lowest potential, which
  // lie within 0.2 of the deepest: one sink.
  std::vector<double> phi = s.potential;
  std::nth_element(phi.begin(), phi.begin() + 19, phi.end());
  for (std::size_t j = 0; j < s.size(); ++j) s.rho[j] = s.potential[j] <= phi[19] ? 2.0 : 0.5;
  const Box<3> box = Box<3>::open();
  const auto tree = tree::build(s, box, tree::TreeParams{8, 0});
  const Totals before = totals(s);
  SinkParams p = params();
  p.accretion_radius = 0.2;
  std::vector<std::uint8_t> removed;
  const std::size_t formed = form_sinks(s, tree, box, p, Gravity{1.0, 0.01}, {}, removed);
  EXPECT_EQ(formed, 1u);  // the other dense particles are inside its radius
  const auto n_removed = std::accumulate(removed.begin(), removed.end(), std::size_t{0});
  EXPECT_GT(n_removed, 10u);
  remove_particles(s, removed);
  EXPECT_EQ(s.size(), 400 - n_removed);
  const Totals after = totals(s);
  // Measured: |dM| = 2.2e-15, |dp| = 3.2e-17, |dL| = 4.3e-18 (round-off).
  EXPECT_NEAR(after.mass, before.mass, 1e-14);
  EXPECT_LT((after.p - before.p).norm(), 1e-15);
  EXPECT_LT((after.L - before.L).norm(), 1e-15);
  std::size_t sinks = 0;
  for (std::size_t j = 0; j < s.size(); ++j) {
    if (s.type[j] != ParticleType::Sink) continue;
    ++sinks;
    EXPECT_EQ(s.accretion_radius[j], 0.2);
    EXPECT_GT(s.spin[j].norm(), 0.0);
    EXPECT_NEAR(s.mass[j], (n_removed + 1) * 1.0 / 400, 1e-14);
  }
  EXPECT_EQ(sinks, 1u);
}
