// Sink creation: each of Bate, Bonnell & Price's (1995) tests, and the
// conservation of mass, momentum and angular momentum when a group becomes a sink.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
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
  const Box<3> open = Box<3>::open();
  GroupEnergies e = group_energies(s, open, m, physics(1.0, 0.0));
  EXPECT_DOUBLE_EQ(e.grav, -0.25);
  EXPECT_DOUBLE_EQ(e.kin, 0.02);
  EXPECT_DOUBLE_EQ(e.therm, 0.1);
  EXPECT_NEAR(e.rot, 0.0, 1e-18);
  // Isothermal / barotropic gas: E_therm = sum 3/2 m P / rho, not the
  // bookkeeping u (here P / rho = 0.04: 2 x 0.5 x 1.5 x 0.04 = 0.06).
  s.pressure[0] = s.pressure[1] = 0.04;
  e = group_energies(s, open, m, physics(1.0, 0.0, ThermalEnergy::FromPressure));
  EXPECT_DOUBLE_EQ(e.therm, 0.06);
  // Rotating instead: all of E_kin is rotational.
  s.vel[0] = Vec<3>(0, -0.2, 0), s.vel[1] = Vec<3>(0, 0.2, 0);
  e = group_energies(s, open, m, physics(1.0, 0.0));
  EXPECT_DOUBLE_EQ(e.rot, 0.02);
}

TEST(SinkCreation, GroupEnergiesAcrossAPeriodicBoundary) {
  // A cold collapsing ball of radius 0.1 in a periodic box of side 1, once at
  // the box centre and once moved by half a box, so that it straddles the
  // corner x = y = z = 0 (positions wrapped into [0, 1)): the energies are the
  // same to round-off with minimum-image offsets (measured E_grav = -5.902
  // both ways, E_rot = 8.2e-3). Without them (an open box) the pairs across
  // the boundary are ~1 apart: E_grav = -1.80.
  ParticleStore<3> s = collapsing_ball(200, 0.1, 1.0, 0.1, 0.01, 0.001, 7);
  for (std::size_t j = 0; j < s.size(); ++j) {  // and spinning, for E_rot
    s.vel[j] += 2.0 * Vec<3>(-s.pos[j][1], s.pos[j][0], 0);
    s.pos[j] += Vec<3>::Constant(0.5);
  }
  std::vector<std::uint32_t> m(s.size());
  std::iota(m.begin(), m.end(), 0u);
  const Box<3> box = Box<3>::cubic(1.0);
  const Physics g = physics(1.0, 0.001);
  const GroupEnergies e0 = group_energies(s, box, m, g);
  ParticleStore<3> t = s;
  for (auto& x : t.pos) x = box.wrap(x + Vec<3>::Constant(0.5));
  const GroupEnergies e1 = group_energies(t, box, m, g);
  EXPECT_NEAR(e1.grav, e0.grav, 1e-12 * std::abs(e0.grav));
  EXPECT_NEAR(e1.kin, e0.kin, 1e-12 * e0.kin);
  EXPECT_NEAR(e1.rot, e0.rot, 1e-12 * e0.rot);
  EXPECT_NEAR(e1.therm, e0.therm, 1e-12 * e0.therm);
  const GroupEnergies wrong = group_energies(t, Box<3>::open(), m, g);
  EXPECT_GT(wrong.grav, 0.5 * e0.grav);  // the open-box sum misses most of the binding
}

