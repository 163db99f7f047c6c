// Linear growth, the Eisenstein & Hu (1998) transfer function, tabulated
// spectra and the sigma8 normalisation (docs/physics.md §19.1-19.2).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>

#include "core/errors.hpp"
#include "ics/cosmo/growth.hpp"
#include "ics/cosmo/power_spectrum.hpp"

using namespace virial;
using namespace virial::ics::cosmo;

namespace {

// An independent sigma(R): trapezoid rule in k (not ln k) on 2e6 points.
double sigma_trapezoid(const PowerSpectrum& p, double radius, double k_lo, double k_hi) {
  const int n = 2000000;
  const double dk = (k_hi - k_lo) / n;
  double sum = 0;
  for (int i = 0; i <= n; ++i) {
    const double k = k_lo + i * dk;
    const double x = k * radius;
    const double w = x < 1e-3 ? 1.0 : 3.0 * (std::sin(x) - x * std::cos(x)) / (x * x * x);
    sum += (i == 0 || i == n ? 0.5 : 1.0) * k * k * p(k) * w * w;
  }
  return std::sqrt(sum * dk / (2.0 * M_PI * M_PI));
}

}  // namespace

TEST(CosmoGrowth, EinsteinDeSitterIsA) {
  const Cosmology eds{.omega_m = 1.0, .omega_lambda = 0.0, .omega_b = 0.0, .h = 0.5};
  for (double a : {0.02, 0.1, 0.5, 1.0}) {
    // Measured: |D - a| / a < 2e-15; f - 1 < 1e-14 (Simpson on a polynomial).
    EXPECT_NEAR(growth_factor(eds, a), a, 1e-12 * a);
    EXPECT_NEAR(growth_rate(eds, a), 1.0, 1e-12);
    EXPECT_NEAR(second_order_growth(eds, a, a), -3.0 / 7.0 * a * a, 1e-15);
    EXPECT_NEAR(second_order_rate(eds, a), 2.0, 1e-15);
  }
}

TEST(CosmoGrowth, SecondOrderInLambdaCdm) {
  // Flat Omega_m = 0.3 at a = 1 (Omega_m(a) = 0.3) and a = 0.5 (Omega_m(a) =
  // 0.774194). Reference: the growth equations solved as ODEs in ln a
  // (RK4, 2e5 steps from a = 1e-5 in the EdS growing modes),
  //   D'' + (2 + dln E / dln a) D' = 3/2 Omega_m(a) D,
  //   D2'' + (2 + dln E / dln a) D2' - 3/2 Omega_m(a) D2 = -3/2 Omega_m(a) D^2,
  // give at a = 1: D = 0.778981, f1 = 0.512796, D2 / D^2 = -0.432270,
  // f2 = dln D2 / dln a = 1.040448; at a = 0.5: D = 0.476585, f1 = 0.869285,
  // D2 / D^2 = -0.429346, f2 = 1.743389. The Bouchet et al. (1995) fits give
  // -3/7 0.3^(-1/143) = -0.432195 and 2 0.3^(6/11) = 1.037107 at a = 1
  // (-0.429339, 1.739412 at 0.5): within 2e-4 and 0.33 % of the ODE.
  // Tolerances 3e-4 (c2) and 0.5 % (f2): the exponent +1/143 gives -0.42498,
  // 6/11 -> 1 gives f2 = 0.6, +3/7 the wrong sign: each fails.
  const Cosmology lcdm{.omega_m = 0.3, .omega_lambda = 0.7, .omega_b = 0.0, .h = 0.7};
  struct Ode {
    double a, d, f1, c2, f2;
  };
  for (const Ode& r : {Ode{1.0, 0.778981, 0.512796, -0.432270, 1.040448},
                       Ode{0.5, 0.476585, 0.869285, -0.429346, 1.743389}}) {
    // The integral form of D and f is exact: it agrees to the 6 digits given.
    EXPECT_NEAR(growth_factor(lcdm, r.a), r.d, 2e-6) << r.a;
    EXPECT_NEAR(growth_rate(lcdm, r.a), r.f1, 2e-6) << r.a;
    EXPECT_NEAR(second_order_growth(lcdm, r.a, 1.0), r.c2, 3e-4) << r.a;
    EXPECT_NEAR(second_order_growth(lcdm, r.a, 2.0), 4.0 * r.c2, 1.2e-3) << r.a;  // ~ D1^2
    EXPECT_NEAR(second_order_rate(lcdm, r.a), r.f2, 5e-3 * r.f2) << r.a;
  }
  // The fits themselves, by hand to 6 digits.
  EXPECT_NEAR(second_order_growth(lcdm, 1.0, 1.0), -0.432195, 1e-6);
  EXPECT_NEAR(second_order_rate(lcdm, 1.0), 1.037107, 1e-6);
}

