//! The primordial rates (src/cooling/kwh96_rates.*, primordial_rates.*):
//! ionisation equilibrium against KWH96 eq. 33 evaluated by hand and the
//! electron densities of Sutherland & Dopita (1993); the collisional
//! equilibrium cooling function Lambda / n_H^2 at 1e4.5-1e8 K against the
//! zero-metal CIE curve of Sutherland & Dopita (1993, ApJS 88, 253; their
//! file mzero.cie); bremsstrahlung, Compton, the molecular weight, and
//! finite results in cold gas.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <utility>

#include "cooling/kwh96_rates.hpp"
#include "cooling/primordial_rates.hpp"
#include "core/primordial_gas.hpp"

namespace virial::cooling {
namespace {

IonisationState collisional(double T) {
  return ionisation_equilibrium(1.0, T, PhotoRates{});
}

double cie_lambda(double T) {
  return net_cooling_rate(1.0, T, 0.0, PhotoRates{}, collisional(T));
}

// KWH96 eq. 33 without radiation: n_HI / n_H = alpha_HII / (alpha_HII + Gamma_eHI),
// with Table 1's coefficients written out here independently of the library.
double hand_neutral_fraction(double T) {
  const double alpha =
      8.40e-11 / std::sqrt(T) * std::pow(T / 1e3, -0.2) / (1 + std::pow(T / 1e6, 0.7));
  const double gamma = 5.85e-11 * std::sqrt(T) * std::exp(-157809.1 / T) / (1 + std::sqrt(T / 1e5));
  return alpha / (alpha + gamma);
}

TEST(Kwh96Rates, TableOneAtReferenceTemperatures) {
  // Every coefficient of KWH96 Table 1, written out here from the paper's
  // table (T_n = T / 10^n K), at 2e4, 1e5 and 1e6 K; to rounding (1e-12).
  for (double T : {2e4, 1e5, 1e6}) {
    const double s = std::sqrt(T), T3 = T / 1e3, T5 = T / 1e5, T6 = T / 1e6;
    const double c = 1.0 / (1.0 + std::sqrt(T5)),
                 h = std::pow(T3, -0.2) / (1.0 + std::pow(T6, 0.7));
    const double d =
        std::pow(T, -1.5) * std::exp(-470000.0 / T) * (1.0 + 0.3 * std::exp(-94000.0 / T));
    const RateCoefficients r = kwh96_rate_coefficients(T);
    const std::pair<double, double> rows[] = {
        {r.recomb_HII, 8.40e-11 / s * h},
        {r.recomb_HeII, 1.50e-10 * std::pow(T, -0.6353)},
        {r.recomb_dielectronic_HeII, 1.9e-3 * d},
        {r.recomb_HeIII, 3.36e-10 / s * h},
        {r.collis_ion_HI, 5.85e-11 * s * std::exp(-157809.1 / T) * c},
        {r.collis_ion_HeI, 2.38e-11 * s * std::exp(-285335.4 / T) * c},
        {r.collis_ion_HeII, 5.68e-12 * s * std::exp(-631515.0 / T) * c},
        {r.excitation_HI, 7.50e-19 * std::exp(-118348.0 / T) * c},
        {r.excitation_HeII, 5.54e-17 * std::pow(T, -0.397) * std::exp(-473638.0 / T) * c},
        {r.ionisation_HI, 1.27e-21 * s * std::exp(-157809.1 / T) * c},
        {r.ionisation_HeI, 9.38e-22 * s * std::exp(-285335.4 / T) * c},
        {r.ionisation_HeII, 4.95e-22 * s * std::exp(-631515.0 / T) * c},
        {r.recombination_HII, 8.70e-27 * s * h},
        {r.recombination_HeII, 1.55e-26 * std::pow(T, 0.3647)},
        {r.recombination_HeIII, 3.48e-26 * s * h},
        {r.dielectronic_HeII, 1.24e-13 * d},
    };
    int k = 0;
    for (auto [got, want] : rows) EXPECT_NEAR(got / want, 1.0, 1e-12) << T << " row " << k++;
  }
}

TEST(PrimordialEquilibrium, NeutralHydrogenInCollisionalEquilibrium) {
  // Measured: x_HI(10^4.5 K) = 4.7756e-3, x_HI(1e5 K) = 4.6183e-5, equal to
  // the hand evaluation to rounding (1e-12 relative); margin 1e-9.
  for (double T : {std::pow(10.0, 4.5), 1e5}) {
    const IonisationState s = collisional(T);
    EXPECT_NEAR(s.HI / hand_neutral_fraction(T), 1.0, 1e-9) << T;
    EXPECT_NEAR(s.HI + s.HII, 1.0, 1e-14);
  }
  EXPECT_NEAR(collisional(std::pow(10.0, 4.5)).HI, 4.776e-3, 1e-6);
  EXPECT_NEAR(collisional(1e5).HI, 4.618e-5, 1e-8);
}

TEST(PrimordialEquilibrium, ElectronDensityAgainstSutherlandDopita) {
  // SD93 mzero.cie: n_e / n_H = 1.042 at log T = 4.5 (H ionised, He mostly
  // HeI/HeII). Measured here 1.0435 (0.14 %); margin 1 % (SD93's helium
  // abundance is 0.064 by number, ours 0.079: at most 0.015 of electrons).
  EXPECT_NEAR(collisional(std::pow(10.0, 4.5)).e, 1.042, 0.0105);
  // Above 1e6 K everything is ionised (SD93: n_e = 1.128 = 1 + 2 x 0.064,
  // constant from log T = 5.25 on). Measured x_HI = 8.8e-7, x_HeII / y = 5.8e-5 at 1e6 K.
  for (double T : {1e6, 1e7, 1e8}) {
    const IonisationState s = collisional(T);
    EXPECT_LT(s.HI, 1e-6) << T;
    EXPECT_LT(s.HeI + s.HeII, 1e-4 * kHeliumPerHydrogen) << T;
    EXPECT_NEAR(s.e, 1.0 + 2.0 * kHeliumPerHydrogen, 1e-5) << T;
  }
}

TEST(PrimordialCooling, CollisionalEquilibriumAgainstSutherlandDopita) {
  // SD93 mzero.cie, log Lambda_N = log(Lambda_net / (n_e n_t)) with n_t the
  // H + He nuclei; compared in that normalisation so that the helium
  // abundance (0.064 there, 0.079 here) enters only through the He terms.
  // Measured differences (here - SD93) in dex: 5.0 -0.026, 5.5 -0.039,
  // 6.0 -0.013, 6.5 +0.018, 7.0 +0.013, 7.5 +0.007, 8.0 +0.005; margin 0.05 dex.
  const struct {
    double log_T, log_lambda_N;
  } sd93[] = {{5.0, -22.33}, {5.5, -23.13}, {6.0, -23.33}, {6.5, -23.28},
              {7.0, -23.12}, {7.5, -22.92}, {8.0, -22.70}};
  for (const auto& row : sd93) {
    const double T = std::pow(10.0, row.log_T);
    const IonisationState s = collisional(T);
    const double lambda_N = cie_lambda(T) / (s.e * (1.0 + kHeliumPerHydrogen));
    EXPECT_NEAR(std::log10(lambda_N), row.log_lambda_N, 0.05) << row.log_T;
  }
  // At 10^4.5 K KWH96's hydrogen rates (collisional ionisation and
  // excitation of Black 1981 / Cen 1992) give 0.20 dex more cooling than
  // SD93's (-22.45): measured -22.251; margin 0.25 dex.
  const double T = std::pow(10.0, 4.5);
  const IonisationState s = collisional(T);
  EXPECT_NEAR(std::log10(cie_lambda(T) / (s.e * (1.0 + kHeliumPerHydrogen))), -22.45, 0.25);
}

TEST(PrimordialCooling, HydrogenAndHeliumPeaks) {
  // Maxima of Lambda / n_H^2 on a 0.01 dex grid: hydrogen at 10^4.28 K,
  // 1.62e-22 (SD93: 10^4.25), He+ at 10^4.93 K, 6.3e-23 (SD93: 10^4.90);
  // margins 0.1 and 0.06 dex.
  auto peak_in = [](double lo, double hi) {
    double best_T = lo, best = 0;
    for (double lt = lo; lt <= hi + 1e-9; lt += 0.01) {
      const double l = cie_lambda(std::pow(10.0, lt));
      if (l > best) best = l, best_T = lt;
    }
    return best_T;
  };
  EXPECT_NEAR(peak_in(4.0, 4.6), 4.25, 0.1);
  EXPECT_NEAR(peak_in(4.7, 5.3), 4.90, 0.06);
  // The minimum between the He+ peak and bremsstrahlung sits near 1e6 K.
  EXPECT_LT(cie_lambda(1e6), cie_lambda(1e5) / 5);
}

TEST(PrimordialCooling, BremsstrahlungAtHighTemperature) {
  // Free-free: 1.42e-27 g_ff sqrt(T) per n_e (n_HII + n_HeII + 4 n_HeIII),
  // g_ff = 1.1 + 0.34 exp(-(5.5 - log T)^2 / 3) (KWH96 Table 1), to rounding.
  for (double T : {1e4, 3e5, 1e7, 1e8}) {
    const double d = 5.5 - std::log10(T);
    const double gaunt = 1.1 + 0.34 * std::exp(-d * d / 3.0);
    EXPECT_NEAR(kwh96_rate_coefficients(T).free_free / (1.42e-27 * gaunt * std::sqrt(T)), 1.0,
                1e-12)
        << T;
  }
  // Fully ionised gas at 1e8 K: free-free is 98 % of Lambda (measured: the
  // recombination cooling of HII and HeIII adds 2.06 %, Compton at z = 0 and
  // n_H = 1 cm^-3 0.003 %); margin 3 %.
  const double T = 1e8;
  const IonisationState s = collisional(T);
  const double ff = kwh96_rate_coefficients(T).free_free * s.e * (s.HII + s.HeII + 4 * s.HeIII);
  EXPECT_NEAR(cie_lambda(T) / ff, 1.0, 0.03);
  // ~2.3e-27 sqrt(T) for X = 0.76: measured 2.52e-27 sqrt(T) (g_ff = 1.142,
  // x_e (x_HII + 4 x_HeIII) = 1.524, recombination 2 %); margin 10 %.
  EXPECT_NEAR(cie_lambda(T) / std::sqrt(T) / 2.3e-27, 1.0, 0.1);
}

TEST(PrimordialCooling, ComptonOffTheCmb) {
  // 4 sigma_T a k_B T_CMB^4 / (m_e c) = 5.65e-36 erg s^-1 K^-1 for T_CMB = 2.73 K
  // (the coefficient GADGET and KWH96 quote, three digits): measured ratio
  // 0.99989 after rescaling to 2.7255 K; margin 1e-3 (the quoted rounding).
  const double z = 3.0, T = 1e7, T_cmb = 2.7255 * (1 + z);
  const double quoted = 5.65e-36 * std::pow(2.7255 / 2.73, 4) * std::pow(1 + z, 4) * (T - T_cmb);
  EXPECT_NEAR(compton_cooling_per_electron(T, z) / quoted, 1.0, 1e-3);
  EXPECT_LT(compton_cooling_per_electron(0.5 * T_cmb, z), 0.0);  // heats below T_CMB
  // It enters Lambda / n_H^2 as x_e / n_H: at n_H = 1e-6 cm^-3 and z = 3 it
  // dominates the 1e6 K gas (measured: 295x the collisional terms).
  const IonisationState s = collisional(1e6);
  const double with_compton = net_cooling_rate(1e-6, 1e6, z, PhotoRates{}, s);
  const double without = net_cooling_rate(1e-6, 1e6, -1.0, PhotoRates{}, s);  // T_CMB = 0
  EXPECT_NEAR(with_compton - without, s.e * compton_cooling_per_electron(1e6, z) / 1e-6,
              1e-9 * with_compton);
  EXPECT_GT(with_compton, 10 * cie_lambda(1e6));
}

TEST(PrimordialEquilibrium, PhotoIonisationBalanceToTolerance) {
  // With a radiation field the returned state satisfies KWH96 eqs. 33-37 at
  // its own n_e: checked as the residuals of the three balances, measured
  // <= 3.9e-11 relative; margin 1e-8 (kElectronDensityTolerance 1e-10 on n_e).
  const PhotoRates photo{1e-12, 9e-13, 6e-14, 0, 0, 0};
  for (double n_H : {1e-6, 1e-3, 1.0, 1e3}) {
    for (double T : {1e3, 1e4, 3e4, 1e5}) {
      const IonisationState s = ionisation_equilibrium(n_H, T, photo);
      const RateCoefficients r = kwh96_rate_coefficients(T);
      const double n_e = s.e * n_H;
      const double h_ion = s.HI * (r.collis_ion_HI * n_e + photo.gamma_HI);
      const double h_rec = s.HII * r.recomb_HII * n_e;
      EXPECT_NEAR(h_ion / h_rec, 1.0, 1e-8) << n_H << " " << T;
      const double he_up = s.HeI * (r.collis_ion_HeI * n_e + photo.gamma_HeI);
      const double he_down = s.HeII * (r.recomb_HeII + r.recomb_dielectronic_HeII) * n_e;
      EXPECT_NEAR(he_up / he_down, 1.0, 1e-8) << n_H << " " << T;
      EXPECT_NEAR(s.e, s.HII + s.HeII + 2 * s.HeIII, 1e-14);
      EXPECT_NEAR(s.HeI + s.HeII + s.HeIII, kHeliumPerHydrogen, 1e-14);
    }
  }
  // Photo-heating enters as (x_HI heat_HI + x_HeI heat_HeI + x_HeII heat_HeII) / n_H.
  const PhotoRates heated{1e-12, 9e-13, 6e-14, 7.7e-24, 2.0e-23, 1.9e-24};
  const IonisationState s = ionisation_equilibrium(1e-3, 2e4, heated);
  const double gain = (s.HI * 7.7e-24 + s.HeI * 2.0e-23 + s.HeII * 1.9e-24) / 1e-3;
  EXPECT_NEAR(
      net_cooling_rate(1e-3, 2e4, 0.0, photo, s) - net_cooling_rate(1e-3, 2e4, 0.0, heated, s),
      gain, 1e-12 * gain);
  // Strong field, thin gas: almost fully ionised, x_HI ~ alpha n_e / Gamma.
  const IonisationState thin = ionisation_equilibrium(1e-6, 1e4, photo);
  EXPECT_LT(thin.HI, 1e-4);
}

TEST(PrimordialEquilibrium, FiniteInColdGas) {
  // Below ~1e4 K the collisional rates underflow to zero: the state stays
  // finite and in [0, 1] with and without radiation, and so does Lambda.
  // A field too weak to matter (the smallest double, in s^-1) must not drive
  // n_e to zero and the photo-ionisation per electron to infinity.
  const PhotoRates photo{1e-12, 9e-13, 6e-14, 7.7e-24, 2e-23, 1.9e-24};
  const double tiny = std::numeric_limits<double>::denorm_min();
  const PhotoRates feeble{tiny, tiny, tiny, 0, 0, 0};
  for (double T : {0.0, 1.0, 10.0, 100.0, 1e3, 5e3}) {
    for (const PhotoRates& p : {PhotoRates{}, photo, feeble}) {
      for (double n_H : {0.0, 1e-300, 1e-8, 1.0, 1e6}) {
        const IonisationState s = ionisation_equilibrium(n_H, T, p);
        for (double v : {s.HI, s.HII, s.HeI, s.HeII, s.HeIII, s.e}) {
          EXPECT_TRUE(std::isfinite(v) && v >= 0 && v <= 1.2) << T << " " << n_H;
        }
        EXPECT_TRUE(std::isfinite(net_cooling_rate(n_H, T, 3.0, p, s))) << T << " " << n_H;
      }
    }
  }
  EXPECT_EQ(collisional(100.0).HI, 1.0);  // no radiation: neutral
}

TEST(PrimordialGas, MeanMolecularWeightLimits) {
  // Neutral and fully ionised limits of core/primordial_gas.hpp (X = 0.76):
  // 1.2195 and 0.5882, to rounding.
  EXPECT_NEAR(mean_molecular_weight(collisional(100.0)),
              virial::mean_molecular_weight(Ionisation::Neutral), 1e-12);
  EXPECT_NEAR(mean_molecular_weight(collisional(1e8)),
              virial::mean_molecular_weight(Ionisation::FullyIonised), 1e-8);
  // Partly ionised hydrogen at 10^4.2 K (x_e = 0.407): 1/(X (1 + y + x_e)) = 0.886.
  const IonisationState s = collisional(std::pow(10.0, 4.2));
  EXPECT_NEAR(mean_molecular_weight(s), 1.0 / (0.76 * (1 + kHeliumPerHydrogen + s.e)), 1e-12);
}

TEST(PrimordialGas, TemperatureOfEnergyInEquilibrium) {
  // T = (gamma - 1) mu(T) m_p u / k_B with mu of the equilibrium state:
  // the round trip through the temperature returns u (measured <= 1.0e-12
  // relative; margin 1e-10) across the hydrogen and helium ionisation.
  const double gamma = 5.0 / 3.0;
  const PhotoRates photo{1e-12, 9e-13, 6e-14, 7.7e-24, 2.0e-23, 1.9e-24};
  for (const PhotoRates& p : {PhotoRates{}, photo}) {
    for (double T_guess = 1e2; T_guess < 1e8; T_guess *= 1.7) {
      const double u = 1.5 * kBoltzmann_cgs * T_guess / kProtonMass_cgs;  // mu = 1 energies
      const EquilibriumGas g = equilibrium_at_energy(1e-2, u, gamma, p);
      const double mu = mean_molecular_weight(g.state);
      EXPECT_NEAR(kBoltzmann_cgs * g.T / ((gamma - 1) * mu * kProtonMass_cgs) / u, 1.0, 1e-10)
          << T_guess;
      const IonisationState at_T = ionisation_equilibrium(1e-2, g.T, p);
      EXPECT_NEAR(at_T.e, g.state.e, 1e-12) << T_guess;
    }
  }
  // Limits: neutral below ~8000 K (mu = 1.2195), ionised above 1e6 K (0.5882).
  const double u_cold = 1.5 * kBoltzmann_cgs * 1000.0 / kProtonMass_cgs;
  EXPECT_NEAR(equilibrium_at_energy(1.0, u_cold, gamma, PhotoRates{}).T,
              1000.0 * virial::mean_molecular_weight(Ionisation::Neutral), 1e-6);
  const double u_hot = 1.5 * kBoltzmann_cgs * 1e7 / kProtonMass_cgs;
  EXPECT_NEAR(equilibrium_at_energy(1.0, u_hot, gamma, PhotoRates{}).T /
                  (1e7 * virial::mean_molecular_weight(Ionisation::FullyIonised)),
              1.0, 1e-6);
  EXPECT_EQ(equilibrium_at_energy(1.0, 0.0, gamma, photo).T, 0.0);
}

}  // namespace
}  // namespace virial::cooling