TEST(SinkCreation, EachTestCanRefuse) {
  const SinkParams p = params();
  const Physics g = physics(1.0, 0.01);
  const Box<3> box = Box<3>::open();
  // Cold collapsing ball (R = 0.5): E_grav ~ -3/5 G M^2 / R = -1.2, u = 0.01: alpha ~ 0.01.
  ParticleStore<3> s = collapsing_ball(300, 0.5, 1.0, 0.1, 0.01, 0.01, 3);
  const std::size_t i = deepest(s);
  const auto m = group(s, i, p.accretion_radius);
  EXPECT_EQ(judge(s, box, i, m, p, g, {}), Verdict::Formed);
  {
    auto t = s;
    t.rho[i] = 0.5;  // threshold 1
    EXPECT_EQ(judge(t, box, i, m, p, g, {}), Verdict::NotDense);
  }
  {
    auto t = s;
    t.div_v[i] = 0.1;
    EXPECT_EQ(judge(t, box, i, m, p, g, {}), Verdict::Diverging);
  }
  {
    // Bouncing: the accelerations point outwards (pressure winning, a =
    // +0.5 x), while the gas still converges (div v < 0) and is cold and bound.
    // Only with sinks.acceleration_test: by default (Phantom's tests) it forms.
    auto t = s;
    for (std::size_t j = 0; j < t.size(); ++j) t.acc[j] = 0.5 * t.pos[j];
    EXPECT_EQ(judge(t, box, i, m, p, g, {}), Verdict::Formed);
    SinkParams with_div_a = p;
    with_div_a.acceleration_test = true;
    EXPECT_EQ(judge(t, box, i, m, with_div_a, g, {}), Verdict::AccelerationDiverging);
  }
  {
    auto t = s;
    t.h[i] = 0.7;  // kernel support beyond r_acc = 0.6
    EXPECT_EQ(judge(t, box, i, m, p, g, {}), Verdict::Unresolved);
  }
  {
    // The candidate's step must end now; a member in mid-step does not block it.
    std::vector<std::uint8_t> active(s.size(), 1);
    active[m.back()] = 0;
    EXPECT_EQ(judge(s, box, i, m, p, g, active), Verdict::Formed);
    active[i] = 0;
    EXPECT_EQ(judge(s, box, i, m, p, g, active), Verdict::NotActive);
  }
  {
    // Hot: alpha = E_therm / |E_grav| ~ 1 / 1.2 > 1/2 for u = 1.
    auto t = s;
    for (auto& u : t.u) u = 1.0;
    EXPECT_EQ(judge(t, box, i, m, p, g, {}), Verdict::Hot);
  }
  {
    // Fast solid rotation: beta > 1 (E_rot = Omega^2 I_z / 2 = 0.05 Omega^2 = 3.2 for Omega = 8).
    auto t = s;
    for (std::size_t j = 0; j < t.size(); ++j)
      t.vel[j] = 8.0 * Vec<3>(-t.pos[j][1], t.pos[j][0], 0);
    EXPECT_EQ(judge(t, box, i, m, p, g, {}), Verdict::Rotating);
  }
  {
    // Unbound: fast radial expansion (no rotation; E_kin = 0.5 64 0.15 = 4.8) with
    // div v still < 0 at i.
    auto t = s;
    for (std::size_t j = 0; j < t.size(); ++j) t.vel[j] = 8.0 * t.pos[j];
    EXPECT_EQ(judge(t, box, i, m, p, g, {}), Verdict::Unbound);
  }
  {
    auto t = s;
    t.rho[m.back()] = t.rho[i] * 1.01;  // a denser member: it is the candidate
    EXPECT_EQ(judge(t, box, i, m, p, g, {}), Verdict::NotDensest);
    t.rho[m.back()] = t.rho[i];
    t.potential[m.back()] = t.potential[i] - 1;  // a deeper one is no obstacle
    EXPECT_EQ(judge(t, box, i, m, p, g, {}), Verdict::Formed);
  }
  {
    // Barotropic gas, thermal energy from P: alpha ~ 1.5 x 0.3 / 1.2 = 0.375
    // passes, while the bookkeeping u = P / (0.4 rho) = 0.75 would give 0.63.
    auto t = s;
    for (std::size_t j = 0; j < t.size(); ++j) {
      t.pressure[j] = 0.3 * t.rho[j];
      t.u[j] = t.pressure[j] / (0.4 * t.rho[j]);
    }
    EXPECT_EQ(judge(t, box, i, m, p, g, {}), Verdict::Hot);
    const Physics baro = physics(1.0, 0.01, ThermalEnergy::FromPressure);
    EXPECT_EQ(judge(t, box, i, m, p, baro, {}), Verdict::Formed);
  }
  {
    auto t = s;
    const std::size_t k = m.back();
    t.type[k] = ParticleType::Sink;
    t.accretion_radius[k] = 0.6;
    auto mm = group(t, i, p.accretion_radius);
    EXPECT_EQ(judge(t, box, i, mm, p, g, {}), Verdict::InsideSink);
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
  for (auto& h : s.h) h = 0.15;  // resolved: below r_acc = 0.2, ~10 neighbours
  const Box<3> box = Box<3>::open();
  const auto tree = tree::build(s, box, tree::TreeParams{8, 0});
  const Totals before = totals(s);
  SinkParams p = params();
  p.accretion_radius = 0.2;
  std::vector<std::uint8_t> removed;
  const std::size_t formed = form_sinks(s, tree, box, p, physics(1.0, 0.01), {}, removed);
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

TEST(SinkCreation, AccelerationDivergenceOfALinearField) {
  // a = -(x - x_i) about the candidate: div a = -3 exactly. The SPH
  // estimate of a linear field is exact only for a well sampled
  // neighbourhood; measured -3.22 on the ball's deepest particle (n = 300,
  // h = 0.2, ~20 neighbours, f = 1, rho the ball's mean). The bounds (-6,
  // -1.5) allow that sampling error; the sign is what the creation test reads.
  ParticleStore<3> s = collapsing_ball(300, 0.5, 1.0, 0.1, 0.01, 0.01, 3);
  const std::size_t i = deepest(s);
  const auto m = group(s, i, 0.6);
  for (std::size_t j = 0; j < s.size(); ++j) s.acc[j] = -(s.pos[j] - s.pos[i]);
  const Box<3> box = Box<3>::open();
  const double div = acceleration_divergence(s, box, i, m, physics(1.0, 0.01));
  EXPECT_LT(div, -1.5);
  EXPECT_GT(div, -6.0);
  // A uniform acceleration has no divergence (to round-off).
  for (auto& a : s.acc) a = Vec<3>(0.3, -0.2, 0.1);
  EXPECT_NEAR(acceleration_divergence(s, box, i, m, physics(1.0, 0.01)), 0.0, 1e-12);
  // Without the kernel gradient the test cannot be made: an error, not a pass.
  EXPECT_THROW(acceleration_divergence(s, box, i, m, Physics{1.0, 0.01}), std::invalid_argument);
}
