// [cooling] rows and refusals (cooling/cooling_params.hpp).
#include <gtest/gtest.h>

#include <string>

#include "cooling/cooling_params.hpp"
#include "core/errors.hpp"

namespace virial::cooling {
namespace {

std::string refusal(const CoolingParams& p) {
  try {
    p.validate();
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(CoolingParams, DefaultsOfTheInterface) {
  const CoolingParams p;
  EXPECT_FALSE(p.enabled);
  EXPECT_EQ(p.function, "primordial");
  EXPECT_TRUE(p.uv_background);
  EXPECT_EQ(p.temperature_floor, 10.0);
  EXPECT_EQ(p.metallicity, 0.0);
  EXPECT_EQ(p.timestep_fraction, 0.1);
  EXPECT_EQ(refusal(p), "");  // off: the default function is not asked for
}

TEST(CoolingParams, PrimordialRunsMetalFreeOnly) {
  // No metal table in this build (cooling/metal_cooling.hpp): Z > 0 is
  // refused naming the key.
  CoolingParams p;
  p.enabled = true;
  EXPECT_EQ(refusal(p), "");
  p.metallicity = 0.01;
  const std::string e = refusal(p);
  EXPECT_NE(e.find("cooling.metallicity"), std::string::npos) << e;
}

TEST(CoolingParams, RefusalsNameTheKey) {
  CoolingParams p;
  p.enabled = true;
  p.function = "koyama-inutsuka";
  EXPECT_EQ(refusal(p), "");
  p.function = "tabulated";
  EXPECT_NE(refusal(p).find("cooling.function"), std::string::npos);
  p.function = "koyama-inutsuka";
  p.metallicity = 0.02;
  EXPECT_NE(refusal(p).find("cooling.metallicity"), std::string::npos);
  p.metallicity = 0;
  p.temperature_floor = 0;
  EXPECT_NE(refusal(p).find("cooling.temperature_floor"), std::string::npos);
  p.temperature_floor = 10;
  p.timestep_fraction = -1;
  EXPECT_NE(refusal(p).find("cooling.timestep_fraction"), std::string::npos);
}

}  // namespace
}  // namespace virial::cooling