TEST(CosmoGrowth, LambdaCdmSuppressionOnCarrollPressTurnerFit) {
  // g = D(1) / a for Omega_m = 0.3, Omega_Lambda = 0.7: the fit of Carroll,
  // Press & Turner (1992, eq. 29) gives 0.7789; the fit is good to ~1 %.
  // Measured: the integral gives 0.7789 (difference < 1e-3).
  const Cosmology lcdm{.omega_m = 0.3, .omega_lambda = 0.7, .omega_b = 0.0, .h = 0.7};
  const auto cpt = [](double om, double ol) {
    return 2.5 * om / (std::pow(om, 4.0 / 7.0) - ol + (1.0 + om / 2.0) * (1.0 + ol / 70.0));
  };
  EXPECT_NEAR(cpt(0.3, 0.7), 0.7779, 1e-4);
  std::printf(
      "D(1): LCDM %.6f (fit %.6f), open %.6f (fit %.6f)\n", growth_factor(lcdm, 1.0), cpt(0.3, 0.7),
      growth_factor(Cosmology{.omega_m = 0.3, .omega_lambda = 0.0, .omega_b = 0.0, .h = 0.7}, 1.0),
      cpt(0.3, 0.0));
  EXPECT_NEAR(growth_factor(lcdm, 1.0), cpt(0.3, 0.7), 0.01 * cpt(0.3, 0.7));
  // Open, no Lambda (Omega_m = 0.3): the same fit, 0.4488 at a = 1 (the fit is
  // built for this case too); measured difference < 1 %.
  const Cosmology open{.omega_m = 0.3, .omega_lambda = 0.0, .omega_b = 0.0, .h = 0.7};
  EXPECT_NEAR(growth_factor(open, 1.0), cpt(0.3, 0.0), 0.01 * cpt(0.3, 0.0));
  // The fit at a < 1 uses Omega(a): D(0.5) / 0.5 against cpt(Omega_m(a), Omega_L(a)).
  const double a = 0.5, e2 = lcdm.e_of_a(a) * lcdm.e_of_a(a);
  const double om = lcdm.omega_m_at(a), ol = lcdm.omega_lambda / e2;
  EXPECT_NEAR(growth_factor(lcdm, a) / a, cpt(om, ol), 0.01 * cpt(om, ol));
}

TEST(CosmoGrowth, GrowthRateIsTheLogDerivative) {
  // f against a centred difference of ln D (step 1e-4 in ln a: error ~1e-9),
  // and against Omega_m(a)^0.55 (Linder 2005: good to ~0.3 % for LCDM; measured 0.1 %).
  for (const Cosmology c :
       {Cosmology{.omega_m = 0.3, .omega_lambda = 0.7, .omega_b = 0, .h = 0.7},
        Cosmology{.omega_m = 0.3, .omega_lambda = 0.0, .omega_b = 0, .h = 0.7},
        Cosmology{.omega_m = 0.5, .omega_lambda = 0.8, .omega_b = 0, .h = 0.7}}) {
    for (double a : {0.02, 0.3, 1.0}) {
      const double e = 1e-4;
      const double num = (std::log(growth_factor(c, a * std::exp(e))) -
                          std::log(growth_factor(c, a * std::exp(-e)))) /
                         (2 * e);
      EXPECT_NEAR(growth_rate(c, a), num, 1e-7) << c.omega_m << " " << c.omega_lambda << " " << a;
    }
  }
  const Cosmology lcdm{.omega_m = 0.3, .omega_lambda = 0.7, .omega_b = 0.0, .h = 0.7};
  EXPECT_NEAR(growth_rate(lcdm, 1.0), std::pow(0.3, 0.55), 0.01 * std::pow(0.3, 0.55));
  std::printf("f(1) LCDM %.6f, Omega^0.55 %.6f\n", growth_rate(lcdm, 1.0), std::pow(0.3, 0.55));
}

TEST(CosmoGrowth, GasTemperature) {
  // Omega_b h^2 = 0.022: 1 + z_dec = 160. Above it T = 2.7255 (1 + z).
  const Cosmology c{.omega_m = 0.3, .omega_lambda = 0.7, .omega_b = 0.022 / 0.49, .h = 0.7};
  EXPECT_NEAR(gas_temperature(c, 1.0 / 201.0), 2.7255 * 201.0, 1e-9);
  EXPECT_NEAR(gas_temperature(c, 1.0 / 50.0), 2.7255 * 50.0 * 50.0 / 160.0, 1e-9);
  // u = k T / ((gamma - 1) mu m_p), neutral mu = 1 / (0.76 + 0.24 / 4) = 1.2195:
  // 1e4 K -> 1.380649e-12 / (2/3 1.2195 1.67262e-24) cm^2/s^2 = 101.53 (km/s)^2.
  EXPECT_NEAR(internal_energy_of_temperature(1e4, 5.0 / 3.0), 101.53, 0.01);
}

