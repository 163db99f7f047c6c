// The sinks' orbital time step (sinks/sink_step.hpp): the closest pair's
// two-body orbit, minimum-image in a periodic box.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>
#include <vector>

#include "sink_test_util.hpp"
#include "sinks/sink_step.hpp"

using namespace virial;
using namespace virial::sinks;
using namespace virial::sinks::testing;

namespace {

// Two sinks of mass 1/2, 0.04 apart along x, centred at x = xc, positions
// wrapped into the box of side 1; their steps in `box`.
std::vector<double> pair_steps(double xc, const Box<3>& box) {
  const Box<3> unit = Box<3>::cubic(1.0);
  ParticleStore<3> s = gas_store(2);
  for (int k : {0, 1}) {
    s.type[k] = ParticleType::Sink;
    s.mass[k] = 0.5;
  }
  s.pos[0] = unit.wrap(Vec<3>(xc - 0.02, 0.5, 0.5));
  s.pos[1] = unit.wrap(Vec<3>(xc + 0.02, 0.5, 0.5));
  std::vector<double> dt(2, std::numeric_limits<double>::infinity());
  sink_timesteps(s, sink_points(s), box, physics(1.0, 0.001), dt);
  return dt;
}

}  // namespace

TEST(SinkTimestep, SamePairAtTheCentreAndAcrossTheBoundary) {
  // r = 0.04 > h_s = 0.0028, G (m_a + m_b) = 1: dt = 0.02 x 2 pi sqrt(0.04^3)
  // = 1.0053e-3 for both sinks, at x = 0.5 and at x = 0 (the sinks at 0.98 and
  // 0.02: 0.96 apart directly, which gave a step 186 times longer).
  const Box<3> box = Box<3>::cubic(1.0);
  const double expected = kOrbitFraction * 2 * std::numbers::pi * std::pow(0.04, 1.5);
  const auto centre = pair_steps(0.5, box);
  const auto across = pair_steps(0.0, box);
  for (int k : {0, 1}) {
    EXPECT_NEAR(centre[k], expected, 1e-12 * expected);
    EXPECT_NEAR(across[k], centre[k], 1e-12 * expected);
  }
  // An open box takes the direct separation (the pair across x = 0 is then 0.96 apart).
  const auto open = pair_steps(0.0, Box<3>::open());
  EXPECT_GT(open[0], 100 * expected);
}

TEST(SinkTimestep, OnlyOtherSinksCount) {
  // One sink alone (itself by ID in the list): no limit.
  ParticleStore<3> s = gas_store(2);
  s.type[0] = ParticleType::Sink;
  s.mass[0] = 1;
  std::vector<double> dt(2, 7.0);
  sink_timesteps(s, sink_points(s), Box<3>::open(), physics(1.0, 0.01), dt);
  EXPECT_EQ(dt[0], 7.0);
  EXPECT_EQ(dt[1], 7.0);
}
