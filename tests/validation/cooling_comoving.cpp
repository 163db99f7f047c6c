//! Cooling in a comoving run (docs/physics.md §27.3): a uniform periodic
//! box of gas at rest in comoving coordinates (Einstein-de Sitter, h = 0.5,
//! units kpc/h, Msun/h, km/s) from a = 0.1, cold (100 K) at n_H = 0.01
//! cm^-3, heated by the Koyama & Inutsuka rates while the expansion lowers
//! its density as a^-3 and cools it adiabatically. The test integrates in ln
//! a itself du/dln a = (-2 H u + du/dt|_rates(n_H(a), u)) / H, H = H0 a^-3/2,
//! with the rates written out again (Vazquez-Semadeni et al. 2007, eq. 4),
//! the physical density n_H(a) = X rho_c h^2 (M / L^3) / (a^3 m_p) and the
//! cosmic time in seconds: the factors of a and h of the rates' density and
//! time.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "ics/lattice.hpp"
#include "integrate/simulation.hpp"

namespace virial::validation {
namespace {

constexpr double kGamma = 5.0 / 3.0, kH = 0.5;
constexpr double kMp = 1.67262192e-24, kKb = 1.380649e-16, kX = 0.76;
const double kMu = 1.0 / (kX + (1 - kX) / 4);
const UnitSystem kUnits{3.085678e21, 1.989e33, 1e5};
const double kRhoUnit = kUnits.mass_in_g / std::pow(kUnits.length_in_cm, 3) * kH * kH;
const double kH0 = 1e7 / 3.085678e24 * kH;  // [1/s]

double lambda_over_gamma(double T) {
  return 1e7 * std::exp(-1.184e5 / (T + 1000)) + 1.4e-2 * std::sqrt(T) * std::exp(-92 / T);
}
double temperature(double u) {
  return (kGamma - 1) * kMu * kMp * u / kKb;
}
//! du/dln a [erg/g] at ln a = tau of gas with comoving n_H0 at a = 1.
double du_dlna(double n_H1, double tau, double u) {
  const double a = std::exp(tau), H = kH0 * std::pow(a, -1.5);
  const double n_H = n_H1 / (a * a * a), rho = n_H * kMp / kX;
  const double rates = n_H * 2e-26 * (1 - n_H * lambda_over_gamma(temperature(u))) / rho;
  return (-2 * H * u + rates) / H;
}

TEST(CoolingComoving, HeatingInAnExpandingBoxFollowsTheOdeInLnA) {
  // Outputs at ln a - ln 0.1 = 1e-3 .. 0.69 (a = 0.2): the heating from 100
  // K takes the first ~3e-3 in ln a (a few Myr), then the gas stays just
  // below the equilibrium temperature of its falling density (the expansion's
  // 2 H u is ~1 % of the heating). Steps of up to 0.025 in ln a (44 Myr at a
  // = 0.2, ~90 relaxation times). Measured max |T / T_ode - 1| = 8.9e-7;
  // bound 1e-5. Rates at the step's end density instead of along the
  // step's expansion: 1.2e-3 (the expansion's share of the balance is lost);
  // without the a^3 of the physical density: 247; without the h^2 of the
  // density unit: 0.14; the step's drift factor int dt / a^2 for its cosmic
  // time: 4.0.
  integrate::SimulationParams p;
  p.hydro.gamma = kGamma;
  p.cosmology.enabled = true;
  p.cosmology.omega_m = 1.0;
  p.cosmology.omega_lambda = 0.0;
  p.cosmology.h = kH;
  p.hubble0 = kUnits.hubble_100();
  p.units = kUnits;
  // Comoving runs need gravity; the tree's force errors on a lattice would
  // stir it, so G is made negligible (the background's H0 does not use it).
  p.gravity.G = 1e-12 * kUnits.gravitational_constant();
  p.gravity.periodic_method = "ewald";
  p.cooling.enabled = true;
  p.cooling.function = "koyama-inutsuka";
  const double spacing = 1000;  // kpc/h: 200 physical kpc at a = 0.1, crossed at 10 km/s in 20 Gyr
  p.gravity.softening = 0.02 * spacing;
  const double a0 = 0.1, n_H0 = 0.01;
  const double rho_c = n_H0 * kMp / kX * a0 * a0 * a0 / kRhoUnit;
  const auto pos = ics::cubic_lattice<3>(Vec<3>::Zero(), {6, 6, 6}, spacing);
  ParticleStore<3> s;
  s.resize(pos.size(), true);
  const double u0 = kKb * 100 / ((kGamma - 1) * kMu * kMp);
  for (std::size_t i = 0; i < pos.size(); ++i) {
    s.pos[i] = pos[i];
    s.vel[i].setZero();
    s.mass[i] = rho_c * spacing * spacing * spacing;
    s.id[i] = i + 1;
    s.type[i] = ParticleType::Gas;
    s.u[i] = u0 / 1e10;
  }
  integrate::Simulation<3> sim(p, std::move(s), Box<3>::cubic(6 * spacing), std::log(a0));
  sim.start();
  const double n_H1 = kX * sim.store().rho[0] * kRhoUnit / kMp;  // comoving: n_H at a = 1
  double worst = 0, u_ode = u0, tau = std::log(a0);
  for (const double d : {1e-3, 3e-3, 1e-2, 3e-2, 0.1, 0.3, std::log(2.0)}) {
    const double target = std::log(a0) + d;
    while (!sim.step_bins(target).synchronised) {
    }
    const int n = 20000;
    const double h = (target - tau) / n;
    for (int k = 0; k < n; ++k, tau += h) {
      const double k1 = du_dlna(n_H1, tau, u_ode),
                   k2 = du_dlna(n_H1, tau + h / 2, u_ode + h / 2 * k1);
      const double k3 = du_dlna(n_H1, tau + h / 2, u_ode + h / 2 * k2);
      const double k4 = du_dlna(n_H1, tau + h, u_ode + h * k3);
      u_ode += h / 6 * (k1 + 2 * k2 + 2 * k3 + k4);
    }
    tau = target;
    const double T = temperature(sim.store().u[0] * 1e10), T_ode = temperature(u_ode);
    worst = std::max(worst, std::abs(T / T_ode - 1));
    std::printf("a = %.5f: T = %.6g K, T_ode = %.6g K\n", std::exp(target), T, T_ode);
  }
  std::printf("max |T / T_ode - 1| = %.2e\n", worst);
  EXPECT_LT(worst, 1e-5);
}

}  // namespace
}  // namespace virial::validation
