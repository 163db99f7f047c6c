//! Metal-line cooling (src/cooling/metal_cooling.*): no table is compiled
//! in, so metal-free gas gets exactly zero and any metallicity > 0 is an
//! input error naming the key and what is supported.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "cooling/metal_cooling.hpp"
#include "core/errors.hpp"

namespace virial::cooling {
namespace {

TEST(MetalCooling, MetalFreeGasHasNone) {
  for (double T : {1e2, 1e4, 1e6, 1e8}) EXPECT_EQ(metal_line_cooling_rate(T, 0.0), 0.0) << T;
}

TEST(MetalCooling, MetallicityAboveZeroIsRefused) {
  static_assert(!kMetalLineCoolingAvailable);
  for (double Z : {1e-6, 0.0134, 0.02}) {
    try {
      metal_line_cooling_rate(1e6, Z);
      ADD_FAILURE() << "accepted metallicity " << Z;
    } catch (const InputError& e) {
      const std::string m = e.what();
      EXPECT_NE(m.find("[cooling] metallicity"), std::string::npos) << m;
      EXPECT_NE(m.find("supported: metallicity = 0"), std::string::npos) << m;
    }
  }
  EXPECT_THROW(metal_line_cooling_rate(1e6, -0.01), InputError);
  EXPECT_THROW(metal_line_cooling_rate(1e6, std::nan("")), InputError);
}

}  // namespace
}  // namespace virial::cooling
