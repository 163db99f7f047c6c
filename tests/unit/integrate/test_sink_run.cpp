// Sinks in a Simulation: the checks that need the rest of the run (softening,
// initial densities), and one creation through the run's own step.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <cstdio>
#include <random>
#include <string>
#include <tuple>

#include "cold_ball.hpp"
#include "core/errors.hpp"
#include "input_error.hpp"
#include "integrate/simulation.hpp"

namespace virial::integrate {
namespace {

//! The cold lattice ball (tests/support/cold_ball.hpp), h found by the first
//! density pass.
ParticleStore<3> ball() {
  return test_support::cold_lattice_ball(0);
}

SimulationParams sink_params(double threshold, double r_acc) {
  SimulationParams p;
  p.hydro.eos = "isothermal";
  p.hydro.sound_speed = 0.03;
  p.gravity.softening = 0.02;
  p.sinks.enabled = true;
  p.sinks.density_threshold = threshold;
  p.sinks.accretion_radius = r_acc;
  return p;
}

using test::input_error_of;

TEST(SinkRun, AccretionRadiusBelowSofteningNamesTheKey) {
  const std::string m =
      input_error_of([] { Simulation<3> sim(sink_params(10, 0.01), ball(), Box<3>::open(), 0.0); });
  EXPECT_NE(m.find("sinks.accretion_radius"), std::string::npos) << m;
}

TEST(SinkRun, ThresholdBelowTheInitialDensityNamesTheKey) {
  // The ball's density is 3 / (4 pi) = 0.24.
  const std::string m = input_error_of([] {
    Simulation<3> sim(sink_params(0.1, 0.1), ball(), Box<3>::open(), 0.0);
    sim.start();
  });
  EXPECT_NE(m.find("sinks.density_threshold"), std::string::npos) << m;
}

TEST(SinkRun, SinksFormInAGlobalStepAndTheRunGoesOn) {
  // Threshold just above the initial density (0.24 in the middle, rising as
  // the ball falls in): the densest converging particle of its group becomes a
  // sink with its neighbours within 0.3. Gravity opens every cell (theta = 0)
  // and SPH is pairwise, so a step nearly conserves p and L, and the sink
  // pass that forms the sinks must add nothing; velocities perturbed (0.02 at
  // random) so that the lattice's mirror symmetry cannot cancel one sink's
  // error against another's. Measured across the step that formed 11 sinks:
  // |dp| = 1.3e-10, |dL| = 5.2e-11 (the forces' part; |p| ~ 1e-3); asserted
  // 1e-8. Mutation: absorb keeping the sink's velocity gives |dp| = 2.0e-2,
  // |dL| = 3.4e-3.
  SimulationParams prm = sink_params(0.3, 0.3);
  prm.gravity.theta = 0;
  ParticleStore<3> ics = ball();
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> U(-0.02, 0.02);
  for (auto& v : ics.vel) v += Vec<3>(U(rng), U(rng), U(rng));
  Simulation<3> sim(prm, std::move(ics), Box<3>::open(), 0.0);
  sim.start();
  auto totals = [&] {
    const auto& s = sim.store();
    double M = 0;
    Vec<3> p = Vec<3>::Zero(), L = Vec<3>::Zero();
    for (std::size_t i = 0; i < s.size(); ++i) {
      M += s.mass[i];
      p += s.mass[i] * s.vel[i];
      L += s.mass[i] * s.pos[i].cross(s.vel[i]) + s.spin[i];
    }
    return std::tuple{M, p, L};
  };
  const std::size_t n0 = sim.store().size();
  auto [M0, p0, L0] = totals();  // before the step that forms the sinks
  for (int k = 0; k < 200 && sim.sinks_formed() == 0; ++k) {
    std::tie(M0, p0, L0) = totals();
    sim.step(sim.timestep());
  }
  ASSERT_GE(sim.sinks_formed(), 1u);
  EXPECT_LT(sim.store().size(), n0);
  EXPECT_EQ(sim.store().count(ParticleType::Sink), sim.sinks_formed());
  const auto [M1, p1, L1] = totals();
  std::printf("sinks %llu after the step; |dp| = %.2e, |dL| = %.2e (|p0| = %.2e, |L0| = %.2e)\n",
              static_cast<unsigned long long>(sim.sinks_formed()), (p1 - p0).norm(),
              (L1 - L0).norm(), p0.norm(), L0.norm());
  EXPECT_NEAR(M1, M0, 1e-14);  // round-off of the absorptions
  EXPECT_LT((p1 - p0).norm(), 1e-8);
  EXPECT_LT((L1 - L0).norm(), 1e-8);
  // The run goes on with the sink (tree rebuilt, fields compacted).
  for (int k = 0; k < 5; ++k) sim.step(sim.timestep());
  const auto c = sim.conserved();
  EXPECT_TRUE(std::isfinite(c.E_tot()));
}

}  // namespace
}  // namespace virial::integrate