TEST(CosmoPower, EisensteinHuShape) {
  // Without baryons Gamma_eff = Omega_m h and T(q) = L0 / (L0 + C0 q^2)
  // (EH98 eqs. 28-29); at q = 1: L0 = ln(2e + 1.8), C0 = 14.2 + 731 / 63.5.
  const Cosmology c{.omega_m = 0.3, .omega_lambda = 0.7, .omega_b = 0.0, .h = 0.7};
  const double theta = 2.7255 / 2.7;
  const double k1 = 0.3 * 0.7 / (theta * theta);
  const double l0 = std::log(2 * M_E + 1.8), c0 = 14.2 + 731.0 / 63.5;
  EXPECT_NEAR(eisenstein_hu_nowiggle(c, k1), l0 / (l0 + c0), 1e-12);
  EXPECT_NEAR(eisenstein_hu_nowiggle(c, 1e-6), 1.0, 1e-4);
  // Baryons suppress the small-scale power (alpha_Gamma < 1): T(1 h/Mpc) lower
  // with Omega_b = 0.05 than without (measured ratio 0.74).
  const Cosmology cb{.omega_m = 0.3, .omega_lambda = 0.7, .omega_b = 0.05, .h = 0.7};
  EXPECT_LT(eisenstein_hu_nowiggle(cb, 1.0), 0.9 * eisenstein_hu_nowiggle(c, 1.0));
}

TEST(CosmoPower, Sigma8Normalisation) {
  // sigma(8 Mpc/h) of the normalised spectrum by an independent quadrature:
  // measured relative difference 2e-7 (EH) and 3e-7 (table); required 1e-3.
  const Cosmology c{.omega_m = 0.3, .omega_lambda = 0.7, .omega_b = 0.04, .h = 0.7};
  PowerSpectrum p = PowerSpectrum::eisenstein_hu(c, 0.96);
  p.normalise(0.8);
  EXPECT_NEAR(p.sigma(8.0), 0.8, 1e-10);
  EXPECT_NEAR(sigma_trapezoid(p, 8.0, 1e-6, 50.0), 0.8, 0.8e-3);
  // The same shape as a CAMB-style table (400 rows, 1e-4 .. 100 h/Mpc).
  std::vector<double> k, pk;
  for (int i = 0; i < 400; ++i) {
    k.push_back(1e-4 * std::pow(1e6, i / 399.0));
    pk.push_back(p(k.back()));
  }
  PowerSpectrum t = PowerSpectrum::from_table(k, pk, "table");
  EXPECT_NEAR(t.sigma(8.0), 0.8, 2e-3);  // as given: log-log interpolation error only
  t.normalise(0.9);
  EXPECT_NEAR(sigma_trapezoid(t, 8.0, 1e-4, 50.0), 0.9, 0.9e-3);
  EXPECT_TRUE(t.covers(1e-3, 10.0));
  EXPECT_FALSE(t.covers(1e-5, 10.0));
  EXPECT_EQ(t(1e3), 0.0);
}

TEST(CosmoPower, TableErrorsNameTheOption) {
  const auto dir = std::filesystem::temp_directory_path() / "virial_cosmo_power";
  std::filesystem::create_directories(dir);
  const auto expect_error = [&](const std::string& text, const std::string& part) {
    const std::string path = (dir / "p.txt").string();
    std::ofstream(path) << text;
    try {
      PowerSpectrum::from_file(path, "--power");
      ADD_FAILURE() << "no error for: " << text;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("--power"), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find(part), std::string::npos) << e.what();
    }
  };
  expect_error("# k P\n0.1 100\n0.05 200\n", "increase");
  expect_error("0.1 100\n0.2 -1\n", "positive");
  expect_error("0.1 100\n0.2 abc\n", "line 2");
  expect_error("# only a comment\n", "at least 2");
  try {
    PowerSpectrum::from_file((dir / "missing.txt").string(), "--power");
    ADD_FAILURE();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("cannot be opened"), std::string::npos);
  }
  // A good file with comments and blank lines.
  const std::string path = (dir / "good.txt").string();
  std::ofstream(path) << "# CAMB\n\n1e-3 1e3\n1e-1 1e4\n1e1 1e0\n";
  const PowerSpectrum p = PowerSpectrum::from_file(path, "--power");
  EXPECT_NEAR(p(1e-2), std::sqrt(1e3 * 1e4), 1e-6);
  std::filesystem::remove_all(dir);
}
