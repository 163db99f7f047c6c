//! Collapse with sinks: a uniform cold isothermal sphere falls in on the
//! free-fall time (the pressure-free solution: a shell starting at r0 is at
//! r = r0 cos^2 xi at t = t_ff (2 / pi) (xi + sin xi cos xi), t_ff =
//! sqrt(3 pi / (32 G rho0)); docs/physics.md §24), and a sink at the centre
//! of a Keplerian gas disc keeps the angular momentum of the disc (gas
//! orbital + sink orbital + sink spin), with sinks forming and accreting
//! through the run's own hooks.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <random>

#include "ics/uniform_sphere.hpp"
#include "integrate/simulation.hpp"

namespace virial::validation {
namespace {

constexpr double kPi = std::numbers::pi;

//! Radius enclosing the mass fraction f (equal masses), about the centre of mass.
double lagrangian_radius(const ParticleStore<3>& s, double f) {
  double M = 0;
  Vec<3> c = Vec<3>::Zero();
  for (std::size_t i = 0; i < s.size(); ++i) {
    M += s.mass[i];
    c += s.mass[i] * s.pos[i];
  }
  c /= M;
  std::vector<std::pair<double, double>> r;
  for (std::size_t i = 0; i < s.size(); ++i) r.emplace_back((s.pos[i] - c).norm(), s.mass[i]);
  std::sort(r.begin(), r.end());
  double m = 0;
  for (const auto& [ri, mi] : r) {
    m += mi;
    if (m >= f * M) return ri;
  }
  return r.back().first;
}

//! Total mass and L_z (orbital + sink spin) about the centre of mass, in its
//! frame (the tree's forces are not exactly antisymmetric, so the centre of
//! mass drifts a little; about the origin that drift would count too).
std::pair<double, double> mass_and_lz(const ParticleStore<3>& s) {
  double M = 0, L = 0;
  Vec<3> xc = Vec<3>::Zero(), vc = Vec<3>::Zero();
  for (std::size_t i = 0; i < s.size(); ++i) {
    M += s.mass[i];
    xc += s.mass[i] * s.pos[i];
    vc += s.mass[i] * s.vel[i];
  }
  xc /= M;
  vc /= M;
  for (std::size_t i = 0; i < s.size(); ++i)
    L += s.mass[i] * (s.pos[i] - xc).cross(s.vel[i] - vc)[2] + s.spin[i][2];
  return {M, L};
}

}  // namespace

TEST(SinkCollapse, ColdSphereFallsInOnTheFreeFallTime) {
  // M = R = G = 1, N ~ 8000 on a lattice, isothermal c_s = 0.05 (thermal over
  // gravitational energy 1.5 c_s^2 / 0.6 = 0.6 %), softening 0.005. Sinks on
  // (threshold 100 rho0, r_acc 0.02): they form after the measured time, and
  // the run goes on until one has.
  std::string how;
  const auto pts = ics::uniform_sphere_points(8000, 1.0, false, 1, 50, how);
  const std::size_t n = pts.size();
  ParticleStore<3> s;
  s.resize(n, true);
  const double rho0 = 3 / (4 * kPi);
  for (std::size_t i = 0; i < n; ++i) {
    s.pos[i] = pts[i];
    s.vel[i].setZero();
    s.mass[i] = 1.0 / n;
    s.id[i] = i + 1;
    s.type[i] = ParticleType::Gas;
    s.u[i] = 0.05 * 0.05 / (5.0 / 3 - 1);
    s.h[i] = 0;
  }
  integrate::SimulationParams p;
  p.hydro.eos = "isothermal";
  p.hydro.sound_speed = 0.05;
  p.gravity.softening = 0.005;
  p.time.block_steps = true;
  p.sinks.enabled = true;
  p.sinks.density_threshold = 100 * rho0;
  p.sinks.accretion_radius = 0.02;
  integrate::Simulation<3> sim(p, std::move(s), Box<3>::open(), 0.0);
  sim.start();
  const double t_ff = std::sqrt(3 * kPi / (32 * rho0));
  // The shell of half the mass, from 0.5^(1/3) R to 0.3 of that (xi = 0.9912 rad).
  const double r0 = lagrangian_radius(sim.store(), 0.5), target = 0.3;
  const double xi = std::acos(std::sqrt(target));
  const double t_theory = t_ff * 2 / kPi * (xi + std::sin(xi) * std::cos(xi));
  const auto [M0, L0] = mass_and_lz(sim.store());
  double t_prev = 0, r_prev = r0, t_hit = -1;
  const double dt_out = t_ff / 64;
  // On past the measured time until the first sinks form (in the output
  // interval ending at t_ff, once the kernel supports have shrunk below r_acc),
  // so that the run's mass check sees them; t_ff bounds the run when none
  // forms (past it the collapse without sinks takes minutes).
  for (int chunk = 0; chunk < 64 && (t_hit < 0 || sim.sinks_formed() == 0); ++chunk) {
    const double target_time = sim.time() + dt_out;
    integrate::BinStep b;
    do {
      b = sim.step_bins(target_time);
      ASSERT_EQ(b.too_short, 0.0);
    } while (!b.synchronised);
    const double r = lagrangian_radius(sim.store(), 0.5) / r0;
    if (t_hit < 0 && r <= target)
      t_hit = t_prev + (sim.time() - t_prev) * (r_prev - target) / (r_prev - r);
    t_prev = sim.time();
    r_prev = r;
  }
  ASSERT_GT(t_hit, 0);
  const auto [M1, L1] = mass_and_lz(sim.store());
  double m_sinks = 0;
  for (std::size_t i = 0; i < sim.store().size(); ++i)
    if (sim.store().type[i] == ParticleType::Sink) m_sinks += sim.store().mass[i];
  std::printf(
      "cold sphere: r_50 reaches %.2f r_50(0) at t = %.4f, pressure-free theory %.4f (t_ff = "
      "%.4f): %+.2f %%; at t = %.4f t_ff %llu sinks formed (mass %.4f), %llu accretions; "
      "|dM| = %.1e, L_z %.2e -> %.2e\n",
      target, t_hit, t_theory, t_ff, 100 * (t_hit / t_theory - 1), sim.time() / t_ff,
      static_cast<unsigned long long>(sim.sinks_formed()), m_sinks,
      static_cast<unsigned long long>(sim.sink_accretions()), std::abs(M1 - M0), L0, L1);
  // Measured +0.38 % (t = 1.0288 against 1.0249); bound 5 %.
  EXPECT_NEAR(t_hit / t_theory, 1.0, 0.05);
  // Sinks form after this time: measured 14 sinks of total mass 0.151 with
  // 140 accretions by t = t_ff, |dM| = 1.4e-14 (asserted 1e-12: round-off of
  // the absorptions). Mutation: form_and_accrete doing nothing fails the
  // first two.
  EXPECT_GE(sim.sinks_formed(), 1u);
  EXPECT_GT(m_sinks, 0.01);
  EXPECT_NEAR(M1, M0, 1e-12);
}

TEST(SinkCollapse, SinkInAKeplerianDiscKeepsTheAngularMomentum) {
  // A sink of mass 1 (r_acc 0.1) at the centre of a cold, thin gas disc of
  // mass 0.01 between r = 0.2 and 1 (surface density ~ 1/r, circular
  // Keplerian speeds about the sink), isothermal c_s = 0.02, G = 1, softening
  // 0.01; time bins; two orbits at r = 0.6.
  const std::size_t n = 3000;
  ParticleStore<3> s;
  s.resize(n + 1, FieldGroups{FieldGroup::Gas, FieldGroup::Sinks});
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> U(0, 1);
  const double m_disc = 0.01;
  for (std::size_t i = 0; i < n + 1; ++i) {
    s.id[i] = i + 1;
    s.h[i] = 0;
    s.vel[i].setZero();
    if (i == 0) {
      s.type[i] = ParticleType::Sink;
      s.pos[i].setZero();
      s.mass[i] = 1;
      s.accretion_radius[i] = 0.1;
      s.spin[i].setZero();
      continue;
    }
    const double r = 0.2 + 0.8 * U(rng), phi = 2 * kPi * U(rng), z = 0.01 * (2 * U(rng) - 1);
    s.type[i] = ParticleType::Gas;
    s.mass[i] = m_disc / n;
    s.pos[i] = Vec<3>(r * std::cos(phi), r * std::sin(phi), z);
    const double v = std::sqrt((1 + m_disc * (r - 0.2) / 0.8) / r);
    s.vel[i] = Vec<3>(-v * std::sin(phi), v * std::cos(phi), 0);
    s.u[i] = 0.02 * 0.02 / (5.0 / 3 - 1);
  }
  integrate::SimulationParams p;
  p.hydro.eos = "isothermal";
  p.hydro.sound_speed = 0.02;
  p.gravity.softening = 0.01;
  p.time.block_steps = true;
  p.sinks.enabled = true;
  p.sinks.density_threshold = 1e10;  // no new sinks: this tests the one there is
  p.sinks.accretion_radius = 0.1;
  integrate::Simulation<3> sim(p, std::move(s), Box<3>::open(), 0.0);
  sim.start();
  const auto [M0, L0] = mass_and_lz(sim.store());
  double L_disc0 = 0;
  for (std::size_t i = 0; i < sim.store().size(); ++i)
    if (sim.store().type[i] == ParticleType::Gas)
      L_disc0 += sim.store().mass[i] * sim.store().pos[i].cross(sim.store().vel[i])[2];
  const double t_end = 2 * 2 * kPi * std::pow(0.6, 1.5);
  const int outputs = 8;
  for (int k = 1; k <= outputs; ++k) {
    integrate::BinStep b;
    do {
      b = sim.step_bins(t_end * k / outputs);
      ASSERT_EQ(b.too_short, 0.0);
    } while (!b.synchronised);
  }
  const auto& st = sim.store();
  const auto [M1, L1] = mass_and_lz(st);
  std::size_t sink = 0;
  while (st.type[sink] != ParticleType::Sink) ++sink;
  const double spin = st.spin[sink][2];
  std::printf(
      "Keplerian disc: %llu particles accreted; L_z total %.8e -> %.8e (%+.2e), sink spin %.3e "
      "(%.2e of the disc's), sink drift %.2e, |dM| = %.1e\n",
      static_cast<unsigned long long>(sim.sink_accretions()), L0, L1, L1 / L0 - 1, spin,
      spin / L_disc0, st.pos[sink].norm(), std::abs(M1 - M0));
  // Measured: 24 particles accreted (their L is the sink's spin, 2.62e-3 of
  // the disc's), L_z about the centre of mass -3.66e-4 (asserted 1e-3: the
  // tree's and the time bins' errors), |dM| = 1.1e-15, sink 3.6e-3 from the
  // origin (asserted 0.02: it stays at the centre).
  EXPECT_NEAR(M1, M0, 1e-12);
  EXPECT_NEAR(L1 / L0, 1.0, 1e-3);
  EXPECT_GT(spin, 0.0);
  EXPECT_LT(st.pos[sink].norm(), 0.02);
}

}  // namespace virial::validation
