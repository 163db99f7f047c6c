// The Schmidt law (star_formation/schmidt.hpp): rate eps_ff / t_ff of cold,
// dense gas and none elsewhere.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "star_formation/schmidt.hpp"

namespace virial::star_formation {
namespace {

TEST(Schmidt, RateIsEfficiencyOverFreeFallTimeOfColdDenseGas) {
  // t_ff = sqrt(3 pi / (32 G rho)) at n_H = 10: 1.419e7 yr (written out with
  // G = 6.6743e-8); the rate to 1e-12. Below n_H = 0.1 and above 15000 K: none.
  StarFormationParams p;
  p.model = "schmidt";
  const double T = 8000;
  const GasRates rates{[](double, double) { return 0.0; }, [&](double, double) { return T; }};
  const Schmidt law(p, 5.0 / 3.0, rates);
  const double rho = 10 * 1.67262192e-24 / 0.76;
  const double t_ff = std::sqrt(3 * std::numbers::pi / (32 * 6.6743e-8 * rho));
  EXPECT_NEAR(t_ff / 3.15576e7, 1.419e7, 0.001e7);
  EXPECT_NEAR(law.evaluate(rho, 1.0, rates).specific_rate * t_ff / 0.05, 1.0, 1e-12);
  EXPECT_FALSE(law.evaluate(rho, 1.0, rates).multiphase);
  EXPECT_EQ(law.evaluate(0.09 * 1.67262192e-24 / 0.76, 1.0, rates).specific_rate, 0.0);
  const GasRates hot{[](double, double) { return 0.0; }, [](double, double) { return 15001.0; }};
  EXPECT_EQ(law.evaluate(rho, 1.0, hot).specific_rate, 0.0);
  p.density_threshold = 20;
  EXPECT_EQ(Schmidt(p, 5.0 / 3.0, rates).evaluate(rho, 1.0, rates).specific_rate, 0.0);
}

}  // namespace
}  // namespace virial::star_formation
