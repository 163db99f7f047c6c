// The stochastic conversion (star_formation/stochastic.hpp): its
// probability, the uniformity of the hashed draws, and the count of stars
// against the Poisson expectation.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstdio>

#include "star_formation/stochastic.hpp"

namespace virial::star_formation {
namespace {

TEST(Stochastic, ProbabilityMovesTheRatesMassOnAverage) {
  // p m_* = m (1 - exp(-s dt)) exactly (to round-off), capped at 1.
  EXPECT_NEAR(conversion_probability(2.0, 1.0, 0.1, 0.5) * 1.0, 2.0 * (1 - std::exp(-0.05)), 1e-15);
  EXPECT_EQ(conversion_probability(2.0, 1.0, 10.0, 10.0), 1.0);
  EXPECT_EQ(conversion_probability(2.0, 1.0, 0.0, 1.0), 0.0);
}

TEST(Stochastic, DrawsAreUniformAndStarCountsPoisson) {
  // 1e6 draws of IDs 1..1e6 at one time: mean 0.5 to within 3 sigma (measured
  // |mean - 1/2| = 1.1e-4, sigma 2.9e-4), and the number below p = 0.01
  // within 3 sigma of 1e4 (measured 9925, sigma 99.5). Draws that ignore the
  // time (or the ID) make every particle of a step alike (or every step of
  // a particle): the second time's draws then repeat the first (checked).
  const int n = 1000000;
  double sum = 0;
  int below = 0, repeats = 0;
  for (int i = 1; i <= n; ++i) {
    const double r = uniform_draw(static_cast<std::uint64_t>(i), 0.25);
    ASSERT_GE(r, 0.0);
    ASSERT_LT(r, 1.0);
    sum += r;
    below += r < 0.01;
    repeats += r == uniform_draw(static_cast<std::uint64_t>(i), 0.5);
  }
  const double mean = sum / n;
  std::printf("mean %.6f, %d below 0.01, %d repeats\n", mean, below, repeats);
  EXPECT_LT(std::abs(mean - 0.5), 3 * std::sqrt(1.0 / 12 / n));
  EXPECT_LT(std::abs(below - 1e4), 3 * std::sqrt(1e4 * 0.99));
  EXPECT_LT(repeats, 5);
}

TEST(Stochastic, SpawnedStarIdsCarryTheGenerationAboveTheGasIds) {
  EXPECT_EQ(spawned_star_id(7, 1), 7 + (std::uint64_t{1} << 56));
  EXPECT_NE(spawned_star_id(kLargestGasId, 1), spawned_star_id(0, 2));
  EXPECT_EQ(spawned_star_id(kLargestGasId, 1) >> 56, 1u);
}

}  // namespace
}  // namespace virial::star_formation
