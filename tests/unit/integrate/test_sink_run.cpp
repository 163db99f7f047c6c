// Sinks in a Simulation: the checks that need the rest of the run (softening,
// initial densities), and one creation through the run's own step.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <string>

#include "cold_ball.hpp"
#include "core/errors.hpp"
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

std::string error_of(auto&& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(SinkRun, AccretionRadiusBelowSofteningNamesTheKey) {
  const std::string m =
      error_of([] { Simulation<3> sim(sink_params(10, 0.01), ball(), Box<3>::open(), 0.0); });
  EXPECT_NE(m.find("sinks.accretion_radius"), std::string::npos) << m;
}

TEST(SinkRun, ThresholdBelowTheInitialDensityNamesTheKey) {
  // The ball's density is 3 / (4 pi) = 0.24.
  const std::string m = error_of([] {
    Simulation<3> sim(sink_params(0.1, 0.1), ball(), Box<3>::open(), 0.0);
    sim.start();
  });
  EXPECT_NE(m.find("sinks.density_threshold"), std::string::npos) << m;
}

TEST(SinkRun, SinksFormInAGlobalStepAndTheRunGoesOn) {
  // Threshold just above the initial density (0.24 in the middle, rising as
  // the ball falls in): the densest converging particle of its group becomes a
  // sink with its neighbours within 0.3 (measured: two sinks in the same step,
  // from the symmetric lattice ball).
  Simulation<3> sim(sink_params(0.3, 0.3), ball(), Box<3>::open(), 0.0);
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
  const auto [M0, p0, L0] = totals();
  const std::size_t n0 = sim.store().size();
  for (int k = 0; k < 200 && sim.sinks_formed() == 0; ++k) sim.step(sim.timestep());
  ASSERT_GE(sim.sinks_formed(), 1u);
  EXPECT_LT(sim.store().size(), n0);
  EXPECT_EQ(sim.store().count(ParticleType::Sink), sim.sinks_formed());
  const auto [M1, p1, L1] = totals();
  EXPECT_NEAR(M1, M0, 1e-14);              // round-off of the absorptions
  (void)p0, (void)p1, (void)L0, (void)L1;  // not conserved exactly by the tree over a step
  // The run goes on with the sink (tree rebuilt, fields compacted).
  for (int k = 0; k < 5; ++k) sim.step(sim.timestep());
  const auto c = sim.conserved();
  EXPECT_TRUE(std::isfinite(c.E_tot()));
}

}  // namespace
}  // namespace virial::integrate
