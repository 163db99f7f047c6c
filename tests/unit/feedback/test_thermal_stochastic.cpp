// The thermal-stochastic model and the feedback solver (src/feedback): the
// heating energy of Delta T, the energy of a star's supernovae, the number
// of particles it heats on average against Dalla Vecchia & Schaye (2012),
// and the expected energy of the stochastic choice.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <string>

#include "core/errors.hpp"
#include "feedback/feedback_solver.hpp"
#include "feedback/thermal_stochastic.hpp"

namespace virial::feedback {
namespace {

constexpr double kGamma = 5.0 / 3.0;
constexpr double kKb = 1.380649e-16, kMp = 1.67262192e-24, kX = 0.76;
constexpr double kMsun = 1.98841e33;
// Msun, pc, km/s: the energy unit 1e10 erg/g, the time unit 0.978 Myr.
const FeedbackUnits kUnits{kMsun, 1e10, 3.085678e18 / 1e5};

TEST(ThermalStochastic, HeatingEnergyIsDeltaTOfIonisedGas) {
  // Delta u = k Delta T / ((gamma - 1) mu m_p) with mu = 4 / (3 + 5 X) =
  // 0.5882, written out: 6.656e15 erg/g for 10^7.5 K. Measured: equal to
  // 1e-15 (bound 1e-12; neutral gas's mu 1.22 would be off by a factor 2.07).
  const FeedbackParams p;
  const ThermalStochastic m(p, kGamma, 1.0);
  const double mu = 4 / (3 + 5 * kX);
  const double expected = kKb * 3.16228e7 / ((kGamma - 1) * mu * kMp);
  EXPECT_NEAR(m.heating_energy() / expected, 1.0, 1e-12);
  EXPECT_NEAR(expected, 6.656e15, 0.001e15);
}

TEST(ThermalStochastic, AStarHeatsAbout1Point3ParticlesPerGasMass) {
  // Dalla Vecchia & Schaye (2012) sec. 2: with 1.736e49 erg per solar mass
  // and Delta T = 10^7.5 K a star heats on average about 1.3 (m_* / m_g)
  // gas particles. Measured: 1.3115 for m_* = m_g, and 48 p = 1.3115 over
  // 48 neighbours of m_g each (bounds 1.30-1.32; energy_fraction 0.5 halves
  // it; Delta T = 10^8 K: 0.415).
  const FeedbackParams p;
  const auto s = make_feedback_solver(p, kGamma, kUnits);
  const double m_gas = 1e4;  // Msun
  const double E = s->energy(m_gas);
  const double heated = E / (s->heating_energy() * m_gas);
  EXPECT_GT(heated, 1.30);
  EXPECT_LT(heated, 1.32);
  const ThermalStochastic m(p, kGamma, kUnits.energy_in_erg_per_g);
  EXPECT_NEAR(48 * m.probability(E, 48 * m_gas), heated, 1e-12);
  // The energy in cgs: 1.736e49 erg per solar mass, written out.
  EXPECT_NEAR(E * kMsun * kUnits.energy_in_erg_per_g / (1.736e49 * m_gas), 1.0, 1e-12);
}

TEST(ThermalStochastic, ExpectedEnergyIsTheSupernovaeAndAtMostAllIsHeated) {
  // Over 2e5 pairs of one star (the draws of one star with gas IDs 1..2e5)
  // at p = 0.1: the heated fraction 0.1 within 4 sigma (sigma = 6.7e-4;
  // measured 0.0996); each heating gives exactly Delta u. Where p would be
  // 2.5 every neighbour takes E / M (the energy then exact).
  const FeedbackParams p;
  const auto s = make_feedback_solver(p, kGamma, kUnits);
  const double du = s->heating_energy();
  const double M = 100.0, E = 0.1 * du * M;
  constexpr int n = 200000;
  int heated = 0;
  for (int j = 1; j <= n; ++j) {
    const double got = s->received(E, M, 7, static_cast<std::uint64_t>(j));
    if (got > 0) {
      ++heated;
      EXPECT_EQ(got, du);
    }
  }
  const double f = static_cast<double>(heated) / n;
  std::printf("heated fraction %.5f at p = 0.1\n", f);
  EXPECT_NEAR(f, 0.1, 4 * std::sqrt(0.1 * 0.9 / n));
  EXPECT_DOUBLE_EQ(s->received(2.5 * du * M, M, 7, 1), 2.5 * du);
}

TEST(FeedbackSolver, DelayIsInCodeTimeAndBadKeysAreNamed) {
  // 30 Myr in units of 0.9778 Myr: 30.68.
  const FeedbackParams p;
  const auto s = make_feedback_solver(p, kGamma, kUnits);
  EXPECT_NEAR(s->delay(), 30 * 3.15576e13 / kUnits.time_in_s, 1e-9);
  EXPECT_NEAR(s->delay(), 30.68, 0.01);
  FeedbackParams bad;
  bad.model = "kinetic";
  try {
    make_feedback_solver(bad, kGamma, kUnits);
    ADD_FAILURE() << "an unknown model was taken";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("feedback.model"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("thermal-stochastic"), std::string::npos) << e.what();
  }
  bad = FeedbackParams{};
  bad.heating_temperature = -1;
  try {
    make_feedback_solver(bad, kGamma, kUnits);
    ADD_FAILURE() << "a negative Delta T was taken";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("heating_temperature"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace virial::feedback
