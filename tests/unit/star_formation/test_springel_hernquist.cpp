// The effective multiphase model of Springel & Hernquist (2003)
// (star_formation/springel_hernquist.hpp): the threshold density of their
// eq. 23 with the primordial cooling function, and x, P_eff and the rate
// against the model's equations written out here again.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "cooling/primordial.hpp"
#include "star_formation/springel_hernquist.hpp"

namespace virial::star_formation {
namespace {

constexpr double kGamma = 5.0 / 3.0;
constexpr double kMp = 1.67262192e-24, kKb = 1.380649e-16, kX = 0.76;
constexpr double kGyr = 3.15576e16;

// Energies per unit mass of SH03's fiducial temperatures, from mu written
// out: fully ionised 4 / (3 + 5 X), neutral 4 / (1 + 3 X).
double energy(double T, double mu) {
  return kKb * T / ((kGamma - 1) * mu * kMp);
}
const double kMuIonised = 4 / (3 + 5 * kX), kMuNeutral = 4 / (1 + 3 * kX);
const double kUsn = energy(1e8, kMuIonised), kUc = energy(1000, kMuNeutral);
const double kU4 = energy(1e4, kMuIonised);

GasRates primordial_rates(bool uv, double z) {
  cooling::CoolingParams c;
  c.enabled = true;
  c.uv_background = uv;
  auto f = std::make_shared<cooling::Primordial>(c, kGamma);
  auto at = std::make_shared<cooling::PrimordialExact>(f->exact_at(z));
  return {[at](double rho, double u) { return at->net_heating(rho, u); },
          [at](double rho, double u) { return at->temperature(rho, u); }};
}

TEST(SpringelHernquist, ThresholdDensityIsTheirEquation23) {
  // SH03 eq. 23 written out with the KWH96 primordial cooling of gas
  // without a UV background at u_h = u_SN / (1 + A_0) + u_c: measured
  // rho_th = 2.8674e-25 g/cm^3, n_H = 0.1303 cm^-3, x_th = 0.9047 (the
  // model's equal to round-off; bound 1e-12). The figure quoted for SH03's
  // fiducial parameters is n_H = 0.13 cm^-3; bound 5 % on it. x_th with
  // A_0 in place of A_0 + 1: 2.1e-3 off.
  StarFormationParams p;
  const GasRates no_uv = primordial_rates(false, 0.0);
  const SpringelHernquist model(p, kGamma, no_uv);
  const double rho_ref = kMp / kX;  // n_H = 1
  const double u_h = kUsn / (1 + 1000.0) + kUc;
  const double lambda0 = -no_uv.net_heating(rho_ref, u_h) / rho_ref;
  const double x_th = 1 + (1000.0 + 1) * (kUc - kU4) / kUsn;
  const double rho_th =
      x_th / std::pow(1 - x_th, 2) * (0.1 * kUsn - 0.9 * kUc) / (2.1 * kGyr * lambda0);
  const double n_th = kX * model.threshold_density() / kMp;
  std::printf("rho_th = %.4e g/cm^3, n_H = %.4f cm^-3, x_th = %.4f\n", model.threshold_density(),
              n_th, x_th);
  EXPECT_NEAR(model.threshold_density() / rho_th, 1.0, 1e-12);
  EXPECT_NEAR(n_th / 0.13, 1.0, 0.05);
}

TEST(SpringelHernquist, EffectivePressureFollowsTheSelfRegulatedCloudFraction) {
  // A cooling function with Lambda_net / rho = c rho (n_H^2 Lambda with a
  // constant Lambda) makes y = t_* c rho / (beta u_SN - (1 - beta) u_c)
  // explicit; x from SH03's formula 1 + 1/(2y) - sqrt(1/y + 1/(4y^2)) and
  // P_eff = (gamma - 1) rho ((1 - x) u_h + x u_c) at 1 .. 1e4 rho_th.
  // Measured max |P / P_ref - 1| = 8e-15; bound 1e-10. A's exponent -4/5
  // as -1: 1.6.
  StarFormationParams p;
  p.density_threshold = 0.1;
  const double rho_th = 0.1 * kMp / kX;
  const double c = 1e-22 / (kMp * kMp / (kX * kX));  // Lambda = 1e-22 n_H^2
  const GasRates rates{[c](double rho, double) { return -c * rho; },
                       [](double, double) { return 1e4; }};
  const SpringelHernquist model(p, kGamma, rates);
  double worst = 0;
  for (double f = 1; f <= 1e4; f *= 3) {
    const double rho = f * rho_th;
    const double t_star = 2.1 * kGyr / std::sqrt(f);
    const double A = 1000 * std::pow(f, -0.8);
    const double u_h = kUsn / (1 + A) + kUc;
    const double y = t_star * c * rho / (0.1 * kUsn - 0.9 * kUc);
    const double x = 1 + 1 / (2 * y) - std::sqrt(1 / y + 1 / (4 * y * y));
    const double P_ref = (kGamma - 1) * rho * ((1 - x) * u_h + x * kUc);
    worst = std::max(worst, std::abs(model.effective_pressure(rho, rates) / P_ref - 1));
    const StarFormingGas g = model.evaluate(rho, u_h, rates);
    EXPECT_TRUE(g.multiphase);
    EXPECT_NEAR(g.specific_rate * t_star / (0.9 * x), 1.0, 1e-10) << f;
    EXPECT_NEAR(g.u_eff * (kGamma - 1) * rho / P_ref, 1.0, 1e-10) << f;
  }
  std::printf("max |P_eff / P_ref - 1| = %.2e\n", worst);
  EXPECT_LT(worst, 1e-10);
  EXPECT_EQ(model.effective_pressure(0.99 * rho_th, rates), 0.0);
  EXPECT_EQ(model.evaluate(0.99 * rho_th, kUc, rates).specific_rate, 0.0);
  EXPECT_FALSE(model.evaluate(0.99 * rho_th, kUc, rates).multiphase);
}

TEST(SpringelHernquist, CloudFractionIsTheRootOfTheSelfRegulation) {
  // x solves y (1 - x)^2 = x: measured max |y (1 - x)^2 / x - 1| = 1.2e-13
  // for y = 1e-6 .. 1e6 (bound 1e-12; at y = 1e6 the double's resolution
  // of 1 - x = 1e-3); SH03's form 1 + 1/(2y) - sqrt(1/y + 1/(4y^2)), whose
  // terms cancel for small y: 9.6e-6. At y = 1e12 1 - x = 1e-6 - 5e-13
  // (the series 1/sqrt(y) - 1/(2y)) to 1.6e-11 (bound 1e-9).
  StarFormationParams p;
  p.density_threshold = 1;
  const GasRates none{[](double, double) { return 0.0; }, [](double, double) { return 0.0; }};
  const SpringelHernquist model(p, kGamma, none);
  const double rho = model.threshold_density();
  const double scale = 2.1 * kGyr / (0.1 * kUsn - 0.9 * kUc);  // y per unit cooling at threshold
  double worst = 0;
  for (double y = 1e-6; y <= 1e6; y *= 10) {
    const double x = model.cold_fraction(rho, y / scale);
    worst = std::max(worst, std::abs(y * (1 - x) * (1 - x) / x - 1));
  }
  std::printf("max |y (1 - x)^2 / x - 1| = %.2e\n", worst);
  EXPECT_LT(worst, 1e-12);
  const double w = 1 - model.cold_fraction(rho, 1e12 / scale);
  std::printf("y = 1e12: (1 - x) / (1e-6 - 5e-13) - 1 = %.2e\n", w / (1e-6 - 5e-13) - 1);
  EXPECT_NEAR(w / (1e-6 - 5e-13), 1.0, 1e-9);
  EXPECT_EQ(model.cold_fraction(rho, 0.0), 0.0);
}

}  // namespace
}  // namespace virial::star_formation
