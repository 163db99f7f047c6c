//! The UV background table (src/cooling/uv_background.*, data/cooling/
//! uv_background.txt): rows read back at tabulated redshifts, log-log
//! interpolation between rows, zero before the background switches on,
//! input errors naming the line; and the photo-heating equilibrium
//! temperature of gas at the cosmic mean density at z = 3.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "cooling/primordial_rates.hpp"
#include "cooling/uv_background.hpp"
#include "core/errors.hpp"

namespace virial::cooling {
namespace {

const UVBackground& uvb() {
  return UVBackground::published();
}

TEST(UVBackground, CompiledTableRowsAndStart) {
  // data/cooling/uv_background.txt: 86 rows, log10(1+z) = 0 ... 0.8451
  // (z = 6, printed to 4 digits: 6.00003); Gamma_HI = 1.000e-12 s^-1 on the
  // plateau 2 <= z < 3 (row log10(1+z) = 0.6000, z = 2.98).
  ASSERT_EQ(uvb().rows(), 86u);
  EXPECT_NEAR(uvb().start_redshift(), 6.0, 1e-4);
  EXPECT_EQ(uvb().row_log10_1pz(60), 0.6);
  EXPECT_EQ(uvb().row_rates(60).gamma_HI, 1.0e-12);
  EXPECT_EQ(uvb().row_rates(60).heat_HeII, 1.932715e-24);
}

TEST(UVBackground, TabulatedRowsReadBackExactly) {
  // At a row's own redshift the interpolation returns that row (to the
  // rounding of 10^x - 1 and back: measured <= 6e-16 relative; margin 1e-12).
  for (std::size_t i :
       {std::size_t{0}, std::size_t{1}, std::size_t{37}, std::size_t{60}, uvb().rows() - 1}) {
    const double z = std::pow(10.0, uvb().row_log10_1pz(i)) - 1.0;
    const PhotoRates got = uvb().at(z), want = uvb().row_rates(i);
    EXPECT_NEAR(got.gamma_HI / want.gamma_HI, 1.0, 1e-12) << i;
    EXPECT_NEAR(got.gamma_HeI / want.gamma_HeI, 1.0, 1e-12) << i;
    EXPECT_NEAR(got.gamma_HeII / want.gamma_HeII, 1.0, 1e-12) << i;
    EXPECT_NEAR(got.heat_HI / want.heat_HI, 1.0, 1e-12) << i;
    EXPECT_NEAR(got.heat_HeI / want.heat_HeI, 1.0, 1e-12) << i;
    EXPECT_NEAR(got.heat_HeII / want.heat_HeII, 1.0, 1e-12) << i;
  }
}

TEST(UVBackground, InterpolatesLogRatesInLogOnePlusZ) {
  // Half-way (in log10(1+z)) between rows 20 and 21 each rate is the
  // geometric mean of the two rows (to 1e-12).
  const double x = 0.5 * (uvb().row_log10_1pz(20) + uvb().row_log10_1pz(21));
  const PhotoRates mid = uvb().at(std::pow(10.0, x) - 1.0);
  const PhotoRates &a = uvb().row_rates(20), &b = uvb().row_rates(21);
  EXPECT_NEAR(mid.gamma_HI / std::sqrt(a.gamma_HI * b.gamma_HI), 1.0, 1e-12);
  EXPECT_NEAR(mid.heat_HeII / std::sqrt(a.heat_HeII * b.heat_HeII), 1.0, 1e-12);
}

TEST(UVBackground, ZeroBeforeTheStartRedshift) {
  const double z0 = uvb().start_redshift();
  EXPECT_GT(uvb().at(z0 * (1 - 1e-9)).gamma_HI, 0.0);
  for (double z : {z0 * (1 + 1e-9), 6.5, 20.0, 1e3}) {
    const PhotoRates p = uvb().at(z);
    EXPECT_EQ(p.gamma_HI + p.gamma_HeI + p.gamma_HeII + p.heat_HI + p.heat_HeI + p.heat_HeII, 0.0)
        << z;
  }
  // Below the first row (z = 0): the z = 0 rates.
  EXPECT_EQ(uvb().at(-0.5).gamma_HI, uvb().row_rates(0).gamma_HI);
}

TEST(UVBackground, MalformedTablesAreInputErrors) {
  auto message = [](const std::string& text) {
    try {
      UVBackground::parse(text, "t.txt");
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  const std::string good = "0.0 1 1 1 1 1 1\n0.1 1 1 1 1 1 1\n";
  EXPECT_EQ(message(good), "no error");
  EXPECT_NE(message(good + "0.2 1 1 1 1 1\n").find("t.txt line 3: expected 7 numbers"),
            std::string::npos);
  EXPECT_NE(message(good + "0.2 1 1 1 1 1 1 9\n").find("line 3"), std::string::npos);
  EXPECT_NE(message(good + "0.1 1 1 1 1 1 1\n").find("does not increase"), std::string::npos);
  EXPECT_NE(message(good + "0.2 1 -1 1 1 1 1\n").find("column 3 is negative"), std::string::npos);
  EXPECT_NE(message("# only a comment\n0.0 1 1 1 1 1 1\n").find("at least two rows"),
            std::string::npos);
}

TEST(UVBackground, PhotoHeatingEquilibriumAtMeanDensityZ3) {
  // Gas at the cosmic mean baryon density at z = 3 (Omega_b h^2 = 0.0224,
  // Planck 2018: n_H = 1.22e-5 cm^-3) in ionisation and thermal equilibrium
  // with the background: photo-heating balances recombination, excitation
  // and Compton cooling off the CMB. Simulations with published
  // backgrounds find T ~ 1-2e4 K near mean density at z = 3 (Hui & Gnedin
  // 1997, MNRAS 292, 27; Becker et al. 2011, MNRAS 410, 1096); the hard
  // alpha = 1 power law of this table heats HeII more: measured 2.62e4 K,
  // x_HI = 3.6e-6. Range asserted 1e4-4e4 K.
  const double z = 3.0;
  const double n_H = 0.76 * 0.0224 * 1.87847e-29 * std::pow(1 + z, 3) / kProtonMass_cgs;
  const PhotoRates photo = uvb().at(z);
  auto net = [&](double T) {
    return net_cooling_rate(n_H, T, z, photo, ionisation_equilibrium(n_H, T, photo));
  };
  double lo = 1e3, hi = 1e6;
  ASSERT_LT(net(lo), 0.0);  // heats
  ASSERT_GT(net(hi), 0.0);  // cools
  for (int i = 0; i < 60; ++i) {
    const double mid = std::sqrt(lo * hi);
    (net(mid) < 0 ? lo : hi) = mid;
  }
  EXPECT_GT(lo, 1e4);
  EXPECT_LT(lo, 4e4);
  const IonisationState s = ionisation_equilibrium(n_H, lo, photo);
  EXPECT_LT(s.HI, 1e-4);  // highly ionised, as the Lyman-alpha forest requires
  // Without the background the same gas only cools.
  EXPECT_GT(
      net_cooling_rate(n_H, 2e4, z, PhotoRates{}, ionisation_equilibrium(n_H, 2e4, PhotoRates{})),
      0.0);
}

}  // namespace
}  // namespace virial::cooling
