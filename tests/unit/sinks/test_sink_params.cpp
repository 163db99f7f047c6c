// [sinks] parameters: rows, the checks that name the key.
#include <gtest/gtest.h>

#include <string>

#include "core/errors.hpp"
#include "sinks/sink_params.hpp"

using namespace virial;
using namespace virial::sinks;

namespace {
std::string message(auto&& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}
}  // namespace

TEST(SinkParams, DefaultsOffAndValid) {
  SinkParams p;
  EXPECT_FALSE(p.enabled);
  EXPECT_NO_THROW(p.validate());
  EXPECT_NO_THROW(p.check_run(0.1, false, false));  // off: nothing to check
  EXPECT_NO_THROW(p.check_initial_density(1e30));
}

TEST(SinkParams, EnabledNeedsBothKeys) {
  SinkParams p;
  p.enabled = true;
  p.accretion_radius = 0.1;
  EXPECT_NE(message([&] { p.validate(); }).find("sinks.density_threshold"), std::string::npos);
  p.density_threshold = 10;
  p.accretion_radius = 0;
  EXPECT_NE(message([&] { p.validate(); }).find("sinks.accretion_radius"), std::string::npos);
  p.accretion_radius = -1;
  EXPECT_NE(message([&] { p.validate(); }).find("sinks.accretion_radius"), std::string::npos);
}

TEST(SinkParams, AccretionRadiusBelowSofteningIsAnError) {
  SinkParams p;
  p.enabled = true;
  p.density_threshold = 10;
  p.accretion_radius = 0.01;
  const std::string m = message([&] { p.check_run(0.02, true, true); });
  EXPECT_NE(m.find("sinks.accretion_radius"), std::string::npos) << m;
  EXPECT_NE(m.find("gravity.softening"), std::string::npos) << m;
  EXPECT_NO_THROW(p.check_run(0.01, true, true));
  EXPECT_NE(message([&] { p.check_run(0.01, false, true); }).find("gravity"), std::string::npos);
}

TEST(SinkParams, ThresholdBelowInitialDensityIsAnError) {
  SinkParams p;
  p.enabled = true;
  p.density_threshold = 10;
  p.accretion_radius = 0.1;
  const std::string m = message([&] { p.check_initial_density(12); });
  EXPECT_NE(m.find("sinks.density_threshold"), std::string::npos) << m;
  EXPECT_NO_THROW(p.check_initial_density(9.9));
}

TEST(SinkParams, ThresholdMessageSaysCodeUnitsAndTheConversion) {
  // The threshold is a code-unit density: the message says so and how a
  // density in g/cm^3 converts (times length_in_cm^3 / mass_in_g), with the
  // Boss-Bodenheimer example's value (1e-12 g/cm^3 x (1e16 cm)^3 / 1.988e33 g
  // = 502.9 in its units). Mutation: the former text ("e.g. 1e-13 g/cm^3 in code
  // units", which reads as a density in g/cm^3) fails.
  SinkParams p;
  p.enabled = true;
  p.accretion_radius = 0.1;
  const std::string m = message([&] { p.validate(); });
  EXPECT_NE(m.find("in code units M/L^3"), std::string::npos) << m;
  EXPECT_NE(m.find("times length_in_cm^3 / mass_in_g"), std::string::npos) << m;
  EXPECT_NE(m.find("1e-12 g/cm^3 is 503"), std::string::npos) << m;
  p.density_threshold = 10;
  const std::string d = message([&] { p.check_initial_density(12); });
  EXPECT_NE(d.find("code units"), std::string::npos) << d;
}
