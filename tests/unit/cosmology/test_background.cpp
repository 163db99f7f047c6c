//! The Friedmann background and the comoving drift/kick integrals against
//! closed forms: Einstein-de Sitter (t = 2 / (3 H0) a^1.5, drift
//! 2 / H0 (a0^-1/2 - a1^-1/2), ...), de Sitter-like Lambda + matter
//! (t = 2 / (3 H0 sqrt(OL)) asinh(sqrt(OL / Om) a^1.5)), the open Milne-like
//! curvature case; parameter checks.
#include <gtest/gtest.h>

#include <cmath>

#include "core/errors.hpp"
#include "cosmology/background.hpp"

namespace virial::cosmology {
namespace {

CosmologyParams eds() {
  CosmologyParams p;
  p.enabled = true, p.omega_m = 1, p.omega_lambda = 0, p.h = 0.5;
  return p;
}

TEST(Background, EinsteinDeSitterClosedForms) {
  const double H0 = 0.1;
  const Background b(eds(), H0);
  for (double a : {0.02, 0.1, 0.5, 1.0}) {
    EXPECT_NEAR(b.cosmic_time(a), 2.0 / (3.0 * H0) * std::pow(a, 1.5), 1e-13 * b.cosmic_time(a))
        << a;
    EXPECT_NEAR(b.hubble(a), H0 * std::pow(a, -1.5), 1e-15 * b.hubble(a));
  }
  const double a0 = 0.02, a1 = 0.7;
  // dt = da / (a H) = a^(1/2) da / H0.
  const double drift =
      2.0 / H0 * (1.0 / std::sqrt(a0) - 1.0 / std::sqrt(a1));       // int a^-3/2 da / H0
  const double gkick = 2.0 / H0 * (std::sqrt(a1) - std::sqrt(a0));  // int a^-1/2 da / H0
  const double hkick = drift;  // gamma = 5/3: a^(3 (gamma - 1)) = a^2, the drift's
  EXPECT_NEAR(b.drift_factor(a0, a1), drift, 1e-13 * drift);
  EXPECT_NEAR(b.gravity_kick_factor(a0, a1), gkick, 1e-13 * gkick);
  EXPECT_NEAR(b.hydro_kick_factor(a0, a1, 5.0 / 3.0), hkick, 1e-13 * hkick);
  // gamma = 4/3: int dt / a = the gravity kick.
  EXPECT_NEAR(b.hydro_kick_factor(a0, a1, 4.0 / 3.0), gkick, 1e-13 * gkick);
  // Reversed limits change the sign; a zero interval is zero.
  EXPECT_NEAR(b.drift_factor(a1, a0), -drift, 1e-13 * drift);
  EXPECT_EQ(b.drift_factor(a0, a0), 0.0);
  // Additive over a split.
  EXPECT_NEAR(b.drift_factor(a0, 0.1) + b.drift_factor(0.1, a1), drift, 1e-13 * drift);
}

TEST(Background, FlatLambdaCosmicTime) {
  CosmologyParams p = eds();
  p.omega_m = 0.3, p.omega_lambda = 0.7;
  const double H0 = 0.1;
  const Background b(p, H0);
  for (double a : {0.02, 0.5, 1.0, 2.0}) {
    const double t =
        2.0 / (3.0 * H0 * std::sqrt(0.7)) * std::asinh(std::sqrt(0.7 / 0.3) * std::pow(a, 1.5));
    EXPECT_NEAR(b.cosmic_time(a), t, 1e-12 * t) << a;
  }
  // Age of the universe: 0.9641 / H0 for (0.3, 0.7) (the closed form above at a = 1).
  EXPECT_NEAR(b.cosmic_time(1.0) * H0, 0.96409, 1e-5);
  // The gravity kick is int da / (a^2 H) as a direct Simpson sum in a.
  const double a0 = 0.1, a1 = 1.0;
  double s = 0;
  const int n = 20000;
  for (int k = 0; k <= n; ++k) {
    const double a = a0 + (a1 - a0) * k / n;
    const double w = (k == 0 || k == n) ? 1 : (k % 2 ? 4 : 2);
    s += w / (a * a * b.hubble(a));
  }
  s *= (a1 - a0) / (3.0 * n);
  EXPECT_NEAR(b.gravity_kick_factor(a0, a1), s, 1e-10 * s);
}

TEST(Background, OpenUniverseWithCurvature) {
  // Omega_m = 0.3, no Lambda: Omega_k = 0.7, t(a) in closed form
  // (int sqrt(y / (1 + y)) dy with a = Om y / Ok): with x = Ok a / Om,
  // H0 t = (Om / (2 Ok^1.5)) [2 sqrt(x (1 + x)) - 2 asinh(sqrt(x))].
  CosmologyParams p = eds();
  p.omega_m = 0.3, p.omega_lambda = 0.0;
  const double H0 = 0.1;
  const Background b(p, H0);
  EXPECT_NEAR(p.omega_k(), 0.7, 1e-15);
  for (double a : {0.05, 0.5, 1.0}) {
    const double x = 0.7 * a / 0.3;
    const double t = 0.3 / (2 * std::pow(0.7, 1.5)) *
                     (2 * std::sqrt(x * (1 + x)) - 2 * std::asinh(std::sqrt(x))) / H0;
    EXPECT_NEAR(b.cosmic_time(a), t, 1e-10 * t) << a;
  }
  EXPECT_NEAR(b.e_of_a(0.5), std::sqrt(0.3 / 0.125 + 0.7 / 0.25), 1e-14);
}

TEST(Background, ParameterChecks) {
  CosmologyParams p = eds();
  EXPECT_THROW(Background(p, 0.0), InputError);
  p.omega_b = 1.5;
  try {
    Background(p, 0.1);
    ADD_FAILURE() << "omega_b > omega_m accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("cosmology.omega_b"), std::string::npos) << e.what();
  }
  // A closed universe that recollapses: Om = 3, OL = 0 stops at a = Om / (Om - 1) = 1.5.
  CosmologyParams c = eds();
  c.omega_m = 3, c.omega_lambda = 0;
  const Background b(c, 0.1);
  EXPECT_NO_THROW(b.check_range(0.1, 1.4));
  EXPECT_THROW(b.check_range(0.1, 2.0), InputError);
  EXPECT_THROW(b.check_range(0.5, 0.4), InputError);
}

}  // namespace
}  // namespace virial::cosmology
